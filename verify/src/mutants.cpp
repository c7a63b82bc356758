#include "mutants.hpp"

#include <algorithm>
#include <atomic>
#include <chrono>
#include <fstream>
#include <mutex>
#include <optional>
#include <sstream>
#include <stdexcept>
#include <thread>
#include <tuple>

#include <rapidcheck.h>

#include <otg/codegen/validate.hpp>
#include <otg/verify/interpreter.hpp>
#include <otg/verify/type2_boundary_checks.hpp>

#ifndef OTG_SOURCE_DIR
#define OTG_SOURCE_DIR "."
#endif

namespace otg::verify::mutants {

namespace {

namespace t2 = type2;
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
  for (std::size_t ti = 0; ti < family.trees.size(); ++ti) {
    const Tree& tree = family.trees[ti];
    for (std::size_t ni = 0; ni < tree.nodes.size(); ++ni) {
      const Node& n = tree.nodes[ni];
      Mutant base;
      base.tree = tree.name;
      base.node = n.id;
      base.tree_index = static_cast<int>(ti);
      base.node_index = static_cast<int>(ni);
      auto add = [&](Mutant m, const std::string& suffix) {
        m.id = n.id + ":" + suffix;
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
        m.description = "then goes to " + n.else_edge.to + ", else to " + n.then_edge.to +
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

Family apply(const Family& family, const Mutant& m, codegen::Diagnostics& diags) {
  Family f = family;
  Tree& t = f.trees.at(static_cast<std::size_t>(m.tree_index));
  Node& n = t.nodes.at(static_cast<std::size_t>(m.node_index));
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

Options default_options() {
  Options o;
  o.source_root = OTG_SOURCE_DIR;
  o.trees_dir = o.source_root / "trees" / "type2";
  o.equivalents = o.source_root / "verify" / "MUTANTS.md";
  return o;
}

namespace {

// ---------------------------------------------------------------------------------------------
// Checks

const char* const kCheckNames[] = {"step1_oracle", "step2_outside", "step2_inside", "boundary"};

using WithTime = std::tuple<t2::Draw, int, double>;
using SegmentCase = std::tuple<t2::Draw, int, double, double>;

// The cases of `otg verify --seed S --samples N` (verify/src/run.cpp): check k draws case i from
// the i-th split of Random(seed * 0x9E3779B97F4A7C15 + k + 1) with size i % 101.
struct Cases {
  std::vector<t2::Draw> step1;
  std::vector<WithTime> outside, inside;
  std::vector<SegmentCase> boundary;
};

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

Cases draw_cases(std::uint64_t seed, std::uint64_t n) {
  Cases c;
  const auto with_time = rc::gen::tuple(t2::problems(), t2::uniform_int(0, 7), t2::unit());
  const auto segments = rc::gen::tuple(t2::problems(), t2::uniform_int(0, 7), t2::unit(),
                                       rc::gen::element(1e-6, 1e-3, 1e-1));
  c.step1 = draw<t2::Draw>(t2::problems(), seed, 1, n);
  c.outside = draw<WithTime>(with_time, seed, 2, n);
  c.inside = draw<WithTime>(with_time, seed, 3, n);
  c.boundary = draw<SegmentCase>(segments, seed, 4, n);
  return c;
}

struct Outcome {
  bool killed = false;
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
// case and appends every failure to *all, marking it in `excluded`.
// skip_step1: the step1_oracle check is not run (it does not evaluate tree 2).
Outcome run_checks(const InterpretedTrees& trees, const Cases& cases, bool skip_step1, Excluded& excluded,
                   std::vector<Outcome>* all) {
  Outcome o;
  DynamicProbes pr(trees);
  auto body = [&](int check, std::uint64_t i) -> t2::Failure {
    bool applicable = true;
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
  };
  const std::uint64_t n = cases.step1.size();
  std::uint64_t violations = 0;
  for (int check = 0; check < 4; ++check) {
    if (check == 0 && skip_step1) continue;
    for (std::uint64_t i = 0; i < n; ++i) {
      if (!all && excluded[static_cast<std::size_t>(check)][i]) continue;
      ++o.cases_run;
      const auto f = body(check, i);
      Outcome x;
      if (f) {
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
};

}  // namespace

nlohmann::json run(const Options& o) {
  codegen::Diagnostics diags;
  const Family family = codegen::load_checked_family(o.trees_dir, o.source_root, diags);
  if (!diags.empty()) {
    std::string m = "the family " + o.trees_dir.string() + " does not validate:";
    for (const auto& d : diags) m += "\n  " + d.to_string();
    throw std::runtime_error(m);
  }
  const auto equivalents = read_equivalents(o.equivalents);
  const Cases cases = draw_cases(o.seed, o.samples);
  const auto start = std::chrono::steady_clock::now();

  // baseline: the unmutated family, interpreted, on every case
  const InterpretedTrees original = InterpretedTrees::from(family);
  Excluded excluded(4, std::vector<bool>(static_cast<std::size_t>(o.samples), false));
  std::vector<Outcome> baseline_failures;
  const Outcome baseline = run_checks(original, cases, false, excluded, &baseline_failures);

  std::vector<Mutant> all = enumerate(family);
  std::vector<Mutant> selected;
  for (const Mutant& m : all)
    if (m.id.compare(0, o.filter.size(), o.filter) == 0) selected.push_back(m);

  // apply and validate (cheap, sequential), then run the valid ones on the workers
  std::vector<Result> results(selected.size());
  std::vector<std::optional<InterpretedTrees>> mutated(selected.size());
  for (std::size_t k = 0; k < selected.size(); ++k) {
    codegen::Diagnostics d;
    const Family f = apply(family, selected[k], d);
    if (!d.empty()) {
      results[k].status = "invalid";
      for (const auto& x : d) results[k].diagnostics.push_back(x.to_string());
      continue;
    }
    mutated[k] = InterpretedTrees::from(f);
  }
  std::atomic<std::size_t> next{0};
  std::atomic<std::size_t> done{0};
  std::mutex progress_mutex;
  auto worker = [&]() {
    for (std::size_t k; (k = next++) < selected.size();) {
      if (mutated[k]) {
        const bool tree2 = mutated[k]->t2.name == selected[k].tree;
        results[k].outcome = run_checks(*mutated[k], cases, tree2, excluded, nullptr);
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
  std::vector<std::thread> threads;
  for (unsigned j = 1; j < jobs; ++j) threads.emplace_back(worker);
  worker();
  for (auto& t : threads) t.join();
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
    mutants.push_back(j);
  }
  nlohmann::json trees = nlohmann::json::array();
  std::uint64_t unexplained = 0;
  for (const Tree& t : family.trees) {
    const auto it = per_tree.find(t.name);
    if (it == per_tree.end()) continue;
    const Counts& c = it->second;
    unexplained += c.unexplained;
    const std::uint64_t valid = c.total - c.invalid;
    const std::uint64_t killable = valid - c.equivalent;
    trees.push_back({{"tree", t.name}, {"source", t.file}, {"sha256", t.sha256}, {"total", c.total},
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
  for (const Outcome& f : baseline_failures) {
    if (failures.size() >= 20) break;
    nlohmann::json j = {{"check", f.check}, {"case_index", f.case_index}, {"message", f.message}};
    if (!f.during.empty()) j["during"] = f.during;
    failures.push_back(j);
  }
  nlohmann::json base = {{"passed", !baseline.killed},
                         {"cases_run", baseline.cases_run},
                         {"failed", baseline_failures.size()},
                         {"failures", failures}};
  return {{"format", "otg-mutants-result/1"},
          {"family", family.name},
          {"seed", o.seed},
          {"samples_per_check", o.samples},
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

bool passed(const nlohmann::json& r) {
  return r.at("baseline").at("passed").get<bool>() && r.at("unexplained").get<std::uint64_t>() == 0;
}

}  // namespace otg::verify::mutants
