# Benchmark smoke test: relevo-render bench on whatever GL the machine has (llvmpipe in CI) with tiny N,
# checking that its outputs are well formed. No timing assertions.
add_executable(relevo_bench_tests bench_smoke_test.cpp)
target_link_libraries(relevo_bench_tests PRIVATE relevo_bench relevo_test_support GTest::gtest_main)
target_compile_definitions(relevo_bench_tests PRIVATE
  RELEVO_SOURCE_DIR="${PROJECT_SOURCE_DIR}" RELEVO_RENDER_BINARY="$<TARGET_FILE:relevo-render>")
target_compile_options(relevo_bench_tests PRIVATE ${RELEVO_WARNINGS})
add_dependencies(relevo_bench_tests relevo-render)
gtest_discover_tests(relevo_bench_tests DISCOVERY_TIMEOUT 60 PROPERTIES TIMEOUT 300)
