# Micro benchmarks (Google Benchmark, Release builds): the cost of one fluid frame of the shared scenes.
find_package(benchmark REQUIRED)
add_executable(fluid-microbench frame_bench.cpp)
target_link_libraries(fluid-microbench PRIVATE scenes benchmark::benchmark)
