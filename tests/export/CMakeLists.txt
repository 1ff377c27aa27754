# relevo_export_targets_tests: relevo export's engine targets (app/export): every shipped preset's Vulkan GLSL
# passes glslangValidator -V, SPIRV-Cross makes HLSL and MSL of every stage it supports, and the
# command's --target writes and replaces them. No GL context needed.
add_executable(relevo_export_targets_tests export_targets_test.cpp)
target_link_libraries(relevo_export_targets_tests PRIVATE relevo_export relevo_core relevo_test_support GTest::gtest_main)
find_program(RELEVO_EXPORT_GLSLANG_VALIDATOR glslangValidator)
if(NOT RELEVO_EXPORT_GLSLANG_VALIDATOR)
  set(RELEVO_EXPORT_GLSLANG_VALIDATOR "")
endif()
target_compile_definitions(relevo_export_targets_tests PRIVATE
  RELEVO_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
  RELEVO_BINARY="$<TARGET_FILE:relevo>"
  RELEVO_GLSLANG_VALIDATOR="${RELEVO_EXPORT_GLSLANG_VALIDATOR}")
target_compile_options(relevo_export_targets_tests PRIVATE ${RELEVO_WARNINGS})
add_dependencies(relevo_export_targets_tests relevo)
gtest_discover_tests(relevo_export_targets_tests DISCOVERY_TIMEOUT 60)
