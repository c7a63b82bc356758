#include "run.hpp"

#include <chrono>
#include <cstdio>
#include <sstream>
#include <tuple>

#include <rapidcheck.h>

#include <otg/verify/type2_boundary_checks.hpp>

#include "steering.hpp"
#include "tree_coverage_json.hpp"

namespace otg::verify {

namespace {

using Clock = std::chrono::steady_clock;

// One check over the budget: draws cases from `gen`, calls `check` (which returns a failure
// message, or nothing; `applicable` false discards the case).
struct CheckCounts {
  std::uint64_t cases = 0, failed = 0, discarded = 0;
  nlohmann::json failures = nlohmann::json::array();
};

// Coverage for the progress line: edges hit so far, and all edges, over the family's trees.
template <class P>
std::size_t hit_in(const P& p) {
  std::size_t n = 0;
  for (auto h : p.edges) n += h != 0;
  return n;
}
std::size_t edges_hit(const type2::Probes& p) {
  return hit_in(p.t1a) + hit_in(p.t1b) + hit_in(p.t1c) + hit_in(p.t2);
}
std::size_t edge_total(const type2::Probes& p) {
  return p.t1a.edges.size() + p.t1b.edges.size() + p.t1c.edges.size() + p.t2.edges.size();
}

// The one-line command that reruns check `name` on one case (see replay_check).
std::string replay_command(const std::string& name, const nlohmann::json& described) {
  nlohmann::json c = {{"input", described.at("input")}};
  for (const char* k : {"choice", "u", "relative_segment"})
    if (described.contains(k)) c[k] = described.at(k);
  return "otg verify --replay " + name + " --case '" + c.dump() + "'";
}

template <class Case, class Check, class Describe>
CheckCounts run_one(const std::string& name, const RunOptions& o, const rc::Gen<Case>& gen,
                    std::uint64_t salt, type2::Probes& probes, Check&& check, Describe&& describe) {
  CheckCounts c;
  rc::Random random(o.seed * 0x9E3779B97F4A7C15ull + salt);
  const auto start = Clock::now();
  const double budget = o.seconds > 0 ? o.seconds : 0;
  auto last_report = start;
  // case i is drawn from the i-th split of one seeded generator, so shards of a run draw exactly
  // the cases of the unsharded run, and merging their results gives the same counts
  for (std::uint64_t index = 0; index < o.samples; ++index) {
    rc::Random r = random.split();
    if (index % o.shards != o.shard) continue;
    // sizes cycle through 0..100 as in RapidCheck's own runs
    const auto shrinkable = gen(r, static_cast<int>(index % 101));
    const Case value = shrinkable.value();
    bool applicable = true;
    const auto failure = check(value, applicable, probes);
    if (!applicable) { ++c.discarded; continue; }
    ++c.cases;
    if (failure) {
      ++c.failed;
      if (c.failures.size() < 20) {
        nlohmann::json f = describe(value);
        f["message"] = *failure;
        f["case_index"] = index;
        f["replay_check"] = replay_command(name, f);
        // shrink along RapidCheck's shrink tree: repeatedly take the first smaller case that
        // still fails (its own probes, so that the coverage counts stay those of the run)
        auto smallest = shrinkable;
        std::string message = *failure;
        int steps = 0;
        for (bool smaller = true; smaller && steps < 500;) {
          smaller = false;
          auto shrinks = smallest.shrinks();
          while (auto s = shrinks.next()) {
            type2::Probes scratch;
            bool app = true;
            const auto f2 = check(s->value(), app, scratch);
            if (app && f2) {
              smallest = *s;
              message = *f2;
              smaller = true;
              ++steps;
              break;
            }
          }
        }
        if (steps > 0) {
          f["shrunk"] = describe(smallest.value());
          f["shrunk"]["message"] = message;
          f["shrunk"]["replay_check"] = replay_command(name, f["shrunk"]);
          f["shrink_steps"] = steps;
        }
        c.failures.push_back(f);
      }
    }
    const auto now = Clock::now();
    if (o.progress && now - last_report > std::chrono::seconds(1)) {
      last_report = now;
      std::ostringstream s;
      s << name << ": " << c.cases << " cases, " << c.failed << " failed, edges hit "
        << edges_hit(probes) << "/" << edge_total(probes);
      o.progress(s.str());
    }
    if (budget > 0 && std::chrono::duration<double>(now - start).count() > budget) break;
  }
  return c;
}

nlohmann::json check_json(const std::string& name, const std::string& doc, const CheckCounts& c) {
  return {{"name", name}, {"doc", doc}, {"cases", c.cases}, {"failed", c.failed},
          {"discarded", c.discarded}, {"failures", c.failures}};
}

nlohmann::json run_type2(const RunOptions& o) {
  namespace t2 = type2;
  t2::Probes probes;
  const double share = o.seconds > 0 ? o.seconds / 5 : 0;
  RunOptions each = o;
  each.seconds = share;
  // the problem as an `otg solve` line; `replay_command` adds the command that reruns the check
  auto replay = [](const t2::Draw& d) { return "echo '" + t2::to_json(d) + "' | otg solve"; };
  auto describe_draw = [&](const t2::Draw& d) {
    return nlohmann::json{{"input", nlohmann::json::parse(t2::to_json(d))}, {"replay", replay(d)}};
  };
  using WithTime = std::tuple<t2::Draw, int, double>;
  auto describe_timed = [&](const WithTime& x) {
    auto j = describe_draw(std::get<0>(x));
    j["choice"] = std::get<1>(x);
    j["u"] = std::get<2>(x);
    return j;
  };
  const auto with_time = rc::gen::tuple(t2::problems(), t2::uniform_int(0, 7), t2::unit());

  nlohmann::json checks = nlohmann::json::array();
  const auto c1 = run_one<t2::Draw>(
      "step1_oracle", each, t2::problems(), 1, probes,
      [&](const t2::Draw& d, bool&, t2::Probes& pr) { return t2::check_step1(d, pr); }, describe_draw);
  checks.push_back(check_json("step1_oracle",
                              "completeness and optimality: trees 1A/1B/1C reach a leaf whose "
                              "solver succeeds, and t_min and the inoperative interval equal the "
                              "independent oracle's (backward stable within the position precision)",
                              c1));
  const auto c2 = run_one<WithTime>(
      "step2_outside", each, with_time, 2, probes,
      [&](const WithTime& x, bool&, t2::Probes& pr) {
        return t2::check_step2_outside(std::get<0>(x), std::get<1>(x), std::get<2>(x), pr);
      },
      describe_timed);
  checks.push_back(check_json("step2_outside",
                              "consistency: tree 2 reaches the target exactly, within the limits, "
                              "at t_min, t_begin, t_end and beyond, outside the interval",
                              c2));
  const auto c3 = run_one<WithTime>(
      "step2_inside", each, with_time, 3, probes,
      [&](const WithTime& x, bool& applicable, t2::Probes& pr) {
        return t2::check_step2_inside(std::get<0>(x), std::get<2>(x), pr, applicable);
      },
      describe_timed);
  checks.push_back(check_json("step2_inside",
                              "holes: strictly inside the interval tree 2 finds no profile and "
                              "the oracle confirms that none exists",
                              c3));
  using Segment = std::tuple<t2::Draw, int, double, double>;
  const auto segments = rc::gen::tuple(t2::problems(), t2::uniform_int(0, 7), t2::unit(),
                                       rc::gen::element(1e-6, 1e-3, 1e-1));
  const auto c4 = run_one<Segment>(
      "boundary", each, segments, 4, probes,
      [&](const Segment& x, bool& applicable, t2::Probes& pr) {
        return t2::check_boundary(
            t2::boundary_case(std::get<0>(x), std::get<1>(x), std::get<2>(x), std::get<3>(x)),
            pr, applicable);
      },
      [&](const Segment& x) {
        auto j = describe_draw(std::get<0>(x));
        j["choice"] = std::get<1>(x);
        j["u"] = std::get<2>(x);
        j["relative_segment"] = std::get<3>(x);
        return j;
      });
  checks.push_back(check_json("boundary",
                              "boundary agreement (eq. 31): a decision boundary of tree 2 located "
                              "by bisection on a short random segment; both sides give the same "
                              "trajectory (discarded: segments that cross no boundary)",
                              c4));
  t2::PrecisionStats stats;
  const auto c5 = run_one<t2::Draw>(
      "precision", each, t2::problems(), 5, probes,
      [&](const t2::Draw& d, bool&, t2::Probes&) { return t2::check_precision(d, stats); },
      describe_draw);
  auto pj = check_json("precision",
                       "precision: the double path against the cpp_bin_float_50 path of the same "
                       "trees; with the same decisions the times agree within the tolerance",
                       c5);
  pj["decisions_differ"] = stats.decisions_differ;
  pj["max_time_difference"] = stats.max_time_difference;
  checks.push_back(pj);

  // g: steer the sampling to every edge the budget left unhit
  // (not in a shard of a run: the merge of all shards has the coverage of the whole run)
  const auto steered = o.shards == 1 ? steering::steer_type2(probes, o.seed, 200000)
                                     : std::vector<steering::Outcome>{};
  nlohmann::json steering_json = nlohmann::json::array();
  std::uint64_t steering_failures = 0;
  for (const auto& s : steered) {
    steering_json.push_back({{"tree", s.tree}, {"edge", s.edge}, {"hit", s.hit},
                             {"attempts", s.attempts}, {"failure", s.failure}});
    steering_failures += !s.failure.empty();
  }
  nlohmann::json trees = nlohmann::json::array();
  trees.push_back(tree_coverage_json(probes.t1a));
  trees.push_back(tree_coverage_json(probes.t1b));
  trees.push_back(tree_coverage_json(probes.t1c));
  trees.push_back(tree_coverage_json(probes.t2));
  return {{"checks", checks}, {"trees", trees}, {"steering", steering_json},
          {"steering_failures", steering_failures}};
}

}  // namespace

nlohmann::json replay_check(const std::string& check, const nlohmann::json& c) {
  namespace t2 = type2;
  const auto& in = c.at("input");
  auto first = [&](const char* key, double dflt) {
    return in.contains(key) ? in.at(key).at(0).get<double>() : dflt;
  };
  const t2::Draw d{first("current_position", 0), first("current_velocity", 0),
                   first("target_position", 0), first("target_velocity", 0),
                   first("max_velocity", 1), first("max_acceleration", 1)};
  const int choice = c.value("choice", 0);
  const double u = c.value("u", 0.0);
  t2::Probes probes;
  bool applicable = true;
  t2::Failure f;
  if (check == "step1_oracle") f = t2::check_step1(d, probes);
  else if (check == "step2_outside") f = t2::check_step2_outside(d, choice, u, probes);
  else if (check == "step2_inside") f = t2::check_step2_inside(d, u, probes, applicable);
  else if (check == "boundary")
    f = t2::check_boundary(t2::boundary_case(d, choice, u, c.value("relative_segment", 1e-3)),
                           probes, applicable);
  else if (check == "precision") {
    t2::PrecisionStats stats;
    f = t2::check_precision(d, stats);
  } else {
    return {{"check", check}, {"error", "unknown check"}};
  }
  return {{"check", check}, {"applicable", applicable}, {"failed", f.has_value()},
          {"message", f ? *f : std::string()}};
}

bool known_family(const std::string& family) { return family == "type2"; }

nlohmann::json run_checks(const RunOptions& o) {
  nlohmann::json body = run_type2(o);
  nlohmann::json doc = {{"format", "otg-verify-result/1"},
                        {"family", o.family},
                        {"seed", o.seed},
                        {"samples_per_check", o.samples},
                        {"shard", {o.shard, o.shards}}};
  doc["checks"] = body["checks"];
  doc["trees"] = body["trees"];
  doc["steering"] = body["steering"];
  doc["steering_failures"] = body["steering_failures"];
  return doc;
}

}  // namespace otg::verify
