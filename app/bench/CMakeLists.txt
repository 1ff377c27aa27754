# app/bench: the thesis's Tables 1 and 2 as a benchmark (relevo bench, relevo-render bench).
# relevo_bench links relevo_render only (GL, core): no OpenImageIO, so the render-only build has it.
# Its CLI parser (bench_cli.cpp) uses app/cli/args.cpp, which each executable compiles in itself.
add_library(relevo_bench STATIC bench.cpp bench_merge.cpp case_label.cpp frame_pacer.cpp report.cpp bench_cli.cpp responsiveness.cpp image_fidelity.cpp)
target_include_directories(relevo_bench PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(relevo_bench PUBLIC relevo_render)
target_compile_definitions(relevo_bench PRIVATE RELEVO_MATERIALS_DIR="${PROJECT_SOURCE_DIR}/materials")
target_compile_options(relevo_bench PRIVATE ${RELEVO_WARNINGS})

add_executable(relevo-render render_main.cpp ${PROJECT_SOURCE_DIR}/app/cli/args.cpp)
target_link_libraries(relevo-render PRIVATE relevo_bench)
target_compile_options(relevo-render PRIVATE ${RELEVO_WARNINGS})
set_target_properties(relevo-render PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR})
