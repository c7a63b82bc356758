// otg::calculate against Ruckig's calculate on the same inputs, calls interleaved, in one run
// (bench/README.md, "Side by side with Ruckig"). Built only with -DOTG_BENCH_RUCKIG_DIR=<a Ruckig
// source tree outside this repository>; Ruckig is not a dependency of otg.
//
// Inputs: bench/inputs.hpp (the distribution of ../shared/reference), 2000 problems per row,
// seed 20261212 + 400 + K (Type IV) and + 500 + K (Type II, max_jerk = +inf in both).
// Timing: every call on its own (steady clock); 5 passes over the inputs, alternating which
// library goes first; per input the fastest pass of each library (robust to preemption on a
// shared machine); over the inputs the mean, median and p99 of those, and their ratios.
// Agreement: both durations within 1e-6 s + 1e-6 t (the reference files' tolerance), counted.
#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <limits>
#include <string>
#include <vector>

#include <benchmark/benchmark.h>
#include <ruckig/ruckig.hpp>

#include <otg/otg.hpp>

#include "inputs.hpp"

namespace {

using Clock = std::chrono::steady_clock;
constexpr int kPasses = 5;
constexpr std::size_t kInputs = 2000;

struct Row {
  std::string name;
  double otg_mean = 0, otg_median = 0, otg_p99 = 0;
  double ruckig_mean = 0, ruckig_median = 0, ruckig_p99 = 0;
  std::size_t calls = 0, disagree = 0, otg_errors = 0, ruckig_errors = 0;
};
std::vector<Row> g_rows;

struct Summary {
  double mean, median, p99;
};
Summary summarize(std::vector<double> ns) {
  double sum = 0;
  for (double x : ns) sum += x;
  std::sort(ns.begin(), ns.end());
  return {sum / static_cast<double>(ns.size()) / 1e3, ns[ns.size() / 2] / 1e3,
          ns[std::min(ns.size() - 1, ns.size() * 99 / 100)] / 1e3};
}

template <std::size_t K>
ruckig::InputParameter<K> ruckig_input(const otg::Input<K>& in) {
  ruckig::InputParameter<K> r;
  for (std::size_t k = 0; k < K; ++k) {
    r.current_position[k] = in.current_position[k];
    r.current_velocity[k] = in.current_velocity[k];
    r.current_acceleration[k] = in.current_acceleration[k];
    r.target_position[k] = in.target_position[k];
    r.target_velocity[k] = in.target_velocity[k];
    r.target_acceleration[k] = 0;
    r.max_velocity[k] = in.max_velocity[k];
    r.max_acceleration[k] = in.max_acceleration[k];
    r.max_jerk[k] = in.max_jerk[k];
  }
  return r;
}

template <std::size_t K, bool Jerk>
void BM_SideBySide(benchmark::State& state) {
  const auto inputs = Jerk ? otg::bench::random_type4_inputs<K>(kInputs, K, 20261212 + 400 + K)
                           : otg::bench::random_inputs<K>(kInputs, K, 20261212 + 500 + K);
  std::vector<ruckig::InputParameter<K>> rinputs;
  for (const auto& in : inputs) rinputs.push_back(ruckig_input(in));
  const double inf = std::numeric_limits<double>::infinity();
  std::vector<double> best_otg(inputs.size(), inf), best_ruckig(inputs.size(), inf);
  Row row;
  row.name = std::string(Jerk ? "Type IV" : "Type II") + ", " + std::to_string(K) + " DOF" + (K > 1 ? "s" : "");
  otg::Trajectory<K> traj;
  otg::Diagnostic diag;
  ruckig::Ruckig<K> ruckig(0.001);
  ruckig::Trajectory<K> rtraj;
  for (auto _ : state) {
    for (int pass = 0; pass < kPasses; ++pass) {
      for (std::size_t i = 0; i < inputs.size(); ++i) {
        double t_otg = 0, t_ruckig = 0;
        otg::Result r1 = otg::Result::finished;
        ruckig::Result r2 = ruckig::Result::Working;
        auto run_otg = [&] {
          const auto t0 = Clock::now();
          r1 = otg::calculate(inputs[i], traj, diag);
          const auto t1 = Clock::now();
          // (the whole object: DoNotOptimize of a double lvalue, "+m,r" in GCC, lost its value)
          benchmark::DoNotOptimize(traj);
          t_otg = std::chrono::duration<double, std::nano>(t1 - t0).count();
        };
        auto run_ruckig = [&] {
          const auto t0 = Clock::now();
          r2 = ruckig.calculate(rinputs[i], rtraj);
          const auto t1 = Clock::now();
          benchmark::DoNotOptimize(rtraj);
          t_ruckig = std::chrono::duration<double, std::nano>(t1 - t0).count();
        };
        if ((pass + i) % 2 == 0) { run_otg(); run_ruckig(); } else { run_ruckig(); run_otg(); }
        best_otg[i] = std::min(best_otg[i], t_otg);
        best_ruckig[i] = std::min(best_ruckig[i], t_ruckig);
        if (pass == 0) {
          ++row.calls;
          const bool ok1 = r1 == otg::Result::finished, ok2 = r2 == ruckig::Result::Working;
          row.otg_errors += !ok1;
          row.ruckig_errors += !ok2;
          if (ok1 && ok2) {
            const double a = traj.duration, b = rtraj.get_duration();
            row.disagree += !(std::fabs(a - b) <= 1e-6 + 1e-6 * std::fmax(a, b));
          }
        }
      }
    }
  }
  const Summary so = summarize(best_otg), sr = summarize(best_ruckig);
  row.otg_mean = so.mean; row.otg_median = so.median; row.otg_p99 = so.p99;
  row.ruckig_mean = sr.mean; row.ruckig_median = sr.median; row.ruckig_p99 = sr.p99;
  state.counters["otg_mean_us"] = so.mean;
  state.counters["ruckig_mean_us"] = sr.mean;
  state.counters["ratio"] = so.mean / sr.mean;
  g_rows.push_back(row);
}

BENCHMARK(BM_SideBySide<1, true>)->Name("side/t4/1")->Iterations(1)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_SideBySide<3, true>)->Name("side/t4/3")->Iterations(1)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_SideBySide<6, true>)->Name("side/t4/6")->Iterations(1)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_SideBySide<7, true>)->Name("side/t4/7")->Iterations(1)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_SideBySide<6, false>)->Name("side/t2/6")->Iterations(1)->Unit(benchmark::kMillisecond);

void print_table() {
  std::printf("\nfastest of %d passes per input, %zu inputs per row [us]\n", kPasses, kInputs);
  std::printf("%-16s %9s %9s %9s   %9s %9s %9s   %6s %6s %6s  %s\n", "row", "otg mean", "median", "p99",
              "Ruckig", "median", "p99", "mean", "median", "p99", "durations disagreeing, errors otg/Ruckig");
  for (const Row& r : g_rows)
    std::printf("%-16s %9.3f %9.3f %9.3f   %9.3f %9.3f %9.3f   %6.3f %6.3f %6.3f  %zu of %zu, %zu/%zu\n",
                r.name.c_str(), r.otg_mean, r.otg_median, r.otg_p99, r.ruckig_mean, r.ruckig_median,
                r.ruckig_p99, r.otg_mean / r.ruckig_mean, r.otg_median / r.ruckig_median,
                r.otg_p99 / r.ruckig_p99, r.disagree, r.calls, r.otg_errors, r.ruckig_errors);
  std::printf("(ratio columns: otg / Ruckig; the goal of issue 24 is <= 0.5 for the mean and for p99)\n");
}

}  // namespace

int main(int argc, char** argv) {
  benchmark::Initialize(&argc, argv);
  if (benchmark::ReportUnrecognizedArguments(argc, argv)) return 1;
  benchmark::RunSpecifiedBenchmarks();
  benchmark::Shutdown();
  print_table();
  return 0;
}
