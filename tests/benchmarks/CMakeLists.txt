# Google Benchmark targets (not CTest tests): run them by hand, see README "Performance".
foreach(bench simulation tuning robust)
  add_executable(tsm_bench_${bench} ${bench}_bench.cc)
  target_link_libraries(tsm_bench_${bench} PRIVATE tsm::app benchmark::benchmark)
  target_compile_definitions(tsm_bench_${bench} PRIVATE TSM_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
endforeach()
