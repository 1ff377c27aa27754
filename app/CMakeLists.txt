# app/: GL layer, renderer, image I/O, editor and the relevo command line.
add_subdirectory(gl)

if(NOT RELEVO_RENDER_ONLY)
  add_library(relevo_image STATIC image/oiio_image_loader.cpp image/image_cache.cpp)
  target_include_directories(relevo_image PUBLIC ${PROJECT_SOURCE_DIR})
  target_link_libraries(relevo_image PUBLIC relevo_core PkgConfig::OIIO)
  target_compile_options(relevo_image PRIVATE ${RELEVO_WARNINGS})

  # relevo_mesh (app/mesh): OBJ and glTF loading, Debian's tinyobjloader and tinygltf (both found by their
  # CMake packages; their headers are in /usr/include, a system directory, so their warnings stay theirs).
  find_package(tinyobjloader REQUIRED CONFIG)
  find_package(TinyGLTF REQUIRED CONFIG)
  add_library(relevo_mesh STATIC mesh/mesh_loader.cpp mesh/obj_reader.cpp mesh/gltf_reader.cpp)
  target_include_directories(relevo_mesh PUBLIC ${PROJECT_SOURCE_DIR})
  target_link_libraries(relevo_mesh PUBLIC relevo_core PRIVATE tinyobjloader::tinyobjloader TinyGLTF::TinyGLTF)
  target_compile_options(relevo_mesh PRIVATE ${RELEVO_WARNINGS})

  file(GLOB RELEVO_CLI_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/cli/*.cpp)
  add_executable(relevo ${RELEVO_CLI_SOURCES})
  target_link_libraries(relevo PRIVATE relevo_core relevo_image relevo_mesh relevo_render)
  target_compile_definitions(relevo PRIVATE RELEVO_MATERIALS_DIR="${PROJECT_SOURCE_DIR}/materials")
  target_compile_options(relevo PRIVATE ${RELEVO_WARNINGS})
  # Put the executable at the top of the build folder: build/relevo.
  set_target_properties(relevo PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR})
endif()

# relevo_render: the material renderer; GL and core only, so the render-only build can carry it.
file(GLOB RELEVO_RENDER_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/render/*.cpp)
add_library(relevo_render STATIC ${RELEVO_RENDER_SOURCES})
target_include_directories(relevo_render PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(relevo_render PUBLIC relevo_gl relevo_core)
target_compile_options(relevo_render PRIVATE ${RELEVO_WARNINGS})

# The benchmark (app/bench): relevo_bench and the render-only relevo-render executable; relevo bench.
add_subdirectory(bench)
if(NOT RELEVO_RENDER_ONLY)
  target_link_libraries(relevo PRIVATE relevo_bench)
endif()

# relevo_editor: the GLFW + Dear ImGui node editor (app/editor), linked into relevo.
if(NOT RELEVO_RENDER_ONLY)
  file(GLOB RELEVO_EDITOR_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/editor/*.cpp ${CMAKE_CURRENT_SOURCE_DIR}/editor/script/*.cpp)
  add_library(relevo_editor STATIC ${RELEVO_EDITOR_SOURCES})
  target_include_directories(relevo_editor PUBLIC ${PROJECT_SOURCE_DIR})
  find_package(Threads REQUIRED)  # the preview renders on a thread of its own
  target_link_libraries(relevo_editor PUBLIC relevo_render relevo_image relevo_mesh relevo_core PkgConfig::IMGUI PkgConfig::GLFW Threads::Threads)
  target_compile_options(relevo_editor PRIVATE ${RELEVO_WARNINGS})
  target_link_libraries(relevo PRIVATE relevo_editor)
endif()

# relevo_export: relevo export's engine targets (glslang, SPIRV-Cross), linked into relevo only.
if(NOT RELEVO_RENDER_ONLY)
  add_subdirectory(export)
  target_link_libraries(relevo PRIVATE relevo_export)
endif()
