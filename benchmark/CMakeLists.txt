# Benchmark programs: each prints one JSON line per run (machine-readable), never a pass/fail.
add_executable(benchmark_quad_cover benchmark_quad_cover.cpp)
target_link_libraries(benchmark_quad_cover PRIVATE CGAL::Quad_cover)
