// Benchmarks of a complete calculation (Steps 1-3) per call: the decision trees (otg::Generator)
// against the enumerate-all-profiles baselines (baseline.hpp), on the same inputs (inputs.hpp),
// for K = 1, 3, 6 and 7 DOFs, and the online case (one update() per 1 ms cycle along whole
// trajectories: recomputed every cycle as in the paper, Replanning::every_cycle, against the
// baseline; and continued while nothing changes, Replanning::on_change, the generator's default,
// rows online-cont-*). Every call is timed on its own (steady clock) for the mean, median, p99,
// p99.9 and max; a table with the ratios closes the run.
//
//  * Type II (no jerk limit): tree/K, baseline/K, online-tree/K, online-baseline/K,
//    online-cont-tree/K.
//  * Type IV (finite jerk limit on every DOF): t4-tree/K (Generator<K>, 10^6 calls),
//    t4-baseline/K (10^5 calls), t4-online-tree/K and t4-online-baseline/K (the same 10 whole
//    trajectories; an error ends a trajectory and is counted), t4-online0-* (the same problems
//    with target velocity 0), t4-online-cont-tree/K (continued), and t4-tree-dyn/6
//    (Generator<0>: the DOF count chosen at run time).
//    t4-baseline: Step 1 by the enumerate-all oracle Type4Oracle<double> for every DOF, the same
//    otg::synchronize and the same Step 2 (tree 2) and Step 3 as the tree version (baseline.hpp).
//
// Inputs (inputs.hpp): a pool per K drawn with std::mt19937_64, seed 20261212 + K (Type II, 1000
// problems) and 20261212 + 200 + K (Type IV, 10000 problems), cycled; the online problems with
// seed 20261212 + 100 + K (Type II) and 20261212 + 300 + K (Type IV). Each problem is copied into
// the caller's Input before its call is timed (as in a control loop, where it is in cache).
// Run (bench/README.md): cmake -S . -B build-bench -G Ninja -DCMAKE_BUILD_TYPE=Release &&
//   cmake --build build-bench -j2 --target otg_bench && build-bench/bench/otg_bench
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
constexpr std::size_t kType4Pool = 10000;
constexpr int kType4Trajectories = 10;

enum class Family { type2, type4 };

struct Stats {
  double mean = 0, median = 0, p99 = 0, p999 = 0, max = 0;
  std::size_t calls = 0, errors = 0;
};
std::map<std::string, Stats> g_stats;  // "tree/6", "t4-baseline/6", "t4-online-tree/6", ...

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
  s.p999 = ns[std::min(ns.size() - 1, ns.size() * 999 / 1000)];
  s.max = ns.back();
  return s;
}

void publish(benchmark::State& state, const std::string& key, std::vector<double>& ns,
             std::size_t errors) {
  Stats s = summarize(ns);
  s.errors = errors;
  g_stats[key] = s;
  state.counters["mean_us"] = s.mean / 1e3;
  state.counters["median_us"] = s.median / 1e3;
  state.counters["p99_us"] = s.p99 / 1e3;
  state.counters["max_us"] = s.max / 1e3;
  if (errors) state.counters["errors"] = static_cast<double>(errors);
}

// S: the storage parameter (K: std::array, 0: std::vector sized to K at construction).
template <Family F, std::size_t S>
std::vector<otg::Input<S>> pool(std::size_t count, std::size_t k, std::uint64_t salt) {
  return F == Family::type2 ? otg::bench::random_inputs<S>(count, k, kSeed + salt + k)
                            : otg::bench::random_type4_inputs<S>(count, k, kSeed + 200 + salt + k);
}

template <Family F, std::size_t S>
otg::Result baseline(const otg::Input<S>& in, otg::Trajectory<S>& traj, otg::Output<S>& out) {
  if constexpr (F == Family::type2) return otg::bench::enumerate_all(in, traj, kCycle, out);
  else return otg::bench::enumerate_all_type4(in, traj, kCycle, out);
}

std::string key(Family f, const char* kind, std::size_t k) {
  return std::string(f == Family::type4 ? "t4-" : "") + kind + "/" + std::to_string(k);
}

template <Family F, std::size_t K, bool Tree, std::size_t S = K>
void BM_Calculation(benchmark::State& state) {
  const auto inputs = pool<F, S>(F == Family::type2 ? 1000 : kType4Pool, K, 0);
  otg::Generator<S> gen(kCycle, K, otg::Replanning::every_cycle);  // every call calculates
  otg::Trajectory<S> traj(K);
  otg::Output<S> out(K);
  otg::Input<S> in = inputs[0];
  std::vector<double> ns;
  ns.reserve(static_cast<std::size_t>(state.max_iterations));
  std::size_t i = 0, errors = 0;
  for (auto _ : state) {
    in = inputs[i++ % inputs.size()];  // same size: no allocation, also for S = 0
    const auto t0 = Clock::now();
    const otg::Result r = Tree ? gen.update(in, out) : baseline<F>(in, traj, out);
    const auto t1 = Clock::now();
    benchmark::DoNotOptimize(out.new_position);
    errors += r != otg::Result::working && r != otg::Result::finished;
    ns.push_back(std::chrono::duration<double, std::nano>(t1 - t0).count());
  }
  publish(state, key(F, S == 0 ? "tree-dyn" : Tree ? "tree" : "baseline", K), ns, errors);
}

// Whole trajectories online: each problem is driven to its target, one update per cycle; an error
// ends the trajectory (counted in `errors`). AtRest: the same problems with target velocity 0.
template <Family F, std::size_t K, bool Tree, bool AtRest = false,
          otg::Replanning Mode = otg::Replanning::every_cycle>
void BM_Online(benchmark::State& state) {
  auto inputs = pool<F, K>(50, K, 100);
  if (AtRest)
    for (auto& in : inputs)
      for (std::size_t k = 0; k < K; ++k) in.target_velocity[k] = 0;
  otg::Generator<K> gen(kCycle, Mode);
  otg::Trajectory<K> traj;
  otg::Output<K> out;
  std::vector<double> ns;
  std::size_t i = 0, cycles = 0, errors = 0;
  for (auto _ : state) {
    otg::Input<K> in = inputs[i++ % inputs.size()];
    for (int c = 0; c < 200000; ++c) {
      const auto t0 = Clock::now();
      const otg::Result r = Tree ? gen.update(in, out) : baseline<F>(in, traj, out);
      const auto t1 = Clock::now();
      ns.push_back(std::chrono::duration<double, std::nano>(t1 - t0).count());
      ++cycles;
      if (r == otg::Result::finished || (!Tree && traj.duration <= kCycle)) break;
      if (r != otg::Result::working) { ++errors; break; }
      out.pass_to_input(in);
    }
  }
  state.counters["cycles"] = static_cast<double>(cycles);
  const char* kind = Mode == otg::Replanning::on_change ? "online-cont-tree"
                     : AtRest ? (Tree ? "online0-tree" : "online0-baseline")
                              : (Tree ? "online-tree" : "online-baseline");
  publish(state, key(F, kind, K), ns, errors);
}

#define OTG_BENCH_K(K)                                                                          \
  BENCHMARK(BM_Calculation<Family::type2, K, true>)->Name("tree/" #K)->Iterations(1000000)->Unit(benchmark::kMicrosecond);       \
  BENCHMARK(BM_Calculation<Family::type2, K, false>)->Name("baseline/" #K)->Iterations(200000)->Unit(benchmark::kMicrosecond);   \
  BENCHMARK(BM_Online<Family::type2, K, true>)->Name("online-tree/" #K)->Iterations(50)->Unit(benchmark::kMillisecond);        \
  BENCHMARK(BM_Online<Family::type2, K, false>)->Name("online-baseline/" #K)->Iterations(50)->Unit(benchmark::kMillisecond);   \
  BENCHMARK(BM_Online<Family::type2, K, true, false, otg::Replanning::on_change>)->Name("online-cont-tree/" #K)->Iterations(50)->Unit(benchmark::kMillisecond);

#define OTG_BENCH_T4_K(K)                                                                       \
  BENCHMARK(BM_Calculation<Family::type4, K, true>)->Name("t4-tree/" #K)->Iterations(1000000)->Unit(benchmark::kMicrosecond);    \
  BENCHMARK(BM_Calculation<Family::type4, K, false>)->Name("t4-baseline/" #K)->Iterations(100000)->Unit(benchmark::kMicrosecond); \
  BENCHMARK(BM_Online<Family::type4, K, true>)->Name("t4-online-tree/" #K)->Iterations(kType4Trajectories)->Unit(benchmark::kMillisecond);     \
  BENCHMARK(BM_Online<Family::type4, K, false>)->Name("t4-online-baseline/" #K)->Iterations(kType4Trajectories)->Unit(benchmark::kMillisecond); \
  BENCHMARK(BM_Online<Family::type4, K, true, true>)->Name("t4-online0-tree/" #K)->Iterations(kType4Trajectories)->Unit(benchmark::kMillisecond);    \
  BENCHMARK(BM_Online<Family::type4, K, false, true>)->Name("t4-online0-baseline/" #K)->Iterations(kType4Trajectories)->Unit(benchmark::kMillisecond); \
  BENCHMARK(BM_Online<Family::type4, K, true, false, otg::Replanning::on_change>)->Name("t4-online-cont-tree/" #K)->Iterations(kType4Trajectories)->Unit(benchmark::kMillisecond);

OTG_BENCH_K(1)
OTG_BENCH_K(3)
OTG_BENCH_K(6)
OTG_BENCH_K(7)

OTG_BENCH_T4_K(1)
OTG_BENCH_T4_K(3)
OTG_BENCH_T4_K(6)
OTG_BENCH_T4_K(7)
BENCHMARK(BM_Calculation<Family::type4, 6, true, 0>)->Name("t4-tree-dyn/6")->Iterations(200000)->Unit(benchmark::kMicrosecond);

void print_row(const std::string& key, const std::string& base) {
  const auto it = g_stats.find(key);
  if (it == g_stats.end()) return;
  const Stats& s = it->second;
  std::printf("%-22s %8.3f %8.3f %8.3f %8.3f %9.2f %8zu %6zu", key.c_str(), s.mean / 1e3,
              s.median / 1e3, s.p99 / 1e3, s.p999 / 1e3, s.max / 1e3, s.calls, s.errors);
  const auto b = g_stats.find(base);
  if (!base.empty() && b != g_stats.end() && b->second.mean > 0)
    std::printf("   %6.3f  %6.3f", s.mean / b->second.mean, s.median / b->second.median);
  std::printf("\n");
}

void print_ratios() {
  std::printf(
      "\nper call [us]              mean   median      p99    p99.9       max    calls errors"
      "   tree/baseline (mean, median)\n");
  for (const Family f : {Family::type2, Family::type4}) {
    std::printf(f == Family::type2 ? "-- Type II (no jerk limit)\n"
                                   : "-- Type IV (jerk limits on every DOF)\n");
    for (const char* kind : {"", "online-", "online0-"}) {
      for (std::size_t k : {1, 3, 6, 7}) {
        const std::string t = key(f, (std::string(kind) + "tree").c_str(), k);
        const std::string b = key(f, (std::string(kind) + "baseline").c_str(), k);
        print_row(t, b);
        print_row(b, "");
      }
    }
    for (std::size_t k : {1, 3, 6, 7})  // continued cycles, against recalculating every cycle
      print_row(key(f, "online-cont-tree", k), key(f, "online-tree", k));
  }
  print_row("t4-tree-dyn/6", "t4-baseline/6");
  std::printf(
      "\nt4-baseline: Step 1 by otg::verify::type4::Type4Oracle<double> for every DOF (the brake,\n"
      "then all 40 profile families solved for all their solutions, the fastest valid one and the\n"
      "inoperative interval taken from the sorted durations), then the same otg::synchronize, the\n"
      "same Step 2 (tree 2 and its solvers, with calculate()'s retry) and Step 3 as t4-tree.\n");
  const auto t = g_stats.find("t4-tree/6"), b = g_stats.find("t4-baseline/6");
  if (t != g_stats.end() && b != g_stats.end()) {
    const double ratio = t->second.mean / b->second.mean, mean_us = t->second.mean / 1e3;
    std::printf("targets, K = 6 Type IV: mean tree/baseline = %.3f (target <= 0.5: %s); "
                "mean = %.3f us (target <= 3 us: %s); max over %zu calls = %.1f us\n",
                ratio, ratio <= 0.5 ? "met" : "NOT met", mean_us, mean_us <= 3 ? "met" : "NOT met",
                t->second.calls, t->second.max / 1e3);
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
