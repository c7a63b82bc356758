# Benchmarks (Google Benchmark): decision trees against the enumerate-all-profiles baseline.
# Run: cmake --build build --target otg_bench && build/bench/otg_bench
find_package(benchmark REQUIRED)
add_executable(otg_bench otg_bench.cpp)
target_link_libraries(otg_bench PRIVATE otg::runtime otg::verify benchmark::benchmark)
target_compile_options(otg_bench PRIVATE -O3 -Wall -Wextra)
