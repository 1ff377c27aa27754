# Tests: GoogleTest executables run by CTest.
add_subdirectory(gl)
