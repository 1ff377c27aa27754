# Fuzzing. The regression replay test (fuzzer finds kept in regressions/) is part of every build;
# the libFuzzer targets only with -DRELEVO_FUZZ=ON and clang (see .ci/fuzz, which also passes
# -fsanitize=address,undefined,fuzzer-no-link for the libraries).
option(RELEVO_FUZZ "Build the libFuzzer targets (clang only)" OFF)

add_executable(relevo_fuzz_regression_tests regression_replay_test.cpp)
target_link_libraries(relevo_fuzz_regression_tests PRIVATE relevo_core relevo_image relevo_test_support GTest::gtest_main)
target_compile_definitions(relevo_fuzz_regression_tests PRIVATE RELEVO_FUZZ_DIR="${CMAKE_CURRENT_SOURCE_DIR}")
target_compile_options(relevo_fuzz_regression_tests PRIVATE ${RELEVO_WARNINGS})
gtest_discover_tests(relevo_fuzz_regression_tests DISCOVERY_TIMEOUT 60)

if(RELEVO_FUZZ)
  if(NOT CMAKE_CXX_COMPILER_ID MATCHES "Clang")
    message(FATAL_ERROR "RELEVO_FUZZ needs clang (libFuzzer): configure with -DCMAKE_CXX_COMPILER=clang++")
  endif()
  # codegen: fuzz_preset.cpp stopping after code generation and the interpreter's lowering (fast:
  # .ci/fuzz-long runs it for 10^7 inputs); preset: the same and glslang on every new program.
  add_executable(relevo_fuzz_codegen fuzz_preset.cpp)
  target_compile_definitions(relevo_fuzz_codegen PRIVATE RELEVO_FUZZ_NO_GLSLANG=1)
  target_link_libraries(relevo_fuzz_codegen PRIVATE relevo_core)
  foreach(target preset image codegen recovery mesh)
    if(NOT TARGET relevo_fuzz_${target})
      add_executable(relevo_fuzz_${target} fuzz_${target}.cpp)
    endif()
    target_compile_options(relevo_fuzz_${target} PRIVATE -fsanitize=fuzzer ${RELEVO_WARNINGS})
    target_link_options(relevo_fuzz_${target} PRIVATE -fsanitize=fuzzer)
  endforeach()
  # glslang (Debian's glslang-dev) checks the generated GLSL as the reference front end.
  find_package(glslang REQUIRED CONFIG)
  target_link_libraries(relevo_fuzz_preset PRIVATE relevo_core glslang::glslang glslang::glslang-default-resource-limits)
  # glslang is built without RTTI: UBSan's vptr check on its classes would need their typeinfo.
  target_compile_options(relevo_fuzz_preset PRIVATE -fno-sanitize=vptr)
  target_link_libraries(relevo_fuzz_image PRIVATE relevo_image)
  target_link_libraries(relevo_fuzz_recovery PRIVATE relevo_core)
  # mesh: app/mesh's loaders from memory (tinyobjloader and tinygltf are Debian's shared libraries, not
  # instrumented: the fuzzer sees coverage of Relevo's checks, the sanitizers Relevo's code).
  target_link_libraries(relevo_fuzz_mesh PRIVATE relevo_mesh)
endif()
