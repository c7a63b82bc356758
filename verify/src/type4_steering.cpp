// Steered sampling for the Type IV Step 1 trees (steering.hpp).
#include <bitset>
#include <cmath>
#include <random>

#include "steering.hpp"

#include <otg/verify/type4_step2_checks.hpp>

namespace otg::verify::steering {

type4::Draw perturb(const type4::Draw& w, std::mt19937_64& rng) {
  std::uniform_real_distribution<double> u01(0, 1);
  auto factor = [&] {  // (1 + m)^(+-1), m = 10^U(-12, 0): small moves and factors up to 2
    const double mag = std::pow(10.0, -12 * u01(rng));
    return u01(rng) < 0.5 ? 1 / (1 + mag) : 1 + mag;
  };
  auto nudge = [&](double x, double scale) {  // relative, or absolute where x is 0
    return x != 0 && u01(rng) < 0.9 ? x * factor() : x + (factor() - 1) * scale;
  };
  type4::Draw d = w;
  const int what = static_cast<int>(u01(rng) * 8);
  if (what == 0 || what == 7) d.pt = d.p + (w.pt - w.p) * factor();
  if (what == 1 || what == 7) d.v = nudge(w.v, w.vmax);
  if (what == 2 || what == 7) d.a = nudge(w.a, w.amax);
  if (what == 3 || what == 7) d.vt = nudge(w.vt, w.vmax);
  if (what == 4) d.vmax = w.vmax * factor();
  if (what == 5) d.amax = w.amax * factor();
  if (what == 6) d.jmax = w.jmax * factor();
  d.vt = std::fmax(-d.vmax, std::fmin(d.vmax, d.vt));
  return d;
}

namespace {

namespace t4 = type4;

template <class Tree>
Trace trace(const t4::Draw& d) {
  Trace tr;
  auto c = otg::type4::Context<double>::from(t4::problem(d));
  (void)Tree::evaluate(c, tr);
  return tr;
}


template <class Tree, class Probe, class Check>
void steer_tree(Probe& counted, std::uint64_t seed, std::uint64_t budget, Check&& check,
                std::vector<Outcome>& out) {
  std::vector<int> unhit;
  for (int k = 0; k < Tree::edge_count; ++k)
    if (counted.edges[static_cast<std::size_t>(k)] == 0) unhit.push_back(k);
  if (unhit.empty()) return;
  std::mt19937_64 rng(seed * 1000003 + 4);
  std::uniform_real_distribution<double> u01(0, 1);
  constexpr std::size_t kPool = 16;
  std::vector<std::vector<t4::Draw>> pool(static_cast<std::size_t>(Tree::node_count));
  auto remember = [&](const t4::Draw& d, const Trace& tr) {
    for (int n = 0; n < Tree::node_count; ++n) {
      if (!tr.nodes.test(static_cast<std::size_t>(n))) continue;
      auto& p = pool[static_cast<std::size_t>(n)];
      if (p.size() < kPool) p.push_back(d);
      else p[static_cast<std::size_t>(u01(rng) * kPool)] = d;  // keep the pool moving
    }
  };
  std::vector<Outcome> outcome(unhit.size());
  std::vector<bool> done(unhit.size(), false);
  // problems constructed on the trees' measure-zero thresholds (step1_threshold_problem), which
  // neither draws nor perturbations of them hit (an equality of two derived values, or two tests
  // of one threshold rounding apart), and in the narrow target bands of the ramp families
  // (step1_ramp_problem: the three ramps, the down-first ramp's second solution), which draws
  // reach a few times in 10^6 cases; in turn, for up to a tenth of the budget
  std::mt19937_64 trng(seed * 1000003 + 6);
  std::uint64_t constructed = 0;
  std::vector<bool> by_construction(unhit.size(), false);
  for (std::size_t left = unhit.size(); left > 0 && constructed < budget / 10; ++constructed) {
    const t4::Draw d = t4::constructed_problem(static_cast<int>(constructed % t4::kStep1ConstructedKinds),
                                               [&] { return u01(trng); });
    const Trace tr = trace<Tree>(d);
    for (std::size_t i = 0; i < unhit.size(); ++i) {
      if (done[i] || !tr.edges.test(static_cast<std::size_t>(unhit[i]))) continue;
      outcome[i].hit = done[i] = by_construction[i] = true;
      outcome[i].attempts = constructed + 1;
      if (const auto f = check(d)) outcome[i].failure = *f;
      --left;
    }
  }
  // witnesses from drawn cases
  rc::Random random(seed * 7919 + 4);
  std::uint64_t drawn = 0;
  for (; drawn < budget; ++drawn) {
    const t4::Draw d = t4::problems()(random.split(), rc::kNominalSize).value();
    remember(d, trace<Tree>(d));
    bool all = true;
    for (std::size_t i = 0; i < unhit.size(); ++i)
      all = all && (done[i] || pool[static_cast<std::size_t>(Tree::edges[unhit[i]].from)].size() >= kPool);
    if (all) break;
  }
  for (bool progress = true; progress;) {
    progress = false;
    for (std::size_t i = 0; i < unhit.size(); ++i) {
      if (done[i]) continue;
      const int k = unhit[i];
      auto& o = outcome[i];
      if (counted.edges[static_cast<std::size_t>(k)] != 0) {  // by the check of a steered case
        o.hit = done[i] = true;
        continue;
      }
      const auto& witnesses = pool[static_cast<std::size_t>(Tree::edges[k].from)];
      while (!witnesses.empty() && o.attempts < budget) {  // the budget over all sweeps
        const t4::Draw d = perturb(witnesses[static_cast<std::size_t>(u01(rng) * witnesses.size())], rng);
        if (!t4::detail::in_range(d)) continue;
        ++o.attempts;
        const Trace tr = trace<Tree>(d);
        remember(d, tr);
        if (!tr.edges.test(static_cast<std::size_t>(k))) continue;
        o.hit = true;
        if (const auto f = check(d)) o.failure = *f;
        done[i] = progress = true;
        break;
      }
    }
  }
  for (std::size_t i = 0; i < unhit.size(); ++i) {
    const int k = unhit[i];
    auto& o = outcome[i];
    o.tree = Tree::name;
    o.edge = std::string(Tree::nodes[Tree::edges[k].from].id) + " -> " + Tree::nodes[Tree::edges[k].to].id +
             (Tree::edges[k].branch ? " (then)" : " (else)");
    // the tree's draws are counted with its first edge (the constructed ones unless they hit it)
    if (i == 0) o.attempts += drawn + (by_construction[0] ? 0 : constructed);
    out.push_back(o);
  }
}

}  // namespace

std::vector<Outcome> steer_tree2(
    type4::Probes& probes, std::uint64_t seed, std::uint64_t budget_per_edge,
    const std::function<std::optional<std::string>(const type4::Draw&, int, double)>& check) {
  using Tree = gen::type4::Tree2;
  std::vector<Outcome> out;
  std::mt19937_64 rng(seed * 1000003 + 5);
  std::uniform_real_distribution<double> u01(0, 1);
  rc::Random random(seed * 7919 + 5);
  for (int k = 0; k < Tree::edge_count; ++k) {
    if (probes.t2.edges[static_cast<std::size_t>(k)] != 0) continue;
    Outcome o;
    o.tree = Tree::name;
    o.edge = std::string(Tree::nodes[Tree::edges[k].from].id) + " -> " + Tree::nodes[Tree::edges[k].to].id +
             (Tree::edges[k].branch ? " (then)" : " (else)");
    while (!o.hit && o.attempts < budget_per_edge) {
      ++o.attempts;
      t4::Draw d;
      if (o.attempts % 2 == 0) {
        const double u[5] = {u01(rng), u01(rng), u01(rng), u01(rng), u01(rng)};
        d = t4::threshold_problem(u, u01(rng) < 0.5 ? 1.0 : -1.0);
      } else {
        d = perturb(t4::problems()(random.split(), rc::kNominalSize).value(), rng);
        if (!t4::detail::in_range(d)) continue;
      }
      const int which = static_cast<int>(u01(rng) * kStep2Times);
      const double u = u01(rng);
      const NoProbe none;
      const auto r = otg::type4::step1(t4::problem(d), none, none, none);
      if (r.status != Status::ok) continue;
      auto c = otg::type4::Context<double>::from(t4::problem(d), step2_time(r, which, u, otg::time_precision(t4::problem(d))));
      Trace tr;
      (void)Tree::evaluate(c, tr);
      if (!tr.edges.test(static_cast<std::size_t>(k))) continue;
      o.hit = true;
      if (const auto f = check(d, which, u)) o.failure = *f;
    }
    out.push_back(o);
  }
  return out;
}

std::vector<Outcome> steer_type4(type4::Probes& probes, std::uint64_t seed, std::uint64_t budget_per_edge,
                                 const std::function<std::optional<std::string>(const type4::Draw&)>& check) {
  std::vector<Outcome> out;
  steer_tree<gen::type4::Tree1A>(probes.t1a, seed, budget_per_edge, check, out);
  steer_tree<gen::type4::Tree1B>(probes.t1b, seed, budget_per_edge, check, out);
  steer_tree<gen::type4::Tree1C>(probes.t1c, seed, budget_per_edge, check, out);
  return out;
}

}  // namespace otg::verify::steering
