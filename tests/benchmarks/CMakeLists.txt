# Google Benchmark targets (not CTest tests): run them by hand, see README "Performance".
add_executable(tsm_bench_simulation simulation_bench.cc)
target_link_libraries(tsm_bench_simulation PRIVATE tsm::app benchmark::benchmark)
target_compile_definitions(tsm_bench_simulation PRIVATE TSM_SOURCE_DIR="${PROJECT_SOURCE_DIR}")

add_executable(tsm_bench_tuning tuning_bench.cc)
target_link_libraries(tsm_bench_tuning PRIVATE tsm::app benchmark::benchmark)
target_compile_definitions(tsm_bench_tuning PRIVATE TSM_SOURCE_DIR="${PROJECT_SOURCE_DIR}")

add_executable(tsm_bench_robust robust_bench.cc)
target_link_libraries(tsm_bench_robust PRIVATE tsm::app benchmark::benchmark)
target_compile_definitions(tsm_bench_robust PRIVATE TSM_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
