# relevo_gl_tests: the GL layer run headless (llvmpipe through Mesa's surfaceless EGL platform in CI).
add_executable(relevo_gl_tests
  gl_test_support.cpp
  context_test.cpp
  objects_test.cpp
  program_test.cpp
  tessellation_test.cpp
  gpu_timer_test.cpp
  render_target_test.cpp)
target_link_libraries(relevo_gl_tests PRIVATE relevo_gl relevo_test_gl_support GTest::gtest_main)
target_compile_options(relevo_gl_tests PRIVATE ${RELEVO_WARNINGS})
# Test shaders stay GLSL files; the tests read them from here.
target_compile_definitions(relevo_gl_tests PRIVATE RELEVO_GL_TEST_DATA="${CMAKE_CURRENT_SOURCE_DIR}/data")
include(GoogleTest)
# Test names start with Gl so `ctest -R gl` (case-insensitive match is not assumed) finds them too.
gtest_discover_tests(relevo_gl_tests TEST_PREFIX "gl." DISCOVERY_TIMEOUT 60)
