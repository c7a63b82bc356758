// Benchmarks of a complete calculation (Steps 1-3) per call: the decision trees (otg::Generator)
// against the enumerate-all-profiles baseline (baseline.hpp), on the same inputs (inputs.hpp),
// for K = 1, 3, 6 and 7 DOFs, and the online case (one update() per 1 ms cycle along whole
// trajectories, recomputed every cycle as in the paper). Every call is timed on its own (steady
// clock) for the mean, median, p99 and max; a table with the ratios closes the run.
// Run: cmake --build build --target otg_bench && build/bench/otg_bench
#include <algorithm>
#include <chrono>
#include <cstdio>
#include <map>
#include <string>
#include <vector>

#include <benchmark/benchmark.h>

#include "baseline.hpp"
#include "inputs.hpp"

namespace {

using Clock = std::chrono::steady_clock;
constexpr double kCycle = 0.001;
constexpr std::uint64_t kSeed = 20261212;

struct Stats {
  double mean = 0, median = 0, p99 = 0, max = 0;
  std::size_t calls = 0;
};
std::map<std::string, Stats> g_stats;  // "tree/6", "baseline/6", "online-tree/6", ...

Stats summarize(std::vector<double>& ns) {
  Stats s;
  s.calls = ns.size();
  if (ns.empty()) return s;
  double sum = 0;
  for (double x : ns) sum += x;
  s.mean = sum / static_cast<double>(ns.size());
  std::sort(ns.begin(), ns.end());
  s.median = ns[ns.size() / 2];
  s.p99 = ns[std::min(ns.size() - 1, ns.size() * 99 / 100)];
  s.max = ns.back();
  return s;
}

void publish(benchmark::State& state, const std::string& key, std::vector<double>& ns) {
  const Stats s = summarize(ns);
  g_stats[key] = s;
  state.counters["mean_us"] = s.mean / 1e3;
  state.counters["median_us"] = s.median / 1e3;
  state.counters["p99_us"] = s.p99 / 1e3;
  state.counters["max_us"] = s.max / 1e3;
}

template <std::size_t K, bool Tree>
void BM_Calculation(benchmark::State& state) {
  const auto inputs = otg::bench::random_inputs<K>(1000, K, kSeed + K);
  otg::Generator<K> gen(kCycle);
  otg::Trajectory<K> traj;
  otg::Output<K> out;
  std::vector<double> ns;
  ns.reserve(static_cast<std::size_t>(state.max_iterations));
  std::size_t i = 0, errors = 0;
  for (auto _ : state) {
    const auto& in = inputs[i++ % inputs.size()];
    const auto t0 = Clock::now();
    const otg::Result r = Tree ? gen.update(in, out) : otg::bench::enumerate_all(in, traj, kCycle, out);
    const auto t1 = Clock::now();
    benchmark::DoNotOptimize(out.new_position);
    errors += r != otg::Result::working && r != otg::Result::finished;
    ns.push_back(std::chrono::duration<double, std::nano>(t1 - t0).count());
  }
  if (errors) state.SkipWithError("a calculation failed");
  publish(state, std::string(Tree ? "tree/" : "baseline/") + std::to_string(K), ns);
}

// Whole trajectories online: each problem is driven to its target, one update per cycle.
template <std::size_t K, bool Tree>
void BM_Online(benchmark::State& state) {
  const auto inputs = otg::bench::random_inputs<K>(50, K, kSeed + 100 + K);
  otg::Generator<K> gen(kCycle);
  otg::Trajectory<K> traj;
  otg::Output<K> out;
  std::vector<double> ns;
  std::size_t i = 0, cycles = 0, errors = 0;
  for (auto _ : state) {
    otg::Input<K> in = inputs[i++ % inputs.size()];
    for (int c = 0; c < 200000; ++c) {
      const auto t0 = Clock::now();
      const otg::Result r = Tree ? gen.update(in, out) : otg::bench::enumerate_all(in, traj, kCycle, out);
      const auto t1 = Clock::now();
      ns.push_back(std::chrono::duration<double, std::nano>(t1 - t0).count());
      ++cycles;
      if (r == otg::Result::finished || (!Tree && traj.duration <= kCycle)) break;
      if (r != otg::Result::working) { ++errors; break; }
      out.pass_to_input(in);
    }
  }
  if (errors) state.SkipWithError("an online cycle failed");
  state.counters["cycles"] = static_cast<double>(cycles);
  publish(state, std::string(Tree ? "online-tree/" : "online-baseline/") + std::to_string(K), ns);
}

#define OTG_BENCH_K(K)                                                                          \
  BENCHMARK(BM_Calculation<K, true>)->Name("tree/" #K)->Iterations(1000000)->Unit(benchmark::kMicrosecond);       \
  BENCHMARK(BM_Calculation<K, false>)->Name("baseline/" #K)->Iterations(200000)->Unit(benchmark::kMicrosecond);   \
  BENCHMARK(BM_Online<K, true>)->Name("online-tree/" #K)->Iterations(50)->Unit(benchmark::kMillisecond);        \
  BENCHMARK(BM_Online<K, false>)->Name("online-baseline/" #K)->Iterations(50)->Unit(benchmark::kMillisecond);

OTG_BENCH_K(1)
OTG_BENCH_K(3)
OTG_BENCH_K(6)
OTG_BENCH_K(7)

void print_ratios() {
  std::printf("\nper call [us]       mean   median      p99      max    calls   tree/baseline (mean)\n");
  for (const char* kind : {"", "online-"}) {
    for (int k : {1, 3, 6, 7}) {
      const std::string t = std::string(kind) + "tree/" + std::to_string(k);
      const std::string b = std::string(kind) + "baseline/" + std::to_string(k);
      for (const auto& key : {t, b}) {
        const auto it = g_stats.find(key);
        if (it == g_stats.end()) continue;
        const Stats& s = it->second;
        std::printf("%-18s %7.3f  %7.3f  %7.3f  %7.2f  %7zu", key.c_str(), s.mean / 1e3,
                    s.median / 1e3, s.p99 / 1e3, s.max / 1e3, s.calls);
        if (key == t && g_stats.count(b))
          std::printf("   %.3f", s.mean / g_stats[b].mean);
        std::printf("\n");
      }
    }
  }
}

}  // namespace

int main(int argc, char** argv) {
  benchmark::Initialize(&argc, argv);
  if (benchmark::ReportUnrecognizedArguments(argc, argv)) return 1;
  benchmark::RunSpecifiedBenchmarks();
  benchmark::Shutdown();
  print_ratios();
  return 0;
}
