#include "steering.hpp"

#include <bitset>
#include <cmath>
#include <random>

namespace otg::verify::steering {

namespace {

namespace t2 = type2;

// One evaluation of tree `Tree` for the case (step 1 trees: the problem; tree 2: the problem at
// the duration step2_time(choice, u) chooses).
template <class Tree>
Trace trace(const t2::Draw& d, int choice, double u) {
  Trace tr;
  const auto q = t2::problem(d);
  // the trees run on the problem in its own units, as the steps run them (units.hpp)
  const otg::Units units = otg::units_of(q);
  const auto n = otg::normalized(q, units);
  if constexpr (Tree::computes == TreeKind::profile) {
    const auto r = otg::type2::step1(q);
    if (r.status != Status::ok) return tr;
    const double t = step2_time(r, choice, u, otg::time_precision(q));
    auto c = otg::type2::Context<double>::from(n, otg::to_units(t, units.time));
    (void)Tree::evaluate(c, tr);
  } else {
    auto c = otg::type2::Context<double>::from(n);
    (void)Tree::evaluate(c, tr);
  }
  return tr;
}

t2::Draw perturb(const t2::Draw& w, std::mt19937_64& rng) {
  std::uniform_real_distribution<double> u01(0, 1);
  auto factor = [&] {
    const double mag = std::pow(10.0, -1 - 11 * u01(rng));  // 1e-12 .. 1e-1
    return 1 + (u01(rng) < 0.5 ? -mag : mag);
  };
  t2::Draw d = w;
  const int what = static_cast<int>(u01(rng) * 4);
  if (what == 0 || what == 3) d.pt = d.p + (w.pt - w.p) * factor();
  if (what == 1 || what == 3) d.v = w.v * factor() + (u01(rng) < 0.1 ? (u01(rng) - 0.5) * 1e-9 : 0);
  if (what == 2 || what == 3) d.vt = std::fmax(-d.vmax, std::fmin(d.vmax, w.vt * factor()));
  return d;
}

template <class Tree, class Probe, class Check>
void steer_tree(Probe& counted, std::uint64_t seed, std::uint64_t budget, Check&& check,
                std::vector<Outcome>& out) {
  for (int k = 0; k < Tree::edge_count; ++k) {
    if (counted.edges[static_cast<std::size_t>(k)] != 0) continue;
    const int from = Tree::edges[k].from;
    Outcome o;
    o.tree = Tree::name;
    o.edge = std::string(Tree::nodes[from].id) + " -> " + Tree::nodes[Tree::edges[k].to].id +
             (Tree::edges[k].branch ? " (then)" : " (else)");
    std::mt19937_64 rng(seed * 1000003 + static_cast<std::uint64_t>(k));
    rc::Random random(seed * 7919 + static_cast<std::uint64_t>(k));
    std::uniform_real_distribution<double> u01(0, 1);
    // a witness: a drawn case that reaches the source node
    std::vector<std::tuple<t2::Draw, int, double>> witnesses;
    for (std::uint64_t i = 0; i < budget && witnesses.size() < 64; ++i, ++o.attempts) {
      const t2::Draw d = t2::problems()(random.split(), rc::kNominalSize).value();
      const int choice = static_cast<int>(u01(rng) * 7);
      const double u = u01(rng);
      const Trace tr = trace<Tree>(d, choice, u);
      if (tr.edges.test(static_cast<std::size_t>(k))) { witnesses.clear(); witnesses.emplace_back(d, choice, u); break; }
      if (tr.nodes.test(static_cast<std::size_t>(from))) witnesses.emplace_back(d, choice, u);
    }
    // perturb the witnesses until the edge is taken
    for (std::uint64_t i = 0; !witnesses.empty() && i < budget; ++i, ++o.attempts) {
      const auto& [w, choice, u] = witnesses[i % witnesses.size()];
      const t2::Draw d = i == 0 ? w : perturb(w, rng);
      if (!trace<Tree>(d, choice, u).edges.test(static_cast<std::size_t>(k))) continue;
      o.hit = true;
      if (const auto f = check(d, choice, u)) o.failure = *f;
      break;
    }
    out.push_back(o);
  }
}

}  // namespace

std::vector<Outcome> steer_type2(type2::Probes& probes, std::uint64_t seed,
                                 std::uint64_t budget_per_edge) {
  std::vector<Outcome> out;
  auto step1 = [&](const t2::Draw& d, int, double) { return t2::check_step1(d, probes); };
  auto step2 = [&](const t2::Draw& d, int choice, double u) {
    return t2::check_step2_outside(d, choice, u, probes);
  };
  steer_tree<gen::type2::Tree1A>(probes.t1a, seed, budget_per_edge, step1, out);
  steer_tree<gen::type2::Tree1B>(probes.t1b, seed, budget_per_edge, step1, out);
  steer_tree<gen::type2::Tree1C>(probes.t1c, seed, budget_per_edge, step1, out);
  steer_tree<gen::type2::Tree2>(probes.t2, seed, budget_per_edge, step2, out);
  return out;
}

}  // namespace otg::verify::steering
