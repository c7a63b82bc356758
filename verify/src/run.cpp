#include "run.hpp"

#include <cstdio>
#include <tuple>
#include <utility>

#include <rapidcheck.h>

#include <otg/verify/type2_boundary_checks.hpp>

#include "check_runner.hpp"
#include "steering.hpp"
#include "tree_coverage_json.hpp"
#include "type4_run.hpp"

namespace otg::verify {

namespace {

using runner::check_json;

// Coverage for the progress line: edges hit so far, and all edges, over the family's trees.
std::pair<std::size_t, std::size_t> type2_coverage(const type2::Probes& p) {
  return {runner::edges_hit(p.t1a, p.t1b, p.t1c, p.t2), runner::edge_total(p.t1a, p.t1b, p.t1c, p.t2)};
}

template <class Case, class Check, class Describe>
runner::CheckCounts run_one(const std::string& name, const RunOptions& o, const rc::Gen<Case>& gen,
                            std::uint64_t salt, type2::Probes& probes, Check&& check, Describe&& describe) {
  return runner::run_one<Case>(name, o, gen, salt, probes, check, describe, type2_coverage);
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

nlohmann::json replay_check(const std::string& family, const std::string& check, const nlohmann::json& c) {
  return family == "type4" ? type4_run::replay(check, c) : replay_check(check, c);
}

bool known_family(const std::string& family) { return family == "type2" || family == "type4"; }

nlohmann::json run_checks(const RunOptions& o) {
  sampled_domain() = o.domain == "whole" ? Domain::whole : Domain::hard;
  nlohmann::json body = o.family == "type4" ? type4_run::run(o) : run_type2(o);
  nlohmann::json doc = {{"format", "otg-verify-result/1"},
                        {"family", o.family},
                        {"seed", o.seed},
                        {"domain", o.domain},
                        {"samples_per_check", o.samples},
                        {"shard", {o.shard, o.shards}}};
  doc["checks"] = body["checks"];
  doc["trees"] = body["trees"];
  doc["steering"] = body["steering"];
  doc["steering_failures"] = body["steering_failures"];
  // family-specific parts (type4: quality, step2, skipped_checks)
  for (const char* k : {"quality", "step2", "skipped_checks"})
    if (body.contains(k)) doc[k] = body[k];
  return doc;
}

}  // namespace otg::verify
