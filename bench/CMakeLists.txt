# Benchmarks (Google Benchmark): decision trees against the enumerate-all-profiles baselines,
# Type II and Type IV (bench/README.md). Run from the repository root:
#   cmake -S . -B build-bench -G Ninja -DCMAKE_BUILD_TYPE=Release && cmake --build build-bench -j2 --target otg_bench && build-bench/bench/otg_bench
find_package(benchmark REQUIRED)
add_executable(otg_bench otg_bench.cpp)
target_link_libraries(otg_bench PRIVATE otg::runtime otg::verify benchmark::benchmark)
target_compile_options(otg_bench PRIVATE -O3 -Wall -Wextra)
