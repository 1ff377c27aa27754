# relevo_core: graph, node library, CPU evaluator, presets, GLSL generator, surface math. No GL, window, UI or image library.
file(GLOB RELEVO_CORE_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp ${CMAKE_CURRENT_SOURCE_DIR}/nodes/*.cpp)
add_library(relevo_core STATIC ${RELEVO_CORE_SOURCES})
target_include_directories(relevo_core PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(relevo_core PUBLIC relevo_shaders nlohmann_json::nlohmann_json glm::glm)
target_compile_options(relevo_core PRIVATE ${RELEVO_WARNINGS})
