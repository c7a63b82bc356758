# Benchmarks (Google Benchmark): decision trees against the enumerate-all-profiles baselines,
# Type II and Type IV (bench/README.md). Run from the repository root:
#   cmake -S . -B build-bench -G Ninja -DCMAKE_BUILD_TYPE=Release && cmake --build build-bench -j2 --target otg_bench && build-bench/bench/otg_bench
find_package(benchmark REQUIRED)
add_executable(otg_bench otg_bench.cpp)
target_link_libraries(otg_bench PRIVATE otg::runtime otg::verify benchmark::benchmark)
target_compile_options(otg_bench PRIVATE -O3 -Wall -Wextra)

# Side by side with Ruckig (bench/README.md, "Side by side with Ruckig"): only with a Ruckig source
# tree outside this repository, -DOTG_BENCH_RUCKIG_DIR=/path/to/ruckig (0.17.3 or later). Its
# library sources (without the cloud client) are compiled here, with the same flags as otg's
# benchmark; Ruckig is no dependency of otg and none of its code is in this repository.
set(OTG_BENCH_RUCKIG_DIR "" CACHE PATH "Ruckig source tree for the side-by-side benchmark (optional)")
if(OTG_BENCH_RUCKIG_DIR)
  if(NOT EXISTS "${OTG_BENCH_RUCKIG_DIR}/include/ruckig/ruckig.hpp")
    message(FATAL_ERROR "OTG_BENCH_RUCKIG_DIR=${OTG_BENCH_RUCKIG_DIR}: no Ruckig source tree there "
                        "(include/ruckig/ruckig.hpp is missing)")
  endif()
  file(GLOB otg_ruckig_sources "${OTG_BENCH_RUCKIG_DIR}/src/ruckig/*.cpp")
  list(FILTER otg_ruckig_sources EXCLUDE REGEX "cloud_client\\.cpp$")
  add_library(otg_bench_ruckig STATIC ${otg_ruckig_sources})
  target_include_directories(otg_bench_ruckig SYSTEM PUBLIC "${OTG_BENCH_RUCKIG_DIR}/include")
  target_compile_features(otg_bench_ruckig PUBLIC cxx_std_20)
  target_compile_options(otg_bench_ruckig PRIVATE -O3)
  add_executable(otg_bench_ruckig_side_by_side ruckig_side_by_side.cpp)
  target_link_libraries(otg_bench_ruckig_side_by_side PRIVATE otg::runtime otg::verify otg_bench_ruckig
                        benchmark::benchmark)
  target_compile_options(otg_bench_ruckig_side_by_side PRIVATE -O3 -Wall -Wextra)
endif()
