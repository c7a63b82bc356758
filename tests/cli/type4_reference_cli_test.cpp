// `otg solve` on every row of the Type IV reference files (../shared/reference, Ruckig 0.17.3):
// one process per file, all rows as JSON lines (numbers in %.17g), and per row
//   duration = the reference's t_sync (`duration`), min_durations[k] = tmin_k,
//   inoperative[k] = [[blkA_lo_k, blkA_hi_k]] or [] (blkA_lo_k = nan),
// within the project's stated tolerance 1e-6 s + 1e-6 t; and the same numbers, bit for bit, as
// the library's otg::calculate on the problem the line describes (the CLI adds nothing). The
// largest difference is printed, and the list of every row whose difference exceeds 1e-9 s,
// each of which issue 3 requires to be explained: the test expects the list to be empty.
// ~4 s (k1 20000 lines, k6 10000 lines of 6 DOFs).
#include <cmath>
#include <cstdio>
#include <string>
#include <vector>

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>
#include <otg/otg.hpp>

#include "../common/reference_csv.hpp"
#include "otg_process.hpp"

#ifndef OTG_TYPE4_REFERENCE_DIR
#error "OTG_TYPE4_REFERENCE_DIR must point at shared/reference"
#endif

namespace otg::cli::test {
namespace {

using nlohmann::json;
using otg::test::Csv;
using otg::test::DiffStats;

constexpr int kReported = 20;  // failures reported in full; all are counted

otg::Input<0> row_input(const Csv& c, std::size_t r) {
  const std::size_t K = c.dofs();
  otg::Input<0> in(K);
  for (std::size_t k = 0; k < K; ++k) {
    in.current_position[k] = c.dof(r, "p0", k);
    in.current_velocity[k] = c.dof(r, "v0", k);
    in.current_acceleration[k] = c.dof(r, "a0", k);
    in.target_position[k] = c.dof(r, "pf", k);
    in.target_velocity[k] = c.dof(r, "vf", k);
    in.max_velocity[k] = c.dof(r, "vmax", k);
    in.max_acceleration[k] = c.dof(r, "amax", k);
    in.max_jerk[k] = c.dof(r, "jmax", k);
  }
  return in;
}

std::string g17(double x) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.17g", x);
  return buf;
}

void check_file(const char* file, std::size_t expected_rows, int expected_intervals) {
  std::string err;
  const std::string path = std::string(OTG_TYPE4_REFERENCE_DIR) + "/" + file;
  if (const auto skip = otg::test::reference_skip_reason(path); !skip.empty()) GTEST_SKIP() << skip;
  const Csv c = otg::test::read_csv(path, err);
  ASSERT_TRUE(err.empty()) << err;
  ASSERT_EQ(c.rows.size(), expected_rows);
  const std::size_t K = c.dofs();
  std::string input;
  for (std::size_t r = 0; r < c.rows.size(); ++r) input += otg::test::solve_line(c, r) + "\n";
  const auto in_file = write_temp_file("reference.jsonl", input);
  const auto run = run_otg({"solve", "--input", in_file.string()});
  EXPECT_EQ(run.status, 0) << run.err;
  const auto lines = run.json_lines();
  ASSERT_EQ(lines.size(), c.rows.size());

  DiffStats stats;
  int failures = 0, intervals = 0;
  auto fail = [&](const std::string& what) {
    if (++failures <= kReported) ADD_FAILURE() << what;
  };
  auto compare = [&](const std::string& where, double ref, const json& got) {
    if (!got.is_number()) { fail(where + ": not a number: " + got.dump()); return; }
    const double d = stats.add(where, ref, got.get<double>());
    if (!(d <= otg::test::reference_tolerance(ref)))
      fail(where + ": reference " + g17(ref) + ", otg solve " + got.dump());
  };
  for (std::size_t r = 0; r < c.rows.size(); ++r) {
    const std::string row = std::string(file) + " row " + std::to_string(r + 1);
    const json& o = lines[r];
    if (o.value("result", "") != "ok") { fail(row + ": " + o.dump() + " for " + otg::test::solve_line(c, r)); continue; }
    compare(row + " duration", c.at(r, "duration"), o.at("duration"));
    const json& md = o.at("min_durations");
    const json& inop = o.at("inoperative");
    if (md.size() != K || inop.size() != K) { fail(row + ": wrong number of DOFs: " + o.dump()); continue; }
    for (std::size_t k = 0; k < K; ++k) {
      const std::string where = row + " DOF " + std::to_string(k);
      compare(where + " t_min", c.dof(r, "tmin", k), md[k]);
      const double lo = c.dof(r, "blkA_lo", k), hi = c.dof(r, "blkA_hi", k);
      if (std::isnan(lo) != inop[k].empty()) {
        fail(where + ": interval presence differs: reference (" + g17(lo) + ", " + g17(hi) +
             "), otg solve " + inop[k].dump() + " for " + otg::test::solve_line(c, r));
      } else if (!inop[k].empty()) {
        ++intervals;
        if (inop[k].size() != 1 || inop[k][0].size() != 2) { fail(where + ": " + inop[k].dump()); continue; }
        compare(where + " t_begin", lo, inop[k][0][0]);
        compare(where + " t_end", hi, inop[k][0][1]);
      }
    }
    // the CLI writes the library's numbers, bit for bit
    const otg::Input<0> in = row_input(c, r);
    otg::Trajectory<0> tr(K);
    otg::Diagnostic diag;
    if (otg::calculate(in, tr, diag) != otg::Result::finished) { fail(row + ": the library fails"); continue; }
    if (o.at("duration").get<double>() != tr.duration) fail(row + ": duration differs from otg::calculate's");
    for (std::size_t k = 0; k < K; ++k)
      if (md[k].get<double>() != tr.timing[k].t_min) fail(row + ": t_min differs from otg::calculate's");
  }
  std::printf("[%s through otg solve] %d comparisons (%d intervals); largest |otg solve - reference| = "
              "%.3g s at %s\n", file, stats.compared, intervals, stats.max_diff, stats.max_where.c_str());
  std::printf("    rows above 1e-9 s, each to be explained (issue 3): %zu%s\n", stats.above_1e9.size(),
              stats.above_1e9.empty() ? " (none)" : ":");
  for (const auto& n : stats.above_1e9) std::printf("    %s\n", n.c_str());
  EXPECT_EQ(failures, 0) << "(the first " << kReported << " are reported above)";
  EXPECT_EQ(intervals, expected_intervals);  // the reference's README: 107 and 285
  EXPECT_TRUE(stats.above_1e9.empty()) << "differences above 1e-9 s need an explanation (printed above)";
}

TEST(CliType4Reference, K1EveryRow) { check_file(otg::test::kReferenceK1, 20000, 107); }

TEST(CliType4Reference, K6EveryRow) { check_file(otg::test::kReferenceK6, 10000, 285); }

}  // namespace
}  // namespace otg::cli::test
