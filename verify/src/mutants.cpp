#include "mutants.hpp"

#include <algorithm>
#include <cctype>
#include <atomic>
#include <chrono>
#include <fstream>
#include <memory>
#include <mutex>
#include <optional>
#include <random>
#include <set>
#include <sstream>
#include <stdexcept>
#include <thread>
#include <tuple>

#include <rapidcheck.h>

#include <otg/codegen/validate.hpp>
#include <otg/verify/interpreter.hpp>
#include <otg/verify/random_gen.hpp>
#include <otg/verify/step2_times.hpp>
#include <otg/verify/type2_boundary_checks.hpp>
#include <otg/verify/type4_checks.hpp>
#include <otg/verify/type4_step2_checks.hpp>

#include "steering.hpp"
#include "type4_directed.hpp"
#include "watchdog.hpp"

#ifndef OTG_SOURCE_DIR
#define OTG_SOURCE_DIR "."
#endif

namespace otg::verify::mutants {

namespace {

namespace t2 = type2;
namespace t4 = type4;
using codegen::Family;
using codegen::Node;
using codegen::Tree;

// ---------------------------------------------------------------------------------------------
// Operators

// "lhs OP rhs" split at its comparison operator (expressions contain no '<' or '>').
struct SplitPredicate {
  std::string lhs, op, rhs;
};

std::string trim(const std::string& s) {
  const auto b = s.find_first_not_of(" \t");
  if (b == std::string::npos) return "";
  const auto e = s.find_last_not_of(" \t");
  return s.substr(b, e - b + 1);
}

std::optional<SplitPredicate> split(const std::string& text) {
  const auto k = text.find_first_of("<>");
  if (k == std::string::npos) return std::nullopt;
  const std::size_t len = k + 1 < text.size() && text[k + 1] == '=' ? 2 : 1;
  return SplitPredicate{trim(text.substr(0, k)), text.substr(k, len), trim(text.substr(k + len))};
}

std::string flipped(const std::string& op) {
  if (op == "<") return ">";
  if (op == "<=") return ">=";
  if (op == ">") return "<";
  return "<=";
}

// The threshold shift: rhs -> (rhs) +- 1e-3 * (abs(rhs) + 1e-3): relative 1e-3, with a floor of
// 1e-6 so that a zero threshold moves too.
std::string shifted(const SplitPredicate& p, bool up) {
  return p.lhs + " " + p.op + " (" + p.rhs + ") " + (up ? "+" : "-") + " 1e-3 * (abs(" + p.rhs + ") + 1e-3)";
}

std::string code_span(const std::string& s) { return "`" + s + "`"; }

std::string upper(std::string s) {
  for (char& c : s) c = static_cast<char>(std::toupper(static_cast<unsigned char>(c)));
  return s;
}

}  // namespace

const char* kind_name(Kind k) noexcept {
  switch (k) {
    case Kind::flip: return "flip";
    case Kind::shift_up: return "shift+";
    case Kind::shift_down: return "shift-";
    case Kind::swap: return "swap";
    case Kind::profile: return "profile";
    case Kind::drop: return "drop";
  }
  return "?";
}

std::vector<Mutant> enumerate(const Family& family) {
  std::vector<Mutant> out;
  std::set<std::string> prelude_done;  // a prelude node is one declaration: mutated once, in every tree
  for (std::size_t ti = 0; ti < family.trees.size(); ++ti) {
    const Tree& tree = family.trees[ti];
    for (std::size_t ni = 0; ni < tree.nodes.size(); ++ni) {
      const Node& n = tree.nodes[ni];
      if (!n.origin.empty() && !prelude_done.insert(n.origin).second) continue;
      Mutant base;
      base.tree = n.origin.empty() ? tree.name : std::string(kPreludeTree);
      base.node = n.origin.empty() ? n.id : std::string(kPreludeTree) + "." + n.origin;
      base.origin = n.origin;
      base.tree_index = static_cast<int>(ti);
      base.node_index = static_cast<int>(ni);
      auto add = [&](Mutant m, const std::string& suffix) {
        m.id = m.node + ":" + suffix;
        out.push_back(std::move(m));
      };
      if (n.is_leaf()) {
        std::vector<std::string> profiles{"None"};
        for (const auto& p : family.profiles) profiles.push_back(p.name);
        for (std::size_t k = 0; k < n.leaf.size(); ++k)
          for (const std::string& p : profiles) {
            if (p == n.leaf[k]) continue;
            Mutant m = base;
            m.kind = Kind::profile;
            m.leaf_position = static_cast<int>(k);
            m.new_profile = p;
            m.description = "leaf profile " + n.leaf[k] + " becomes " + p;
            add(m, (k == 0 ? std::string("profile=") : "profile[" + std::to_string(k + 1) + "]=") + p);
          }
        continue;
      }
      if (const auto sp = split(n.if_text)) {
        Mutant m = base;
        m.kind = Kind::flip;
        m.new_if = sp->lhs + " " + flipped(sp->op) + " " + sp->rhs;
        m.description = "if " + code_span(n.if_text) + " becomes " + code_span(m.new_if);
        add(m, "flip");
        for (bool up : {true, false}) {
          m.kind = up ? Kind::shift_up : Kind::shift_down;
          m.new_if = shifted(*sp, up);
          m.description = "if " + code_span(n.if_text) + " becomes " + code_span(m.new_if);
          add(m, up ? "shift+" : "shift-");
        }
      }
      {
        Mutant m = base;
        m.kind = Kind::swap;
        const auto local = [&](const std::string& to) {  // a prelude edge in the prelude's own terms
          if (n.origin.empty()) return to;
          if (to == tree.body_root) return std::string(codegen::kPreludeExit);
          return to.substr(to.find('.') + 1);
        };
        m.description = "then goes to " + local(n.else_edge.to) + ", else to " + local(n.then_edge.to) +
                        " (the actions stay on their edges)";
        add(m, "swap");
      }
      for (bool then_branch : {true, false}) {
        const codegen::EdgeSpec& e = then_branch ? n.then_edge : n.else_edge;
        for (std::size_t k = 0; k < e.actions.size(); ++k) {
          Mutant m = base;
          m.kind = Kind::drop;
          m.then_branch = then_branch;
          m.action_index = static_cast<int>(k);
          codegen::EdgeSpec one;
          one.actions = {e.actions[k]};
          m.description = std::string(then_branch ? "then" : "else") + " edge loses action " +
                          std::to_string(k + 1) + " " + code_span(codegen::actions_text(one));
          add(m, std::string("drop-") + (then_branch ? "then" : "else") + "-" + std::to_string(k + 1));
        }
      }
    }
  }
  return out;
}

bool mutates(const Mutant& m, const Tree& tree, int tree_index, int node_index) {
  if (m.origin.empty()) return tree_index == m.tree_index && node_index == m.node_index;
  return tree.nodes.at(static_cast<std::size_t>(node_index)).origin == m.origin;
}

Family apply(const Family& family, const Mutant& m, codegen::Diagnostics& diags) {
  Family f = family;
  for (std::size_t ti = 0; ti < f.trees.size(); ++ti) {
    Tree& t = f.trees[ti];
    for (std::size_t ni = 0; ni < t.nodes.size(); ++ni) {
      if (!mutates(m, t, static_cast<int>(ti), static_cast<int>(ni))) continue;
      Node& n = t.nodes[ni];
      switch (m.kind) {
        case Kind::flip:
        case Kind::shift_up:
        case Kind::shift_down: n.if_text = m.new_if; break;
        case Kind::swap: std::swap(n.then_edge.to, n.else_edge.to); break;
        case Kind::profile: n.leaf.at(static_cast<std::size_t>(m.leaf_position)) = m.new_profile; break;
        case Kind::drop: {
          auto& actions = (m.then_branch ? n.then_edge : n.else_edge).actions;
          actions.erase(actions.begin() + m.action_index);
          break;
        }
      }
    }
  }
  codegen::validate_family(f, diags);
  return f;
}

std::map<std::string, std::string> read_equivalents(const std::filesystem::path& file) {
  std::ifstream in(file);
  if (!in) throw std::runtime_error("cannot read the equivalence table " + file.string());
  std::map<std::string, std::string> r;
  std::string line;
  bool in_section = false;  // the table is in the section "## Equivalent mutants"
  while (std::getline(in, line)) {
    if (line.rfind("## ", 0) == 0) in_section = trim(line.substr(3)) == "Equivalent mutants";
    if (!in_section || line.empty() || line[0] != '|') continue;
    std::vector<std::string> cells;
    std::size_t pos = 1;
    for (std::size_t bar; (bar = line.find('|', pos)) != std::string::npos; pos = bar + 1)
      cells.push_back(trim(line.substr(pos, bar - pos)));
    if (cells.size() < 2) continue;
    const std::string& id = cells[0];
    if (id.size() < 3 || id.front() != '`' || id.back() != '`' || id.find(':') == std::string::npos ||
        id.find_first_of("` ", 1) != id.size() - 1)
      continue;
    r[id.substr(1, id.size() - 2)] = cells[1];
  }
  return r;
}

Options default_options(const std::string& family) {
  Options o;
  o.source_root = OTG_SOURCE_DIR;
  o.trees_dir = o.source_root / "trees" / family;
  o.equivalents = o.source_root / "verify" / (family == "type2" ? "MUTANTS.md" : "MUTANTS_" + upper(family) + ".md");
  return o;
}

namespace {

// ---------------------------------------------------------------------------------------------
// Checks

const char* const kCheckNames[] = {"step1_oracle", "step2_outside", "step2_inside", "boundary"};

template <class Case>
std::vector<Case> draw(const rc::Gen<Case>& gen, std::uint64_t seed, std::uint64_t salt, std::uint64_t n) {
  std::vector<Case> r;
  r.reserve(n);
  rc::Random random(seed * 0x9E3779B97F4A7C15ull + salt);
  for (std::uint64_t i = 0; i < n; ++i) {
    rc::Random split = random.split();
    r.push_back(gen(split, static_cast<int>(i % 101)).value());
  }
  return r;
}

// The cases of the four checks (step1_oracle, step2_outside, step2_inside, boundary), each list of
// its own length: a problem; with a duration choice and u in [0, 1); and a relative segment.
template <class Draw>
struct CaseLists {
  using WithTime = std::tuple<Draw, int, double>;
  using SegmentCase = std::tuple<Draw, int, double, double>;
  std::vector<Draw> step1;
  std::vector<WithTime> outside, inside;
  std::vector<SegmentCase> boundary;

  std::size_t size(int check) const {
    return check == 0 ? step1.size() : check == 1 ? outside.size() : check == 2 ? inside.size() : boundary.size();
  }
  // the n drawn cases of each check (salts 1-4, as verify/src/run.cpp and type4_run.cpp)
  void draw(const rc::Gen<Draw>& problems, const rc::Gen<int>& which, const rc::Gen<double>& u, std::uint64_t seed,
            std::uint64_t n) {
    const auto with_time = rc::gen::tuple(problems, which, u);
    const auto segments = rc::gen::tuple(problems, which, u, rc::gen::element(1e-6, 1e-3, 1e-1));
    step1 = mutants::draw<Draw>(problems, seed, 1, n);
    outside = mutants::draw<WithTime>(with_time, seed, 2, n);
    inside = mutants::draw<WithTime>(with_time, seed, 3, n);
    boundary = mutants::draw<SegmentCase>(segments, seed, 4, n);
  }
};

// The nodes the unmutated trees' evaluations reach on each case of each check, as one bit per node
// of the four trees (t1a's nodes first, then t1b, t1c, t2: Visits::base). A mutant of node N
// evaluates every case whose evaluations do not reach N exactly as the unmutated trees do (the
// evaluations and the checks are deterministic), so it runs only the cases that reach N: the
// same verdicts as running all of them, in a fraction of the time.
struct Visits {
  int words = 0;
  int base[4] = {0, 0, 0, 0};
  std::vector<std::uint64_t> bits;  // [check][case][word]
  std::uint64_t cases = 0;

  template <class Trees>
  Visits(const Trees& t, std::uint64_t n) : cases(n) {
    base[1] = t.t1a.node_count;
    base[2] = base[1] + t.t1b.node_count;
    base[3] = base[2] + t.t1c.node_count;
    words = (base[3] + t.t2.node_count + 63) / 64;
    bits.assign(static_cast<std::size_t>(4 * n * static_cast<std::uint64_t>(words)), 0);
  }
  std::uint64_t* at(int check, std::uint64_t i) {
    return bits.data() + (static_cast<std::uint64_t>(check) * cases + i) * static_cast<std::uint64_t>(words);
  }
  bool reached(int check, std::uint64_t i, int bit) const {
    const std::uint64_t w = (static_cast<std::uint64_t>(check) * cases + i) * static_cast<std::uint64_t>(words);
    return (bits[static_cast<std::size_t>(w + static_cast<std::uint64_t>(bit >> 6))] >> (bit & 63)) & 1u;
  }
};

// The checks of one family on an interpreted tree set. Case i of check k is the case of
// `otg verify [--family F] --seed S --samples N` (verify/src/run.cpp, type4_run.cpp): drawn from
// the i-th split of Random(seed * 0x9E3779B97F4A7C15 + k + 1) with size i % 101.
struct Type2Checks {
  using Trees = InterpretedTrees;
  using Probes = DynamicProbes;
  static constexpr bool kDirected = false;
  struct Cases : CaseLists<t2::Draw> {
    nlohmann::json extra() const { return nlohmann::json::object(); }
  };

  static Cases draw_cases(std::uint64_t seed, std::uint64_t n, const Trees&) {
    Cases c;
    c.draw(t2::problems(), t2::uniform_int(0, 7), t2::unit(), seed, n);
    return c;
  }

  static t2::Failure run(int check, const Cases& cases, std::uint64_t i, const Trees& trees, Probes& pr,
                         bool& applicable) {
    switch (check) {
      case 0: return t2::check_step1(trees, cases.step1[i], pr);
      case 1: {
        const auto& x = cases.outside[i];
        return t2::check_step2_outside(trees, std::get<0>(x), std::get<1>(x), std::get<2>(x), pr);
      }
      case 2: {
        const auto& x = cases.inside[i];
        return t2::check_step2_inside(trees, std::get<0>(x), std::get<2>(x), pr, applicable);
      }
      default: {
        const auto& x = cases.boundary[i];
        return t2::check_boundary(
            trees, t2::boundary_case(trees, std::get<0>(x), std::get<1>(x), std::get<2>(x), std::get<3>(x)),
            pr, applicable);
      }
    }
  }
};

// Type IV: the checks of type4_run.cpp without `precision` (it runs the generated trees in
// cpp_bin_float_50, which the interpreter does not evaluate) and `sync` (otg::calculate, on the
// generated trees). The drawn cases reach the rare parts of the trees (the ends of inoperative
// intervals, the measure-zero thresholds) a few times in 10^5 or never, so the case lists also
// hold, after the drawn ones:
//  - constructed problems, a tenth of N per check: on the Step 1 trees' measure-zero thresholds
//    and in the ramp families' narrow target bands (type4_step2_checks.hpp,
//    step1_threshold_problem and step1_ramp_problem, the three kinds of each), and on tree 2's
//    (threshold_problem), in turn, at the durations of step2_times.hpp;
//  - steered problems: for every edge of the four trees that no drawn or constructed case takes,
//    the case the steering of `otg verify` finds for it (verify/src/steering.hpp, budget 10^5
//    evaluations per edge), when the trees are the generated ones (the steering traces those).
struct Type4Checks {
  using Trees = Type4InterpretedTrees;
  using Probes = Type4DynamicProbes;
  static constexpr bool kDirected = true;
  struct Cases : CaseLists<t4::Draw> {
    std::uint64_t drawn = 0, constructed = 0, steered_step1 = 0, steered_tree2 = 0;
    std::vector<std::string> never_hit;  // edges neither drawn, constructed nor steered cases take
    bool steering = false;
    nlohmann::json extra() const {
      return {{"drawn_cases_per_check", drawn},
              {"constructed_cases_per_check", constructed},
              {"steering", steering},
              {"steered_step1_cases", steered_step1},
              {"steered_tree2_cases", steered_tree2},
              {"edges_never_hit", never_hit}};
    }
  };

  static constexpr std::uint64_t kSteeringBudget = 100000;

  static Cases draw_cases(std::uint64_t seed, std::uint64_t n, const Trees& trees) {
    Cases c;
    c.draw(t4::problems(), uniform_int(0, kStep2Times), unit(), seed, n);
    c.drawn = n;
    // constructed
    std::mt19937_64 rng(seed * 1000003 + 9);
    std::uniform_real_distribution<double> u01(0, 1);
    c.constructed = n / 10;
    for (std::uint64_t i = 0; i < c.constructed; ++i) {
      const t4::Draw d = t4::constructed_problem(static_cast<int>(i % t4::kConstructedKinds), [&] { return u01(rng); });
      const int which = static_cast<int>(i / t4::kConstructedKinds % kStep2Times);
      const double u = u01(rng);
      c.step1.push_back(d);
      c.outside.emplace_back(d, which, u);
      c.inside.emplace_back(d, which, u);
      c.boundary.emplace_back(d, which, u, i % 2 == 0 ? 1e-6 : 1e-3);
    }
    // steered: the edges of the generated trees (the same as the interpreted ones when the
    // hashes agree) that no case above takes
    const otg::type4::GeneratedTrees generated;
    c.steering = std::string(trees.t1a.sha256) == gen::type4::Tree1A::sha256 &&
                 std::string(trees.t1b.sha256) == gen::type4::Tree1B::sha256 &&
                 std::string(trees.t1c.sha256) == gen::type4::Tree1C::sha256 &&
                 std::string(trees.t2.sha256) == gen::type4::Tree2::sha256;
    if (!c.steering) return c;
    t4::Probes probes;
    const NoProbe none;
    for (const t4::Draw& d : c.step1) (void)otg::type4::step1(generated, t4::problem(d), probes.t1a, probes.t1b, probes.t1c);
    auto tree2 = [&](const t4::Draw& d, int which, double u) {
      const auto q = t4::problem(d);
      const auto r = otg::type4::step1(generated, q, none, none, none);
      if (r.status != Status::ok) return;
      DofTrajectory<double> tr;
      gen::type4::Profile prof{};
      (void)otg::type4::step2(generated, q, step2_time(r, which, u, otg::time_precision(q)), tr, prof, probes.t2);
    };
    for (const auto& x : c.outside) tree2(std::get<0>(x), std::get<1>(x), std::get<2>(x));
    const auto s1 = steering::steer_type4(probes, seed, kSteeringBudget, [&](const t4::Draw& d) {
      c.step1.push_back(d);
      c.outside.emplace_back(d, 0, 0.5);
      c.inside.emplace_back(d, 0, 0.5);
      c.boundary.emplace_back(d, 0, 0.5, 1e-3);
      ++c.steered_step1;
      return std::optional<std::string>();
    });
    const auto s2 = steering::steer_tree2(probes, seed, kSteeringBudget, [&](const t4::Draw& d, int which, double u) {
      c.outside.emplace_back(d, which, u);
      c.boundary.emplace_back(d, which, u, 1e-6);
      ++c.steered_tree2;
      return std::optional<std::string>();
    });
    for (const auto* list : {&s1, &s2})
      for (const auto& o : *list)
        if (!o.hit) c.never_hit.push_back(o.tree + ": " + o.edge);
    return c;
  }

  // The directed cases of a mutant of node `node` of tree `tree` (0 1A, 1B, 1C, 3 tree 2), from
  // the cases whose unmutated evaluation reaches it (bit `bit` of `visits`), as case lists: a
  // Step 1 problem in every check (each duration kind in turn), a tree-2 case in the Step 2 checks.
  static Cases directed_cases(const Trees& original, const Trees& mutant, int tree, int node, bool decision,
                              const Cases& cases, const Visits& visits, int bit, std::uint64_t seed,
                              std::uint64_t budget, nlohmann::json& record) {
    constexpr std::size_t kWitnesses = 256;
    std::vector<t4::Draw> w1;
    std::vector<directed::StepTwoCase> w2;
    const int check = tree == 3 ? 1 : 0;
    std::vector<std::uint64_t> reach;
    for (std::uint64_t i = 0; i < cases.size(check); ++i)
      if (visits.reached(check, i, bit)) reach.push_back(i);
    const std::size_t stride = std::max<std::size_t>(1, reach.size() / kWitnesses);
    for (std::size_t k = 0; k < reach.size() && w1.size() + w2.size() < kWitnesses; k += stride) {
      if (tree == 3) w2.push_back(cases.outside[reach[k]]);
      else w1.push_back(cases.step1[reach[k]]);
    }
    directed::Search s;
    s.tree = tree;
    s.node = node;
    s.decision = decision;
    s.seed = seed;
    s.budget = budget;
    const directed::Found f = directed::search(original, mutant, s, w1, w2);
    Cases c;
    for (std::size_t i = 0; i < f.step1.size(); ++i) {
      const t4::Draw& d = f.step1[i];
      c.step1.push_back(d);
      c.outside.emplace_back(d, static_cast<int>(i % kStep2Times), 0.5);
      c.inside.emplace_back(d, 0, 0.5);
      c.boundary.emplace_back(d, static_cast<int>(i % kStep2Times), 0.5, 1e-3);
    }
    for (const auto& k : f.step2) {
      c.outside.push_back(k);
      c.inside.push_back(k);
      c.boundary.emplace_back(std::get<0>(k), std::get<1>(k), std::get<2>(k), 1e-6);
    }
    record = {{"witnesses", f.witnesses}, {"attempts", f.attempts}, {"cases", f.step1.size() + f.step2.size()},
              {"largest_gap", f.largest_gap}};
    return c;
  }

  // Case i of a check as `otg verify --family type4 --replay CHECK --case JSON` reads it.
  static nlohmann::json case_json(const Cases& cases, int check, std::uint64_t i) {
    auto input = [](const t4::Draw& d) {
      return nlohmann::json{{"current_position", {d.p}},     {"current_velocity", {d.v}},
                            {"current_acceleration", {d.a}}, {"target_position", {d.pt}},
                            {"target_velocity", {d.vt}},     {"max_velocity", {d.vmax}},
                            {"max_acceleration", {d.amax}},  {"max_jerk", {d.jmax}}};
    };
    if (check == 0) return {{"input", input(cases.step1[i])}};
    if (check == 3) {
      const auto& x = cases.boundary[i];
      return {{"input", input(std::get<0>(x))}, {"choice", std::get<1>(x)}, {"u", std::get<2>(x)},
              {"relative_segment", std::get<3>(x)}};
    }
    const auto& x = check == 1 ? cases.outside[i] : cases.inside[i];
    return {{"input", input(std::get<0>(x))}, {"choice", std::get<1>(x)}, {"u", std::get<2>(x)}};
  }

  static t4::Failure run(int check, const Cases& cases, std::uint64_t i, const Trees& trees, Probes& pr,
                         bool& applicable) {
    t4::Step2Stats s2;
    switch (check) {
      case 0: {
        t4::Step1Stats s1;
        return t4::check_step1(trees, cases.step1[i], pr, s1, applicable);
      }
      case 1: {
        const auto& x = cases.outside[i];
        return t4::check_step2_outside(trees, std::get<0>(x), std::get<1>(x), std::get<2>(x), pr, s2, applicable);
      }
      case 2: {
        const auto& x = cases.inside[i];
        return t4::check_step2_inside(trees, std::get<0>(x), std::get<2>(x), pr, s2, applicable);
      }
      default: {
        const auto& x = cases.boundary[i];
        return t4::check_boundary(
            trees, t4::boundary_case(trees, std::get<0>(x), std::get<1>(x), std::get<2>(x), std::get<3>(x)),
            pr, applicable);
      }
    }
  }
};

struct Outcome {
  bool killed = false;
  nlohmann::json replay;    // a failure of the unmutated trees on a directed case: the case
  std::string check;        // the check that failed, or "domain" for a leaf-domain violation
  std::string during;       // domain: the check that was running
  std::uint64_t case_index = 0;
  std::string message;
  std::uint64_t cases_run = 0;  // cases evaluated (all checks) until the kill or the end
};

// Cases of each check on which the unmutated trees fail (they would kill every mutant; they are
// reported by the baseline and left out of the mutant runs).
using Excluded = std::vector<std::vector<bool>>;  // [check][case]


// Runs the checks in order on `trees`. A mutant run (all == nullptr) stops at the first failure
// or leaf-domain violation on a case not excluded; the baseline run (all != nullptr) runs every
// case and appends every failure to *all, marking it in `excluded`. A case the check discards
// (applicable false) fails nothing.
// skip_step1: the step1_oracle check is not run (it does not evaluate tree 2).
// The baseline run records the nodes reached per case in `visits` (its trees' visit pointers are
// set here); a mutant run of node bits `node_bits` (Visits: its node, in every tree that holds it)
// runs only the cases that reach one of them (all cases when empty).
// What the watchdog of a run names when one of its cases hangs: the mutant (or the baseline) and
// the command that runs it alone.
struct HangContext {
  const Options* options;
  std::string family;
  std::string mutant;  // "" for the baseline
};
std::string describe_hang(const void* p) {
  const HangContext& h = *static_cast<const HangContext*>(p);
  const Options& o = *h.options;
  return std::string(h.mutant.empty() ? "the unmutated trees" : "mutant " + h.mutant) + " (otg verify --mutants --family " +
         h.family + " --domain " + o.domain + " --seed " + std::to_string(o.seed) + " --samples " +
         std::to_string(o.samples) + (h.mutant.empty() ? std::string() : " --mutant-filter '" + h.mutant + "'") + ")";
}

template <class C>
Outcome run_checks(const typename C::Trees& trees_in, const typename C::Cases& cases, bool skip_step1,
                   Excluded& excluded, std::vector<Outcome>* all, Visits& visits,
                   const std::vector<int>& node_bits = {}, Watchdog* dog = nullptr,
                   const HangContext* hang = nullptr) {
  Outcome o;
  typename C::Trees trees = trees_in;  // (shares the interpreted storage; owns the visit pointers)
  typename C::Probes pr(trees);
  std::uint64_t violations = 0;
  for (int check = 0; check < 4; ++check) {
    if (check == 0 && skip_step1) continue;
    const std::uint64_t n = cases.size(check);
    for (std::uint64_t i = 0; i < n; ++i) {
      if (!all && excluded[static_cast<std::size_t>(check)][i]) continue;
      if (!all && !node_bits.empty() &&
          std::none_of(node_bits.begin(), node_bits.end(), [&](int b) { return visits.reached(check, i, b); }))
        continue;
      if (all) {
        std::uint64_t* v = visits.at(check, i);
        int k = 0;
        for (auto* t : {&trees.t1a, &trees.t1b, &trees.t1c, &trees.t2}) {
          t->visits = v;
          t->visit_base = visits.base[k++];
        }
      }
      ++o.cases_run;
      bool applicable = true;
      if (dog) dog->begin(kCheckNames[check], i, describe_hang, hang);
      const auto f = C::run(check, cases, i, trees, pr, applicable);
      if (dog) dog->end();
      Outcome x;
      if (f && applicable) {
        x.killed = true;
        x.check = kCheckNames[check];
        x.case_index = i;
        x.message = *f;
      } else if (pr.domain_violation_count() > violations) {
        x.killed = true;
        x.check = "domain";
        x.during = kCheckNames[check];
        x.case_index = i;
        x.message = "leaf domain violated: " + pr.first_domain_violation();
      }
      violations = pr.domain_violation_count();
      if (!x.killed) continue;
      if (!all) {
        x.cases_run = o.cases_run;
        return x;
      }
      excluded[static_cast<std::size_t>(check)][i] = true;
      all->push_back(x);
      o.killed = true;
    }
  }
  return o;
}

struct Result {
  std::string status;  // "killed", "survived", "invalid"
  Outcome outcome;
  std::vector<std::string> diagnostics;
  nlohmann::json directed;  // the directed search of a survivor of the common cases (Type IV)
  bool killed_by_directed = false;
};

template <class C>
nlohmann::json run_family(const Options& o, const Family& family) {
  using Trees = typename C::Trees;
  const auto equivalents = read_equivalents(o.equivalents);
  const auto start = std::chrono::steady_clock::now();
  const Trees original = Trees::from(family);
  const typename C::Cases cases = C::draw_cases(o.seed, o.samples, original);
  std::uint64_t most = 0;
  for (int k = 0; k < 4; ++k) most = std::max<std::uint64_t>(most, cases.size(k));

  // baseline: the unmutated family, interpreted, on every case
  Excluded excluded(4, std::vector<bool>(static_cast<std::size_t>(most), false));
  std::vector<Outcome> baseline_failures;
  Visits visits(original, most);
  // one watchdog per thread that runs cases (the baseline's, then each worker's)
  auto watchdog = [&o]() {
    return o.case_timeout > 0 ? std::make_unique<Watchdog>(o.case_timeout) : std::unique_ptr<Watchdog>();
  };
  std::unique_ptr<Watchdog> baseline_dog = watchdog();
  const HangContext baseline_hang{&o, family.name, ""};
  const Outcome baseline = run_checks<C>(original, cases, false, excluded, &baseline_failures, visits, {},
                                         baseline_dog.get(), &baseline_hang);
  baseline_dog.reset();

  std::vector<Mutant> all = enumerate(family);
  std::vector<Mutant> selected;
  for (const Mutant& m : all)
    if (m.id.compare(0, o.filter.size(), o.filter) == 0) selected.push_back(m);

  // apply and validate (cheap, sequential), then run the valid ones on the workers
  std::vector<Result> results(selected.size());
  std::vector<std::optional<Trees>> mutated(selected.size());
  for (std::size_t k = 0; k < selected.size(); ++k) {
    codegen::Diagnostics d;
    const Family f = apply(family, selected[k], d);
    if (!d.empty()) {
      results[k].status = "invalid";
      for (const auto& x : d) results[k].diagnostics.push_back(x.to_string());
      continue;
    }
    mutated[k] = Trees::from(f);
  }
  // Where a mutant changes the trees: its node in every tree that holds it (a prelude node: in
  // all of them) as bits of `visits`, whether one of them is a Step 1 tree, and the first of
  // them (0 1A, 1 1B, 2 1C, 3 tree 2; the node's index there, a decision or a leaf).
  struct Where {
    std::vector<int> bits;
    bool step1 = false;
    int tree = -1, node = -1;
    bool decision = true;
  };
  auto where = [&](const Mutant& m) {
    Where w;
    for (std::size_t ti = 0; ti < family.trees.size(); ++ti) {
      const std::string& name = family.trees[ti].name;
      const int which = original.t1a.name == name ? 0 : original.t1b.name == name ? 1 : original.t1c.name == name ? 2 : 3;
      for (std::size_t ni = 0; ni < family.trees[ti].nodes.size(); ++ni) {
        if (!mutates(m, family.trees[ti], static_cast<int>(ti), static_cast<int>(ni))) continue;
        w.bits.push_back(visits.base[which] + static_cast<int>(ni));
        w.step1 = w.step1 || family.trees[ti].computes != otg::TreeKind::profile;
        if (w.tree >= 0) continue;
        w.tree = which;
        w.node = static_cast<int>(ni);
        w.decision = !family.trees[ti].nodes[ni].is_leaf();
      }
    }
    return w;
  };
  std::atomic<std::size_t> next{0};
  std::atomic<std::size_t> done{0};
  std::mutex progress_mutex;
  auto worker = [&]() {
    const std::unique_ptr<Watchdog> dog = watchdog();
    for (std::size_t k; (k = next++) < selected.size();) {
      if (mutated[k]) {
        const Trees& t = *mutated[k];
        const Where w = where(selected[k]);
        const HangContext hang{&o, family.name, selected[k].id};
        results[k].outcome = run_checks<C>(t, cases, !w.step1, excluded, nullptr, visits,
                                           o.skip_unreached ? w.bits : std::vector<int>{}, dog.get(), &hang);
        results[k].status = results[k].outcome.killed ? "killed" : "survived";
      }
      const std::size_t d = ++done;
      if (o.progress) {
        std::lock_guard<std::mutex> lock(progress_mutex);
        std::ostringstream s;
        s << "mutants: " << d << " / " << selected.size() << " (" << selected[k].id << " " << results[k].status << ")";
        o.progress(s.str());
      }
    }
  };
  unsigned jobs = o.jobs ? o.jobs : std::max(1u, std::thread::hardware_concurrency());
  jobs = static_cast<unsigned>(std::min<std::size_t>(jobs, std::max<std::size_t>(1, selected.size())));
  auto run_workers = [jobs](const auto& work) {
    std::vector<std::thread> threads;
    for (unsigned j = 1; j < jobs; ++j) threads.emplace_back(work);
    work();
    for (auto& t : threads) t.join();
  };
  run_workers(worker);

  // directed cases for the survivors not listed as equivalent (type4_directed.hpp): the
  // unmutated trees run them first (a failure there is a failure of the trees, reported with
  // the baseline's), then the mutant
  std::vector<Outcome> directed_failures;
  if constexpr (C::kDirected) {
    std::vector<std::size_t> todo;
    for (std::size_t k = 0; k < selected.size(); ++k)
      if (o.directed_budget > 0 && results[k].status == "survived" && !equivalents.count(selected[k].id))
        todo.push_back(k);
    std::atomic<std::size_t> next_directed{0}, done_directed{0};
    std::mutex failures_mutex;
    auto directed_worker = [&]() {
      const std::unique_ptr<Watchdog> dog = watchdog();
      for (std::size_t n; (n = next_directed++) < todo.size();) {
        const std::size_t k = todo[n];
        const Mutant& m = selected[k];
        const Where w = where(m);
        if (w.tree < 0) continue;
        std::uint64_t h = o.seed;
        for (char ch : m.id) h = (h ^ static_cast<unsigned char>(ch)) * 1099511628211ull;
        nlohmann::json record;
        const typename C::Cases dc = C::directed_cases(original, *mutated[k], w.tree, w.node, w.decision, cases,
                                                       visits, visits.base[w.tree] + w.node, h, o.directed_budget,
                                                       record);
        std::uint64_t most_d = 0;
        for (int c = 0; c < 4; ++c) most_d = std::max<std::uint64_t>(most_d, dc.size(c));
        Excluded ex(4, std::vector<bool>(static_cast<std::size_t>(most_d), false));
        Visits dv(original, most_d);
        std::vector<Outcome> base_fail;
        const HangContext base_hang{&o, family.name, ""};
        (void)run_checks<C>(original, dc, false, ex, &base_fail, dv, {}, dog.get(), &base_hang);
        if (!base_fail.empty()) {
          std::lock_guard<std::mutex> lock(failures_mutex);
          for (Outcome f : base_fail) {
            f.message = "directed case of " + m.id + ": " + f.message;
            const int check = static_cast<int>(std::find(std::begin(kCheckNames), std::end(kCheckNames),
                                                         f.during.empty() ? f.check : f.during) -
                                               std::begin(kCheckNames));
            if (check < 4)
              f.replay = "otg verify --family " + family.name + " --replay " + kCheckNames[check] + " --case '" +
                         C::case_json(dc, check, f.case_index).dump() + "'";
            directed_failures.push_back(f);
          }
        }
        const HangContext hang{&o, family.name, m.id};
        const Outcome out = run_checks<C>(*mutated[k], dc, !w.step1, ex, nullptr, dv, {}, dog.get(), &hang);
        record["base_failures"] = base_fail.size();
        results[k].directed = record;
        if (out.killed) {
          results[k].status = "killed";
          results[k].killed_by_directed = true;
          results[k].outcome = out;
          const auto* at = std::find(std::begin(kCheckNames), std::end(kCheckNames),
                                     out.during.empty() ? out.check : out.during);
          if (at != std::end(kCheckNames))
            results[k].directed["case"] =
                C::case_json(dc, static_cast<int>(at - std::begin(kCheckNames)), out.case_index);
        }
        const std::size_t d = ++done_directed;
        if (o.progress) {
          std::lock_guard<std::mutex> lock(progress_mutex);
          std::ostringstream str;
          str << "directed: " << d << " / " << todo.size() << " (" << m.id << " " << results[k].status << ")";
          o.progress(str.str());
        }
      }
    };
    run_workers(directed_worker);
  }
  const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();

  // document
  nlohmann::json mutants = nlohmann::json::array();
  struct Counts {
    std::uint64_t total = 0, killed = 0, survived = 0, invalid = 0, equivalent = 0, unexplained = 0;
  };
  std::map<std::string, Counts> per_tree;
  std::vector<std::string> stale;  // listed as equivalent, but killed
  for (std::size_t k = 0; k < selected.size(); ++k) {
    const Mutant& m = selected[k];
    const Result& r = results[k];
    Counts& c = per_tree[m.tree];
    ++c.total;
    nlohmann::json j = {{"id", m.id}, {"tree", m.tree}, {"node", m.node}, {"mutation", kind_name(m.kind)},
                        {"description", m.description}, {"status", r.status}};
    const auto eq = equivalents.find(m.id);
    if (r.status == "invalid") {
      ++c.invalid;
      j["diagnostics"] = r.diagnostics;
    } else if (r.status == "killed") {
      ++c.killed;
      j["killed_by"] = r.outcome.check;
      if (!r.outcome.during.empty()) j["during"] = r.outcome.during;
      j["case_index"] = r.outcome.case_index;
      j["message"] = r.outcome.message;
      if (eq != equivalents.end()) stale.push_back(m.id);
    } else {
      ++c.survived;
      j["equivalent"] = eq != equivalents.end();
      if (eq != equivalents.end()) {
        ++c.equivalent;
        j["reason"] = eq->second;
      } else {
        ++c.unexplained;
        j["reason"] = nullptr;
      }
    }
    j["cases_run"] = r.outcome.cases_run;
    if (!r.directed.is_null()) {
      j["directed"] = r.directed;
      if (r.killed_by_directed) j["directed"]["killed"] = true;
    }
    mutants.push_back(j);
  }
  nlohmann::json trees = nlohmann::json::array();
  std::uint64_t unexplained = 0;
  // the trees in family order, then the family's prelude (family.json), when mutants of it ran
  std::vector<std::tuple<std::string, std::string, std::string>> parts;
  for (const Tree& t : family.trees) parts.emplace_back(t.name, t.file, t.sha256);
  if (family.prelude.present) parts.emplace_back(kPreludeTree, family.file, family.sha256);
  for (const auto& [name, file, sha] : parts) {
    const auto it = per_tree.find(name);
    if (it == per_tree.end()) continue;
    const Counts& c = it->second;
    unexplained += c.unexplained;
    const std::uint64_t valid = c.total - c.invalid;
    const std::uint64_t killable = valid - c.equivalent;
    trees.push_back({{"tree", name}, {"source", file}, {"sha256", sha}, {"total", c.total},
                     {"killed", c.killed}, {"survived", c.survived}, {"invalid", c.invalid},
                     {"equivalent", c.equivalent}, {"unexplained", c.unexplained},
                     {"kill_rate", valid ? static_cast<double>(c.killed) / static_cast<double>(valid) : 1.0},
                     {"kill_rate_without_equivalent",
                      killable ? static_cast<double>(c.killed) / static_cast<double>(killable) : 1.0}});
  }
  std::vector<std::string> unknown;  // listed, but no such mutant (a typo, or a removed node)
  for (const auto& [id, reason] : equivalents)
    if (std::none_of(all.begin(), all.end(), [&](const Mutant& m) { return m.id == id; })) unknown.push_back(id);
  nlohmann::json failures = nlohmann::json::array();
  for (const Outcome& f : directed_failures) baseline_failures.push_back(f);
  for (const Outcome& f : baseline_failures) {
    if (failures.size() >= 20) break;
    nlohmann::json j = {{"check", f.check}, {"case_index", f.case_index}, {"message", f.message}};
    if (!f.during.empty()) j["during"] = f.during;
    if (!f.replay.is_null()) j["replay_check"] = f.replay;
    failures.push_back(j);
  }
  nlohmann::json base = {{"passed", !baseline.killed && directed_failures.empty()},
                         {"cases_run", baseline.cases_run},
                         {"failed", baseline_failures.size()},
                         {"failures", failures}};
  return {{"format", "otg-mutants-result/1"},
          {"family", family.name},
          {"seed", o.seed},
          {"samples_per_check", o.samples},
          {"domain", o.domain},
          {"cases", cases.extra()},
          {"directed_budget", C::kDirected ? o.directed_budget : 0},
          {"filter", o.filter},
          {"checks", kCheckNames},
          {"equivalents_file", o.equivalents.generic_string()},
          {"seconds", seconds},
          {"baseline", base},
          {"trees", trees},
          {"mutants", mutants},
          {"unexplained", unexplained},
          {"stale_equivalents", stale},
          {"unknown_equivalents", unknown}};
}

}  // namespace

nlohmann::json run(const Options& o) {
  codegen::Diagnostics diags;
  const Family family = codegen::load_checked_family(o.trees_dir, o.source_root, diags);
  if (!diags.empty()) {
    std::string m = "the family " + o.trees_dir.string() + " does not validate:";
    for (const auto& d : diags) m += "\n  " + d.to_string();
    throw std::runtime_error(m);
  }
  if (o.domain != "hard" && o.domain != "whole")
    throw std::runtime_error("unknown domain '" + o.domain + "' (hard, whole)");
  sampled_domain() = o.domain == "whole" ? Domain::whole : Domain::hard;
  if (family.name == "type2") return run_family<Type2Checks>(o, family);
  if (family.name == "type4") return run_family<Type4Checks>(o, family);
  throw std::runtime_error(o.trees_dir.string() + ": mutation testing has no checks for the family '" + family.name +
                           "' (type2, type4)");
}

bool passed(const nlohmann::json& r) {
  return r.at("baseline").at("passed").get<bool>() && r.at("unexplained").get<std::uint64_t>() == 0;
}

}  // namespace otg::verify::mutants
