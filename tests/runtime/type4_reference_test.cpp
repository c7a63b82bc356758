// The library's Type IV results against the independent reference of ../shared/reference
// (Ruckig 0.17.3, README.md there):
//  - every row of ruckig-0.17.3-type4-k1.csv: otg::type4::step1 gives t_min = tmin_0 and the
//    inoperative interval (blkA_lo_0, blkA_hi_0), or none; otg::calculate the same, t_sync = t_min;
//  - every DOF of every row of ruckig-0.17.3-type4-k6.csv: tmin_k and interval k through
//    type4::step1, and otg::calculate's t_sync = the row's `duration`;
//  - the trajectory calculate() returns (every row of both files) starts at the initial state, ends
//    at the target (position and velocity within 1e-8, acceleration within 1e-10, evaluated
//    forward through its segments and with at()), and keeps |j| <= jmax everywhere and |v| <= vmax,
//    |a| <= amax (relative 1e-12) from the start when the initial state is inside the limits, else
//    from the end of the brake (the first segment that starts inside them).
// Tolerance of the times: 1e-6 s + 1e-6 t, the project's stated one (issue 3); the largest
// difference is printed, with every comparison above 1e-9 s listed (measured: 3.4e-11 s for
// t_min and t_sync, 4e-13 s for interval ends, none above 1e-9 s; the largest sit at double
// roots, where a time is the square root of a rounding-sized quantity). Whole binary: ~5 s.
#include <cmath>
#include <cstdio>
#include <string>

#include <gtest/gtest.h>

#include <otg/otg.hpp>

#include "../common/reference_csv.hpp"
#include <otg/verify/type4_trajectory_checks.hpp>

#ifndef OTG_TYPE4_REFERENCE_DIR
#error "OTG_TYPE4_REFERENCE_DIR must point at shared/reference"
#endif

namespace {

using otg::test::Csv;
using otg::test::DiffStats;

const std::string kDir = OTG_TYPE4_REFERENCE_DIR;

// At most this many failures of one kind are reported in full; all are counted.
constexpr int kReported = 20;

struct Summary {
  DiffStats t_min, interval, t_sync;
  int dofs = 0, intervals = 0, failures = 0;
  int limits_from_start = 0, limits_after_brake = 0, limits_skipped = 0;
  double max_end_error = 0;  // largest |forward end - target| of p and v

  void fail(const std::string& what) {
    if (++failures <= kReported) ADD_FAILURE() << what;
  }
  // |ref - got| within the stated tolerance; recorded in `stats`.
  void compare(DiffStats& stats, const std::string& where, double ref, double got) {
    const double d = stats.add(where, ref, got);
    if (!(d <= otg::test::reference_tolerance(ref))) {
      char buf[160];
      std::snprintf(buf, sizeof buf, ": reference %.17g, library %.17g, difference %.3g s", ref, got, d);
      fail(where + buf);
    }
  }
  void print(const char* file) const {
    std::printf("[%s] %d DOFs, %d with an interval; largest |library - reference|: t_min %.3g s (%s), "
                "interval ends %.3g s (%s), t_sync %.3g s (%s); %zu comparisons above 1e-9 s\n",
                file, dofs, intervals, t_min.max_diff, t_min.max_where.c_str(), interval.max_diff,
                interval.max_where.c_str(), t_sync.max_diff, t_sync.max_where.c_str(),
                t_min.above_1e9.size() + interval.above_1e9.size() + t_sync.above_1e9.size());
    for (const DiffStats* s : {&t_min, &interval, &t_sync})
      for (const auto& n : s->above_1e9) std::printf("    %s\n", n.c_str());
    std::printf("    trajectories: largest |end - target| (p, v) %.3g; limits checked from the start "
                "%d, after the brake %d, not checked (no segment starts inside) %d\n",
                max_end_error, limits_from_start, limits_after_brake, limits_skipped);
  }
};

otg::DofProblem<double> row_problem(const Csv& c, std::size_t r, std::size_t k) {
  return {c.dof(r, "p0", k), c.dof(r, "v0", k), c.dof(r, "a0", k),  c.dof(r, "pf", k),
          c.dof(r, "vf", k), c.dof(r, "vmax", k), c.dof(r, "amax", k), c.dof(r, "jmax", k)};
}

template <std::size_t N>
otg::Input<N> row_input(const Csv& c, std::size_t r) {
  otg::Input<N> in;
  for (std::size_t k = 0; k < N; ++k) {
    const auto q = row_problem(c, r, k);
    in.current_position[k] = q.p;
    in.current_velocity[k] = q.v;
    in.current_acceleration[k] = q.a;
    in.target_position[k] = q.pt;
    in.target_velocity[k] = q.vt;
    in.max_velocity[k] = q.vmax;
    in.max_acceleration[k] = q.amax;
    in.max_jerk[k] = q.jmax;
  }
  return in;
}

// Step 1 of DOF k through otg::type4::step1 against the reference; the timing calculate() put
// in the trajectory must be the same.
void check_step1(Summary& s, const Csv& c, std::size_t r, std::size_t k, const std::string& where,
                 const otg::DofTiming<double>& from_calculate) {
  ++s.dofs;
  if (c.dof(r, "af", k) != 0) { s.fail(where + ": reference with a target acceleration"); return; }
  const auto s1 = otg::type4::step1(row_problem(c, r, k));
  if (s1.status != otg::Status::ok) {
    s.fail(where + ": type4::step1 returned " + otg::status_name(s1.status) + "; input " +
           otg::test::solve_line(c, r));
    return;
  }
  s.compare(s.t_min, where + " t_min", c.dof(r, "tmin", k), s1.t_min);
  const double lo = c.dof(r, "blkA_lo", k), hi = c.dof(r, "blkA_hi", k);
  if (!std::isnan(c.dof(r, "blkB_lo", k))) s.fail(where + ": reference with a second interval");
  if (std::isnan(lo) == s1.has_interval) {
    char buf[200];
    std::snprintf(buf, sizeof buf, ": interval presence differs (reference (%.17g, %.17g), library "
                  "%s (%.17g, %.17g)); input ", lo, hi, s1.has_interval ? "has" : "has none",
                  s1.t_begin, s1.t_end);
    s.fail(where + buf + otg::test::solve_line(c, r));
  } else if (s1.has_interval) {
    ++s.intervals;
    s.compare(s.interval, where + " t_begin", lo, s1.t_begin);
    s.compare(s.interval, where + " t_end", hi, s1.t_end);
  }
  if (from_calculate.t_min != s1.t_min || from_calculate.has_interval != s1.has_interval ||
      (s1.has_interval && (from_calculate.t_begin != s1.t_begin || from_calculate.t_end != s1.t_end)))
    s.fail(where + ": calculate()'s timing differs from type4::step1's");
}

// The trajectory of DOF k reaches the target within the limits.
template <std::size_t N>
void check_trajectory(Summary& s, const otg::Trajectory<N>& tr, const otg::DofProblem<double>& q,
                      std::size_t k, const std::string& where, const std::string& line) {
  const auto& dt = tr.dof[k];
  double end_error = 0;
  const std::string reach = otg::verify::trajectory::reaches_target(dt, q, &end_error);
  s.max_end_error = std::fmax(s.max_end_error, end_error);
  if (!reach.empty()) s.fail(where + " (" + tr.profile[k] + "): " + reach + "; input " + line);
  const int first = otg::verify::trajectory::first_checked_segment(dt, q);
  if (first == 0) ++s.limits_from_start;
  else if (first < dt.count) ++s.limits_after_brake;
  else ++s.limits_skipped;
  const std::string lim = otg::verify::trajectory::limit_violation(dt, q, first);
  if (!lim.empty()) s.fail(where + " (" + tr.profile[k] + "): " + lim + "; input " + line);
}

template <std::size_t N>
void check_file(const char* file, std::size_t expected_rows, int expected_intervals) {
  std::string err;
  if (const auto skip = otg::test::reference_skip_reason(kDir + "/" + file); !skip.empty()) GTEST_SKIP() << skip;
  const Csv c = otg::test::read_csv(kDir + "/" + file, err);
  ASSERT_TRUE(err.empty()) << err;
  ASSERT_EQ(c.rows.size(), expected_rows);
  ASSERT_EQ(c.dofs(), N);
  Summary s;
  for (std::size_t r = 0; r < c.rows.size(); ++r) {
    const std::string row = std::string(N == 1 ? "k1" : "k6") + " row " + std::to_string(r + 1);
    const otg::Input<N> in = row_input<N>(c, r);
    otg::Trajectory<N> tr;
    otg::Diagnostic diag;
    const otg::Result res = otg::calculate(in, tr, diag);
    if (res != otg::Result::finished) {
      s.fail(row + ": calculate returned " + otg::error_code_name(diag.code) + " (DOF " +
             std::to_string(diag.dof) + ", " + diag.field + "); input " + otg::test::solve_line(c, r));
      continue;
    }
    s.compare(s.t_sync, row + " t_sync", c.at(r, "duration"), tr.duration);
    const std::string line = otg::test::solve_line(c, r);
    for (std::size_t k = 0; k < N; ++k) {
      const std::string where = row + " DOF " + std::to_string(k);
      check_step1(s, c, r, k, where, tr.timing[k]);
      check_trajectory(s, tr, row_problem(c, r, k), k, where, line);
    }
  }
  s.print(file);
  EXPECT_EQ(s.failures, 0) << "(the first " << kReported << " are reported above)";
  EXPECT_EQ(s.intervals, expected_intervals);  // the reference's README: 107 and 285
}

TEST(Type4Reference, K1EveryRow) { check_file<1>(otg::test::kReferenceK1, 20000, 107); }

TEST(Type4Reference, K6EveryDofAndSynchronization) { check_file<6>(otg::test::kReferenceK6, 10000, 285); }

}  // namespace
