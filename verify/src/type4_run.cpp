#include "type4_run.hpp"

#include <utility>

#include <otg/verify/type4_checks.hpp>
#include <otg/verify/type4_precision_check.hpp>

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
  return {runner::edges_hit(p.t1a, p.t1b, p.t1c), runner::edge_total(p.t1a, p.t1b, p.t1c)};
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

std::string domain_message(const t4::Probes& p) {
  std::string m;
  for (const auto* v : {&p.t1a.domain_violations, &p.t1b.domain_violations, &p.t1c.domain_violations})
    for (const auto& x : *v) {
      if (!m.empty()) m.append("; ");
      m.append(x);
    }
  return m;
}

}  // namespace

nlohmann::json run(const RunOptions& o) {
  t4::Probes probes;
  t4::Step1Stats stats;
  t4::PrecisionStats pstats;
  // Step 1 gets three quarters of a time budget: its cases are ~30 times cheaper than those of
  // the precision check (cpp_bin_float_50 runs the trees at ~1.5 ms per problem)
  RunOptions o1 = o, o2 = o;
  if (o.seconds > 0) {
    o1.seconds = 0.75 * o.seconds;
    o2.seconds = 0.25 * o.seconds;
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
      "within the position precision where the time is a root of the input; discarded: no oracle "
      "conclusive)",
      c1);
  j1["oracle"] = {{"cpp_bin_float_50", stats.exact},
                  {"nearby_targets", stats.backward},
                  {"even_readings", stats.even},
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
  checks.push_back(j2);

  // steer for the edges the budget left unhit (not in a shard: the merge has the whole coverage)
  std::vector<steering::Outcome> steered;
  if (o.shards == 1)
    steered = steering::steer_type4(probes, o.seed, 100000, [&](const t4::Draw& d) {
      bool applicable = true;
      return t4::check_step1(d, probes, stats, applicable);
    });
  nlohmann::json steering_json = nlohmann::json::array();
  std::uint64_t steering_failures = 0;
  for (const auto& s : steered) {
    steering_json.push_back({{"tree", s.tree}, {"edge", s.edge}, {"hit", s.hit},
                             {"attempts", s.attempts}, {"failure", s.failure}});
    steering_failures += !s.failure.empty();
  }
  return {{"checks", checks},
          {"trees", {tree_coverage_json(probes.t1a), tree_coverage_json(probes.t1b), tree_coverage_json(probes.t1c)}},
          {"steering", steering_json},
          {"steering_failures", steering_failures},
          {"quality", quality_json(probes, stats)},
          {"skipped_checks",
           {{{"check", "step1_profile"},
             {"reason", "the chosen t_min profile reaching the target within the limits: Step 1 of the "
                        "runtime returns the profile family and its time, not its phases "
                        "(otg/type4/steps.hpp, DofStep1)"}}}}};
}

nlohmann::json replay(const std::string& check, const nlohmann::json& c) {
  const auto& in = c.at("input");
  auto first = [&](const char* key, double dflt) {
    return in.contains(key) ? in.at(key).at(0).get<double>() : dflt;
  };
  t4::Draw d{first("current_position", 0), first("current_velocity", 0), first("current_acceleration", 0),
             first("target_position", 0),  first("target_velocity", 0),  first("max_velocity", 1),
             first("max_acceleration", 1), in.at("max_jerk").at(0).get<double>()};
  t4::Probes probes;
  bool applicable = true;
  t4::Failure f;
  if (check == "step1_oracle") {
    t4::Step1Stats stats;
    f = t4::check_step1(d, probes, stats, applicable);
    if (!f && applicable && !domain_message(probes).empty()) f = "leaf domain violated: " + domain_message(probes);
  } else if (check == "precision") {
    t4::PrecisionStats stats;
    f = t4::check_precision(d, stats);
  } else {
    return {{"check", check}, {"error", "unknown check"}};
  }
  return {{"check", check}, {"applicable", applicable}, {"failed", f.has_value()},
          {"message", f ? *f : std::string()}};
}

}  // namespace otg::verify::type4_run
