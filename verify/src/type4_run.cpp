#include "type4_run.hpp"

#include <utility>

#include <otg/verify/type4_checks.hpp>
#include <otg/verify/type4_precision_check.hpp>
#include <otg/verify/type4_step2_checks.hpp>

#include "check_runner.hpp"
#include "steering.hpp"
#include "tree_coverage_json.hpp"
#include "type4_quality.hpp"

namespace otg::verify::type4_run {

namespace {

namespace t4 = type4;

constexpr const char* kFamilyOption = "--family type4 ";
// candidate cases evaluated to shrink one failure (a failing case costs up to ~3 ms in step1_oracle,
// with the cpp_bin_float_50 oracle at nearby targets, and ~1.5 ms per case in precision)
constexpr std::uint64_t kShrinkTries = 300;

std::pair<std::size_t, std::size_t> coverage(const t4::Probes& p) {
  return {runner::edges_hit(p.t1a, p.t1b, p.t1c, p.t2), runner::edge_total(p.t1a, p.t1b, p.t1c, p.t2)};
}

// The failure's JSON: the problem (keys as in `otg solve`), the `otg solve` line and the mixture
// component that drew it (type4_inputs.hpp).
nlohmann::json describe(const t4::Draw& d) {
  const std::string line = t4::to_json(d);
  std::string component(t4::state_kind_name(d.state));
  component.append("/").append(t4::dist_kind_name(d.dist));
  if (d.scaled) component.append("/scaled");
  return {{"input", nlohmann::json::parse(line)},
          {"replay", "echo '" + line + "' | otg solve"},
          {"component", component}};
}

// Several DOFs (the sync check): the input arrays of all of them.
nlohmann::json describe_sync(const t4::SyncCase& c) {
  nlohmann::json in = nlohmann::json::object();
  std::string components;
  for (const auto& d : c.dofs) {
    const auto one = nlohmann::json::parse(t4::to_json(d));
    for (auto it = one.begin(); it != one.end(); ++it) in[it.key()].push_back(it.value().at(0));
    if (!components.empty()) components.append(",");
    components.append(t4::state_kind_name(d.state)).append("/").append(t4::dist_kind_name(d.dist));
  }
  return {{"input", in}, {"replay", "echo '" + in.dump() + "' | otg solve"}, {"component", components}};
}

std::string domain_message(const t4::Probes& p) {
  std::string m;
  for (const auto* v : {&p.t1a.domain_violations, &p.t1b.domain_violations, &p.t1c.domain_violations,
                        &p.t2.domain_violations})
    for (const auto& x : *v) {
      if (!m.empty()) m.append("; ");
      m.append(x);
    }
  return m;
}

// The Step 1 cases on which the tree was not evaluated because an earlier tree failed
// (verify/RESULT_FORMAT.md, "not_evaluated").
nlohmann::json with_not_evaluated(nlohmann::json tree, std::uint64_t n) {
  tree["not_evaluated"] = n;
  return tree;
}

}  // namespace

nlohmann::json run(const RunOptions& o) {
  t4::Probes probes;
  t4::Step1Stats stats;
  t4::PrecisionStats pstats;
  // shares of a time budget: Step 1 a half (its cases are ~30 times cheaper than those of the
  // precision check: cpp_bin_float_50 runs the trees at ~1.5 ms per problem), the precision check
  // a fifth, the four Step 2 checks the rest
  RunOptions o1 = o, o2 = o, o3 = o;
  if (o.seconds > 0) {
    o1.seconds = 0.5 * o.seconds;
    o2.seconds = 0.2 * o.seconds;
    o3.seconds = 0.3 * o.seconds / 4;
  }
  // the statistics count the run's own cases, not the shrink steps (which bring their own probes)
  auto step1 = [&](const t4::Draw& d, bool& applicable, t4::Probes& pr) {
    t4::Step1Stats scratch;
    return t4::check_step1(d, pr, &pr == &probes ? stats : scratch, applicable);
  };
  nlohmann::json checks = nlohmann::json::array();
  const auto c1 = runner::run_one<t4::Draw>("step1_oracle", o1, t4::problems(), 1, probes, step1, describe,
                                            coverage, kFamilyOption, kShrinkTries);
  auto j1 = runner::check_json(
      "step1_oracle",
      "completeness and optimality: trees 1A/1B/1C reach leaves whose solvers succeed, and t_min and "
      "the inoperative interval equal the independent oracle's within 1e-9 (1 + t) (backward stable "
      "within the position precision where the time is a root of the input, and per duration where "
      "its claims differ from the oracle's; discarded: no oracle conclusive)",
      c1);
  j1["oracle"] = {{"cpp_bin_float_50", stats.exact},
                  {"nearby_targets", stats.backward},
                  {"even_readings", stats.even},
                  {"per_duration", stats.per_duration},
                  {"inconclusive", stats.inconclusive},
                  {"inconclusive_examples", stats.inconclusive_examples}};
  checks.push_back(j1);
  auto precision = [&](const t4::Draw& d, bool&, t4::Probes& pr) {
    t4::PrecisionStats scratch;
    return t4::check_precision(d, &pr == &probes ? pstats : scratch);
  };
  const auto c2 = runner::run_one<t4::Draw>("precision", o2, t4::problems(), 5, probes, precision, describe,
                                            coverage, kFamilyOption, kShrinkTries);
  auto j2 = runner::check_json("precision",
                               "precision: the double path against the cpp_bin_float_50 path of the "
                               "same trees; with the same decisions the times agree within 1e-9 (1 + t) "
                               "(or lie within the cpp_bin_float_50 results at pt -+ the position slack)",
                               c2);
  j2["decisions_differ"] = pstats.decisions_differ;
  j2["max_time_difference"] = pstats.max_time_difference;
  j2["sensitive"] = pstats.sensitive;
  j2["max_sensitive_difference"] = pstats.max_sensitive_difference;
  j2["max_time_difference_over_tolerance"] = pstats.max_time_ratio;
  j2["max_sensitive_difference_over_tolerance"] = pstats.max_sensitive_ratio;
  checks.push_back(j2);

  // Step 2 (type4_step2_checks.hpp)
  t4::Step2Stats s2stats;
  t4::SyncStats sync_stats;
  using WithTime = std::tuple<t4::Draw, int, double>;
  auto describe_timed = [](const WithTime& x) {
    auto j = describe(std::get<0>(x));
    j["choice"] = std::get<1>(x);
    j["u"] = std::get<2>(x);
    return j;
  };
  const auto with_time = rc::gen::tuple(t4::problems(), uniform_int(0, kStep2Times), unit());
  const auto c3 = runner::run_one<WithTime>(
      "step2_outside", o3, with_time, 2, probes,
      [&](const WithTime& x, bool& applicable, t4::Probes& pr) {
        return t4::check_step2_outside(otg::type4::GeneratedTrees{}, std::get<0>(x), std::get<1>(x),
                                       std::get<2>(x), pr, s2stats, applicable);
      },
      describe_timed, coverage, kFamilyOption, kShrinkTries);
  auto j3 = runner::check_json(
      "step2_outside",
      "tree 2 (with the calculator's retry at t_min / t_begin) reaches the target exactly, within the "
      "limits, at t_min, t_begin, t_end, beyond them and at t_begin + the time precision, and the "
      "fixed-duration oracle reaches the target then (discarded: no Step 1 result)",
      c3);
  checks.push_back(j3);
  const auto c4 = runner::run_one<WithTime>(
      "step2_inside", o3, with_time, 3, probes,
      [&](const WithTime& x, bool& applicable, t4::Probes& pr) {
        return t4::check_step2_inside(otg::type4::GeneratedTrees{}, std::get<0>(x), std::get<2>(x), pr,
                                      s2stats, applicable);
      },
      describe_timed, coverage, kFamilyOption, kShrinkTries);
  checks.push_back(runner::check_json(
      "step2_inside",
      "holes (eq. 28-30): strictly inside the inoperative interval tree 2 finds no profile and the "
      "fixed-duration oracle confirms that none exists (discarded: no interval longer than 1e-6 (1 + t))",
      c4));
  using Segment = std::tuple<t4::Draw, int, double, double>;
  const auto segments = rc::gen::tuple(t4::problems(), uniform_int(0, kStep2Times), unit(),
                                       rc::gen::element(1e-6, 1e-3, 1e-1));
  const auto c5 = runner::run_one<Segment>(
      "boundary", o3, segments, 4, probes,
      [&](const Segment& x, bool& applicable, t4::Probes& pr) {
        const otg::type4::GeneratedTrees trees;
        return t4::check_boundary(
            trees, t4::boundary_case(trees, std::get<0>(x), std::get<1>(x), std::get<2>(x), std::get<3>(x)), pr,
            applicable);
      },
      [](const Segment& x) {
        auto j = describe(std::get<0>(x));
        j["choice"] = std::get<1>(x);
        j["u"] = std::get<2>(x);
        j["relative_segment"] = std::get<3>(x);
        return j;
      },
      coverage, kFamilyOption, kShrinkTries);
  checks.push_back(runner::check_json(
      "boundary",
      "boundary agreement (eq. 31): a decision boundary of tree 2 located by bisection on a short random "
      "segment of problems and durations; both sides give the same trajectory (discarded: segments that "
      "cross no boundary, or leave the feasible durations)",
      c5));
  const auto c6 = runner::run_one<t4::SyncCase>(
      "sync", o3, t4::sync_cases(), 6, probes,
      [&](const t4::SyncCase& c, bool& applicable, t4::Probes&) { return t4::check_sync(c, sync_stats, applicable); },
      describe_sync, coverage, kFamilyOption, kShrinkTries);
  auto j6 = runner::check_json(
      "sync",
      "synchronization (Sec. V-A.3): 2 to 6 DOFs through otg::calculate; t_sync is the smallest time "
      ">= every t_min in no inoperative interval, every DOF reaches its target exactly at t_sync within "
      "its limits, and at every earlier candidate some DOF cannot reach its target by the fixed-duration "
      "oracle (discarded: a DOF without a Step 1 result)",
      c6);
  j6["t_sync_after_interval"] = sync_stats.after_interval;
  j6["earlier_candidates_ruled_out"] = sync_stats.earlier_checked;
  j6["oracle_disagrees"] = sync_stats.oracle_disagrees;
  j6["oracle_disagree_examples"] = sync_stats.oracle_examples;
  checks.push_back(j6);
  nlohmann::json step2_figures = {{"profiles", s2stats.solved},
                                  {"no_profile", s2stats.none},
                                  {"no_profile_at_a_boundary", s2stats.either},
                                  {"no_profile_within_motion_tolerance", s2stats.imprecise},
                                  {"found_by_retry", s2stats.retried},
                                  {"oracle_disagrees", s2stats.oracle_disagrees},
                                  {"oracle_disagree_examples", s2stats.oracle_examples}};

  // steer for the edges the budget left unhit (not in a shard: the merge has the whole coverage)
  std::vector<steering::Outcome> steered;
  if (o.shards == 1)
    steered = steering::steer_type4(probes, o.seed, 100000, [&](const t4::Draw& d) {
      bool applicable = true;
      return t4::check_step1(d, probes, stats, applicable);
    });
  if (o.shards == 1) {
    auto more = steering::steer_tree2(probes, o.seed, 100000, [&](const t4::Draw& d, int which, double u) {
      bool applicable = true;
      return t4::check_step2_outside(otg::type4::GeneratedTrees{}, d, which, u, probes, s2stats, applicable);
    });
    steered.insert(steered.end(), more.begin(), more.end());
  }
  nlohmann::json steering_json = nlohmann::json::array();
  std::uint64_t steering_failures = 0;
  for (const auto& s : steered) {
    steering_json.push_back({{"tree", s.tree}, {"edge", s.edge}, {"hit", s.hit},
                             {"attempts", s.attempts}, {"failure", s.failure}});
    steering_failures += !s.failure.empty();
  }
  return {{"checks", checks},
          {"trees", {with_not_evaluated(tree_coverage_json(probes.t1a), stats.not_evaluated[0]),
                     with_not_evaluated(tree_coverage_json(probes.t1b), stats.not_evaluated[1]),
                     with_not_evaluated(tree_coverage_json(probes.t1c), stats.not_evaluated[2]),
                     tree_coverage_json(probes.t2)}},
          {"step2", step2_figures},
          {"steering", steering_json},
          {"steering_failures", steering_failures},
          {"quality", quality_json(probes, stats)},
          {"skipped_checks",
           {{{"check", "step1_profile"},
             {"reason", "the chosen t_min profile reaching the target within the limits: Step 1 of the "
                        "runtime returns the profile family and its time, not its phases "
                        "(otg/type4/step1.hpp, DofStep1)"}}}}};
}

nlohmann::json replay(const std::string& check, const nlohmann::json& c) {
  const auto& in = c.at("input");
  auto dof = [&](const char* key, std::size_t k, double dflt) {
    return in.contains(key) ? in.at(key).at(k).get<double>() : dflt;
  };
  auto draw = [&](std::size_t k) {
    return t4::Draw{dof("current_position", k, 0), dof("current_velocity", k, 0), dof("current_acceleration", k, 0),
                    dof("target_position", k, 0),  dof("target_velocity", k, 0),  dof("max_velocity", k, 1),
                    dof("max_acceleration", k, 1), in.at("max_jerk").at(k).get<double>()};
  };
  const t4::Draw d = draw(0);
  const int choice = c.value("choice", 0);
  const double u = c.value("u", 0.0);
  const otg::type4::GeneratedTrees trees;
  t4::Probes probes;
  bool applicable = true;
  t4::Failure f;
  t4::Step2Stats s2;
  if (check == "step1_oracle") {
    t4::Step1Stats stats;
    f = t4::check_step1(d, probes, stats, applicable);
  } else if (check == "precision") {
    t4::PrecisionStats stats;
    f = t4::check_precision(d, stats);
  } else if (check == "step2_outside") {
    f = t4::check_step2_outside(trees, d, choice, u, probes, s2, applicable);
  } else if (check == "step2_inside") {
    f = t4::check_step2_inside(trees, d, u, probes, s2, applicable);
  } else if (check == "boundary") {
    f = t4::check_boundary(trees, t4::boundary_case(trees, d, choice, u, c.value("relative_segment", 1e-3)), probes,
                           applicable);
  } else if (check == "sync") {
    t4::SyncCase sc;
    for (std::size_t k = 0; k < in.at("max_jerk").size(); ++k) sc.dofs.push_back(draw(k));
    t4::SyncStats stats;
    f = t4::check_sync(sc, stats, applicable);
  } else {
    return {{"check", check}, {"error", "unknown check"}};
  }
  if (!f && applicable && !domain_message(probes).empty()) f = "leaf domain violated: " + domain_message(probes);
  return {{"check", check}, {"applicable", applicable}, {"failed", f.has_value()},
          {"message", f ? *f : std::string()}};
}

}  // namespace otg::verify::type4_run
