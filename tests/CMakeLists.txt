# Tests: GoogleTest executables run by CTest.
include(GoogleTest)

# Helpers every test executable may use (file reads/writes, temporary folders).
add_library(relevo_test_support STATIC support/files.cpp support/list_params.cpp support/process.cpp)
target_include_directories(relevo_test_support PUBLIC ${PROJECT_SOURCE_DIR})
target_compile_options(relevo_test_support PRIVATE ${RELEVO_WARNINGS})
# The shared OpenGL context and fixture of the GL, surface and renderer tests.
add_library(relevo_test_gl_support STATIC support/gl_context.cpp)
target_link_libraries(relevo_test_gl_support PUBLIC relevo_gl GTest::gtest)
target_include_directories(relevo_test_gl_support PUBLIC ${PROJECT_SOURCE_DIR})
target_compile_options(relevo_test_gl_support PRIVATE ${RELEVO_WARNINGS})
add_subdirectory(gl)

file(GLOB RELEVO_CORE_TEST_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/core/*.cpp)
add_executable(relevo_core_tests ${RELEVO_CORE_TEST_SOURCES})
target_link_libraries(relevo_core_tests PRIVATE relevo_core relevo_test_support GTest::gtest_main)
target_compile_definitions(relevo_core_tests PRIVATE
  RELEVO_SOURCE_DIR="${PROJECT_SOURCE_DIR}" RELEVO_TEST_DIR="${CMAKE_CURRENT_SOURCE_DIR}")
target_compile_options(relevo_core_tests PRIVATE ${RELEVO_WARNINGS})
gtest_discover_tests(relevo_core_tests DISCOVERY_TIMEOUT 60)

add_executable(relevo_cli_tests cli/cli_test.cpp cli/bounds_cli_test.cpp)
target_link_libraries(relevo_cli_tests PRIVATE relevo_core relevo_test_support GTest::gtest_main)
target_compile_definitions(relevo_cli_tests PRIVATE
  RELEVO_SOURCE_DIR="${PROJECT_SOURCE_DIR}" RELEVO_BINARY="$<TARGET_FILE:relevo>")
target_compile_options(relevo_cli_tests PRIVATE ${RELEVO_WARNINGS})
add_dependencies(relevo_cli_tests relevo)
gtest_discover_tests(relevo_cli_tests DISCOVERY_TIMEOUT 60)
add_subdirectory(surface)
add_subdirectory(hostile)
add_subdirectory(mesh)
add_subdirectory(fuzz)
add_subdirectory(bench)
add_subdirectory(render)
add_subdirectory(export_host)
add_subdirectory(editor)
add_subdirectory(export)
