# Hostile inputs (tests/hostile/*): every one refused by the command line with exit 1 and a message
# naming the file, quickly, without changing a byte; generated GLSL never carries preset text;
# crash-safe saving under SIGKILL and a full disk; one atomic writer for every output (links, devices,
# read-only targets, EFBIG, all-or-nothing export); generated programs pass glslangValidator.
# image_errors_test: formats by extension and signature, located image errors, the material's image
# budget (hard links count once), NaN/inf bake texels. budgets_test: points files, bake sizes and
# graph cost refused before any work.
add_executable(relevo_hostile_tests hostile_test.cpp atomic_save_kill_test.cpp file_writing_test.cpp text_hardening_test.cpp
  image_errors_test.cpp budgets_test.cpp)
target_link_libraries(relevo_hostile_tests PRIVATE relevo_core relevo_test_support GTest::gtest_main)
target_compile_definitions(relevo_hostile_tests PRIVATE
  RELEVO_SOURCE_DIR="${PROJECT_SOURCE_DIR}" RELEVO_HOSTILE_DIR="${CMAKE_CURRENT_SOURCE_DIR}"
  RELEVO_BINARY="$<TARGET_FILE:relevo>")
target_compile_options(relevo_hostile_tests PRIVATE ${RELEVO_WARNINGS})
add_dependencies(relevo_hostile_tests relevo)
gtest_discover_tests(relevo_hostile_tests DISCOVERY_TIMEOUT 60)

find_program(GLSLANG_VALIDATOR glslangValidator)
if(GLSLANG_VALIDATOR)
  add_executable(relevo_glsl_validator_tests glsl_validator_test.cpp)
  target_link_libraries(relevo_glsl_validator_tests PRIVATE relevo_core relevo_test_support GTest::gtest_main)
  target_compile_definitions(relevo_glsl_validator_tests PRIVATE
    RELEVO_SOURCE_DIR="${PROJECT_SOURCE_DIR}" RELEVO_HOSTILE_DIR="${CMAKE_CURRENT_SOURCE_DIR}"
    GLSLANG_VALIDATOR="${GLSLANG_VALIDATOR}")
  target_compile_options(relevo_glsl_validator_tests PRIVATE ${RELEVO_WARNINGS})
  gtest_discover_tests(relevo_glsl_validator_tests DISCOVERY_TIMEOUT 60)
else()
  message(STATUS "glslangValidator not found: relevo_glsl_validator_tests not built")
endif()
