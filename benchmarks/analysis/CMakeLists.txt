# Re-analysis of a synthetic paper-sized sweep: 3231 frequencies × 60 periods × 50 samples.
add_executable(bench_analysis analysis_bench.cpp)
target_link_libraries(bench_analysis PRIVATE grainsweep_analysis benchmark::benchmark)
