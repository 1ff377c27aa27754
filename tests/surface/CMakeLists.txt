# relevo_surface_tests: the parametric surfaces on the CPU (core/surface.h) and in GLSL (shaders/lib/surface.glsl).
add_executable(relevo_surface_tests
  surface_test.cpp
  surface_gpu_test.cpp)
target_link_libraries(relevo_surface_tests PRIVATE relevo_core relevo_gl relevo_test_gl_support GTest::gtest_main)
target_compile_options(relevo_surface_tests PRIVATE ${RELEVO_WARNINGS})
# The probe shader and the #version line stay GLSL files; the GPU test reads them from here.
target_compile_definitions(relevo_surface_tests PRIVATE RELEVO_SURFACE_TEST_DATA="${CMAKE_CURRENT_SOURCE_DIR}/data")
gtest_discover_tests(relevo_surface_tests DISCOVERY_TIMEOUT 60)
