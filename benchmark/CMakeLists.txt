# Benchmark programs: each prints one JSON line per run (machine-readable), never a pass/fail.
add_executable(benchmark_analysis benchmark_analysis.cpp)
target_link_libraries(benchmark_analysis PRIVATE CGAL::Quad_cover)
