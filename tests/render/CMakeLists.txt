# relevo_render_tests: the whole GPU pipeline (codegen → GL programs → bake, draw, evaluate) headless on
# llvmpipe, plus the render/bake/export commands. Test data and golden images live in subfolders here.
add_executable(relevo_render_tests
  render_test_support.cpp
  compile_test.cpp
  gpu_eval_test.cpp
  gpu_jet_test.cpp
  interpreter_test.cpp
  perlin_batch_test.cpp
  shader_cost_test.cpp
  noise_lookup_test.cpp
  float_precision_gpu_test.cpp
  export_test.cpp
  image_test.cpp
  image_loading_test.cpp
  image_cache_test.cpp
  adaptive_test.cpp
  failure_test.cpp
  program_cache_test.cpp
  cli_test.cpp
  test_meshes.cpp
  mesh_render_test.cpp
  multisample_test.cpp
  environment_test.cpp)
target_link_libraries(relevo_render_tests PRIVATE relevo_render relevo_core relevo_image relevo_test_support relevo_test_gl_support GTest::gtest_main)
target_compile_options(relevo_render_tests PRIVATE ${RELEVO_WARNINGS})

# glslangValidator checks the exported shader sets; when it is missing the export test fails (never skips).
find_program(RELEVO_GLSLANG_VALIDATOR glslangValidator)
if(NOT RELEVO_GLSLANG_VALIDATOR)
  set(RELEVO_GLSLANG_VALIDATOR "")
endif()

target_compile_definitions(relevo_render_tests PRIVATE
  RELEVO_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
  RELEVO_RENDER_TEST_DIR="${CMAKE_CURRENT_SOURCE_DIR}"
  RELEVO_BINARY="$<TARGET_FILE:relevo>"
  RELEVO_GLSLANG_VALIDATOR="${RELEVO_GLSLANG_VALIDATOR}")
add_dependencies(relevo_render_tests relevo)
include(GoogleTest)
gtest_discover_tests(relevo_render_tests DISCOVERY_TIMEOUT 60)

# Rewrites tests/render/golden/*.png from the current renderer. Only ever run on purpose:
#   cmake --build build --target refresh-goldens
# then look at the images before committing them.
add_custom_target(refresh-goldens
  COMMAND ${CMAKE_COMMAND} -E env RELEVO_REFRESH_GOLDENS=1 $<TARGET_FILE:relevo_render_tests> --gtest_filter=Golden*
  DEPENDS relevo_render_tests
  WORKING_DIRECTORY ${CMAKE_CURRENT_SOURCE_DIR}
  COMMENT "Refreshing tests/render/golden/*.png"
  VERBATIM)
