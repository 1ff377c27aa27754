# Editor tests: the command model without a display, and the real editor under Xvfb (the wrapper
# starts its own server, so CI needs nothing running).
add_executable(relevo_edit_commands_tests edit_commands_test.cpp random_edits_test.cpp)
target_link_libraries(relevo_edit_commands_tests PRIVATE relevo_core GTest::gtest_main)
target_compile_options(relevo_edit_commands_tests PRIVATE ${RELEVO_WARNINGS})
gtest_discover_tests(relevo_edit_commands_tests DISCOVERY_TIMEOUT 60)

add_executable(relevo_editor_tests editor_test.cpp preview_environment_test.cpp)
target_link_libraries(relevo_editor_tests PRIVATE relevo_core relevo_image relevo_test_support GTest::gtest_main)
target_compile_definitions(relevo_editor_tests PRIVATE
  RELEVO_SOURCE_DIR="${PROJECT_SOURCE_DIR}" RELEVO_BINARY="$<TARGET_FILE:relevo>")
target_compile_options(relevo_editor_tests PRIVATE ${RELEVO_WARNINGS})
add_dependencies(relevo_editor_tests relevo)
add_test(NAME relevo_editor_tests
  COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/with_xvfb.sh $<TARGET_FILE:relevo_editor_tests>)
set_tests_properties(relevo_editor_tests PROPERTIES TIMEOUT 900 LABELS "editor;xvfb")

# The editor's render thread (PreviewWorker) headless on llvmpipe: jobs and a failing context.
add_executable(relevo_preview_worker_tests preview_worker_test.cpp)
target_link_libraries(relevo_preview_worker_tests PRIVATE relevo_editor relevo_test_gl_support GTest::gtest_main)
target_compile_options(relevo_preview_worker_tests PRIVATE ${RELEVO_WARNINGS})
gtest_discover_tests(relevo_preview_worker_tests DISCOVERY_TIMEOUT 60)
