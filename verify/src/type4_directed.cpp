// Directed cases of the Type IV mutation test (type4_directed.hpp).
#include "type4_directed.hpp"

#include <algorithm>
#include <cmath>
#include <cstring>
#include <random>

#include <otg/type4/step1.hpp>
#include <otg/type4/step2.hpp>
#include <otg/verify/step2_times.hpp>
#include <otg/verify/type4_oracle_refs.hpp>

#include "steering.hpp"

namespace otg::verify::directed {

namespace {

namespace t4 = type4;
using Trees = Type4InterpretedTrees;

// Records the first visit of one node of one tree and, at a decision, the branch taken there.
struct NodeProbe {
  const Type4TreeInterpreter* tree = nullptr;
  int target = -1;
  bool reached = false, pending = false;
  int branch = -1;  // 1 then, 0 else, -1 a leaf or not reached
  void node(int i, const Type4Family::Ctx&) {
    if (i != target || reached) return;
    reached = true;
    pending = !tree->nodes[i].is_leaf;
  }
  void edge(int k) {
    if (!pending) return;
    pending = false;
    branch = tree->edges[k].branch ? 1 : 0;
  }
  void leaf(int) {}
};

bool same(double x, double y) { return std::memcmp(&x, &y, sizeof x) == 0; }

// How far two results lie apart: 0 the same; a time difference in units of the checks' time
// tolerance 1e-9 (1 + t); a bitwise difference within it or another profile name counts 1e-6,
// another status or interval kBig.
constexpr double kBig = 1e12;

double time_gap(double x, double y) {
  if (same(x, y)) return 0;
  const double g = std::fabs(x - y) / (1e-9 * (1 + std::fabs(x)));
  return std::isfinite(g) ? std::max(g, 1e-6) : kBig;
}

double step1_gap(const otg::type4::DofStep1<double>& x, const otg::type4::DofStep1<double>& y) {
  if (x.status != y.status || x.has_interval != y.has_interval) return kBig;
  double g = time_gap(x.t_min, y.t_min);
  if (x.has_interval) g = std::max({g, time_gap(x.t_begin, y.t_begin), time_gap(x.t_end, y.t_end)});
  if (x.profile_min != y.profile_min || x.profile_begin != y.profile_begin || x.profile_end != y.profile_end)
    g = std::max(g, 1e-6);
  return g;
}

// The outcome of one case on one tree set, with the probe on the mutated node's tree.
struct Outcome {
  bool reached = false;
  int branch = -1;
  otg::type4::DofStep1<double> s1;
  Status s2 = Status::ok;
  gen::type4::Profile profile{};
  DofTrajectory<double> traj;
};

Outcome step1_outcome(const Trees& trees, int tree, int node, const t4::Draw& d) {
  NodeProbe probe;
  const NoProbe none;
  const Type4TreeInterpreter* t[3] = {&trees.t1a, &trees.t1b, &trees.t1c};
  probe.tree = t[tree];
  probe.target = node;
  Outcome o;
  const auto q = t4::problem(d);
  o.s1 = tree == 0   ? otg::type4::step1(trees, q, probe, none, none)
         : tree == 1 ? otg::type4::step1(trees, q, none, probe, none)
                     : otg::type4::step1(trees, q, none, none, probe);
  o.reached = probe.reached;
  o.branch = probe.branch;
  return o;
}

// Tree 2 at the case's duration (from the unmutated Step 1: a tree-2 mutant does not change it).
Outcome step2_outcome(const Trees& trees, int node, const StepTwoCase& k, const otg::type4::DofStep1<double>& r) {
  NodeProbe probe;
  probe.tree = &trees.t2;
  probe.target = node;
  Outcome o;
  const auto q = t4::problem(std::get<0>(k));
  const double t = step2_time(r, std::get<1>(k), std::get<2>(k), otg::time_precision(q));
  if (!(t >= 0) || !std::isfinite(t)) return o;
  o.s2 = otg::type4::step2(trees, q, t, o.traj, o.profile, probe);
  o.reached = probe.reached;
  o.branch = probe.branch;
  return o;
}

// Step 2 has many solutions at one duration: another status counts kBig, another profile 1,
// other segments 1e-6.
double step2_gap(const Outcome& x, const Outcome& y) {
  if (x.s2 != y.s2) return kBig;
  if (x.profile != y.profile) return 1;
  if (x.traj.count != y.traj.count) return 1e-6;
  for (int i = 0; i < x.traj.count; ++i) {
    const auto& a = x.traj.segments[static_cast<std::size_t>(i)];
    const auto& b = y.traj.segments[static_cast<std::size_t>(i)];
    if (!same(a.t0, b.t0) || !same(a.p, b.p) || !same(a.v, b.v) || !same(a.a, b.a) || !same(a.j, b.j)) return 1e-6;
  }
  return 0;
}

// A point of the segment between two problems: positions, velocities and accelerations
// interpolated linearly, the limits geometrically; the tags of the first.
t4::Draw between(const t4::Draw& x, const t4::Draw& y, double s) {
  auto lin = [s](double a, double b) { return a + (b - a) * s; };
  auto geo = [s](double a, double b) { return a * std::pow(b / a, s); };
  t4::Draw d = x;
  d.p = lin(x.p, y.p);
  d.pt = lin(x.pt, y.pt);
  d.v = lin(x.v, y.v);
  d.a = lin(x.a, y.a);
  d.vt = lin(x.vt, y.vt);
  d.vmax = geo(x.vmax, y.vmax);
  d.amax = geo(x.amax, y.amax);
  d.jmax = geo(x.jmax, y.jmax);
  d.vt = std::fmax(-d.vmax, std::fmin(d.vmax, d.vt));
  return d;
}

}  // namespace

Found search(const Trees& original, const Trees& mutant, const Search& s, const std::vector<t4::Draw>& step1_witnesses,
             const std::vector<StepTwoCase>& step2_witnesses) {
  Found f;
  std::mt19937_64 rng(s.seed * 0x9E3779B97F4A7C15ull + 17);
  std::uniform_real_distribution<double> u01(0, 1);
  const bool two = s.tree == 3;
  // a case: the problem, the duration kind and u (Step 1 trees: kind 0, u 0.5, unused)
  struct Point {
    StepTwoCase k;
    int branch;
  };
  std::vector<Point> side[2];  // the witnesses by branch (leaves: all in side[1])
  // the cases taken: the `want` farthest apart so far (gap > 0), and how many lie beyond the
  // checks' tolerance (gap > 1)
  std::vector<std::pair<double, StepTwoCase>> best;
  auto beyond = [&] {
    return static_cast<std::size_t>(std::count_if(best.begin(), best.end(), [](const auto& b) { return b.first > 1; }));
  };
  auto take = [&](double gap, const StepTwoCase& k) {
    if (!(gap > 0)) return;
    if (best.size() < s.want) {
      best.emplace_back(gap, k);
      return;
    }
    auto low = std::min_element(best.begin(), best.end(), [](const auto& x, const auto& y) { return x.first < y.first; });
    if (gap > low->first) *low = {gap, k};
  };
  // evaluates a case on both tree sets: whether it reaches the node (then its branch is set), and
  // takes it when the results differ
  auto evaluate = [&](const StepTwoCase& k, int& branch) {
    ++f.attempts;
    const t4::Draw& d = std::get<0>(k);
    if (!t4::detail::in_range(d)) return false;
    if (!two) {
      const Outcome a = step1_outcome(original, s.tree, s.node, d);
      if (!a.reached) return false;
      branch = a.branch;
      take(step1_gap(a.s1, step1_outcome(mutant, s.tree, s.node, d).s1), k);
      return true;
    }
    const NoProbe none;
    const auto r = otg::type4::step1(original, t4::problem(d), none, none, none);
    if (r.status != Status::ok) return false;
    const Outcome a = step2_outcome(original, s.node, k, r);
    if (!a.reached) return false;
    branch = a.branch;
    take(step2_gap(a, step2_outcome(mutant, s.node, k, r)), k);
    return true;
  };
  auto done = [&] { return beyond() >= s.want || f.attempts >= s.budget; };
  auto keep = [&](const StepTwoCase& k, int branch) {
    auto& v = side[branch == 0 ? 0 : 1];
    constexpr std::size_t kPool = 256;
    if (v.size() < kPool) v.push_back({k, branch});
    else v[static_cast<std::size_t>(u01(rng) * kPool)] = {k, branch};
  };
  std::vector<StepTwoCase> start;
  if (two) start = step2_witnesses;
  else
    for (const auto& d : step1_witnesses) start.emplace_back(d, 0, 0.5);
  f.witnesses = start.size();
  for (const auto& k : start) {
    int b = -1;
    if (evaluate(k, b)) keep(k, b);
    if (done()) break;
  }
  // the target moved by (1 + m)^(+-1), m = 10^U(-12, 0)
  auto move_target = [&](StepTwoCase k) {
    t4::Draw& d = std::get<0>(k);
    const double mag = std::pow(10.0, -12 * u01(rng));
    d.pt = d.p + (d.pt - d.p) * (u01(rng) < 0.5 ? 1 / (1 + mag) : 1 + mag);
    return k;
  };
  auto pick = [&](const std::vector<Point>& v) -> const Point& { return v[static_cast<std::size_t>(u01(rng) * v.size())]; };
  while (!done()) {
    const bool both = s.decision && !side[0].empty() && !side[1].empty();
    const double mode = u01(rng);
    if (both && mode < 0.4) {
      // bisection across the decision
      Point lo = pick(side[0]), hi = pick(side[1]);
      for (int step = 0; step < 48 && !done(); ++step) {
        StepTwoCase m{between(std::get<0>(lo.k), std::get<0>(hi.k), 0.5), std::get<1>(u01(rng) < 0.5 ? lo.k : hi.k),
                      (std::get<2>(lo.k) + std::get<2>(hi.k)) / 2};
        int b = -1;
        if (!evaluate(m, b) || b < 0) break;
        (b == 0 ? lo : hi) = {m, b};
        int bt = -1;
        const StepTwoCase moved = move_target(m);
        if (evaluate(moved, bt) && bt >= 0 && u01(rng) < 0.05) keep(moved, bt);
      }
      keep(lo.k, lo.branch);
      keep(hi.k, hi.branch);
      continue;
    }
    // a perturbed case: one taken (climbing towards larger differences), or a witness
    StepTwoCase k;
    if (!best.empty() && mode < 0.7) {
      k = best[static_cast<std::size_t>(u01(rng) * best.size())].second;
    } else {
      const auto& pool = side[1].empty() || (!side[0].empty() && u01(rng) < 0.5) ? side[0] : side[1];
      if (pool.empty()) break;
      k = pick(pool).k;
    }
    std::get<0>(k) = steering::perturb(std::get<0>(k), rng);
    if (two && u01(rng) < 0.3) std::get<2>(k) = u01(rng);
    int b = -1;
    if (evaluate(k, b)) keep(k, b);
  }
  std::sort(best.begin(), best.end(), [](const auto& x, const auto& y) { return x.first > y.first; });
  for (const auto& [gap, k] : best) {
    if (two) f.step2.push_back(k);
    else f.step1.push_back(std::get<0>(k));
  }
  f.largest_gap = best.empty() ? 0 : best.front().first;
  return f;
}

}  // namespace otg::verify::directed
