#include <algorithm>
#include <map>

#include "report.hpp"

namespace otg::reports {

namespace {
constexpr const char* kFormat = "otg-verify-result/1";

std::string edge_key(const nlohmann::json& e) {
  return e.at("from").get<std::string>() + ">" + e.at("to").get<std::string>() + ":" +
         e.at("branch").get<std::string>();
}

std::uint64_t u64(const nlohmann::json& j, const char* k) { return j.value(k, std::uint64_t{0}); }

// The type4 parts of a check: failures by kind and the oracle's fallbacks are added.
void merge_check_extras(nlohmann::json& m, const nlohmann::json& c) {
  if (c.contains("failed_by_kind")) {
    // a shard without failures of a check has no counts by kind for it
    auto& by_kind = m["failed_by_kind"];
    if (!by_kind.is_object()) by_kind = nlohmann::json::object();
    for (const auto& [kind, n] : c.at("failed_by_kind").items())
      by_kind[kind] = by_kind.value(kind, std::uint64_t{0}) + n.get<std::uint64_t>();
  }
  if (c.contains("oracle") && m.contains("oracle")) {
    auto& o = m["oracle"];
    for (const char* k : {"cpp_bin_float_50", "nearby_targets", "even_readings", "inconclusive"})
      o[k] = u64(o, k) + u64(c.at("oracle"), k);
    for (const auto& x : c.at("oracle").value("inconclusive_examples", nlohmann::json::array()))
      if (o["inconclusive_examples"].size() < 20) o["inconclusive_examples"].push_back(x);
  }
  // the sync check's counts (type4_step2_checks.hpp)
  for (const char* k : {"t_sync_after_interval", "earlier_candidates_ruled_out", "oracle_disagrees"})
    if (c.contains(k)) m[k] = u64(m, k) + u64(c, k);
  for (const auto& x : c.value("oracle_disagree_examples", nlohmann::json::array()))
    if (m["oracle_disagree_examples"].size() < 20) m["oracle_disagree_examples"].push_back(x);
  if (c.contains("sensitive")) m["sensitive"] = u64(m, "sensitive") + u64(c, "sensitive");
  for (const char* k : {"max_sensitive_difference", "max_time_difference_over_tolerance",
                        "max_sensitive_difference_over_tolerance"})
    if (c.contains(k)) m[k] = std::max(m.value(k, 0.0), c.at(k).get<double>());
}

// The tree-quality figures (type4): counts and times are added, the means recomputed.
void merge_quality(nlohmann::json& m, const nlohmann::json& q) {
  for (const char* k : {"step1_calls", "step1_solves"}) m[k] = u64(m, k) + u64(q, k);
  for (const char* k : {"step1_seconds", "oracle_seconds"}) m[k] = m.value(k, 0.0) + q.value(k, 0.0);
  const double n = std::max<double>(1, static_cast<double>(u64(m, "step1_calls")));
  m["mean_solves_per_step1"] = static_cast<double>(u64(m, "step1_solves")) / n;
  m["mean_step1_microseconds"] = 1e6 * m.value("step1_seconds", 0.0) / n;
  m["mean_oracle_microseconds"] = 1e6 * m.value("oracle_seconds", 0.0) / n;
  for (auto& t : m["trees"])
    for (const auto& u : q.at("trees")) {
      if (u.at("tree") != t.at("tree")) continue;
      for (const char* k : {"calls", "candidates"}) t[k] = u64(t, k) + u64(u, k);
      t["mean_candidates_per_call"] =
          u64(t, "calls") ? static_cast<double>(u64(t, "candidates")) / static_cast<double>(u64(t, "calls")) : 0.0;
      std::map<std::string, std::uint64_t> hits;
      for (const auto& l : u.at("multi_candidate_leaves")) hits[l.at("node")] += l.at("hits").get<std::uint64_t>();
      for (auto& l : t["multi_candidate_leaves"]) l["hits"] = l.at("hits").get<std::uint64_t>() + hits[l.at("node")];
    }
}
}  // namespace

bool merge_results(const std::vector<nlohmann::json>& results, nlohmann::json& merged,
                   std::string& error) {
  if (results.empty()) { error = "no result documents"; return false; }
  try {
    merged = results.front();
    merged["shard"] = nlohmann::json::array();
    for (std::size_t i = 0; i < results.size(); ++i) {
      const auto& r = results[i];
      if (r.value("format", "") != kFormat) {
        error = "input " + std::to_string(i + 1) + ": format is not " + kFormat;
        return false;
      }
      if (r.at("family") != merged.at("family")) {
        error = "input " + std::to_string(i + 1) + ": family " + r.at("family").dump() +
                " differs from " + merged.at("family").dump();
        return false;
      }
      merged["shard"].push_back(r.at("shard"));
      if (i == 0) continue;
      if (r.contains("steering"))
        for (const auto& st : r.at("steering")) merged["steering"].push_back(st);
      merged["steering_failures"] = merged.value("steering_failures", std::uint64_t{0}) +
                                    r.value("steering_failures", std::uint64_t{0});
      // checks by name
      for (const auto& c : r.at("checks")) {
        bool found = false;
        for (auto& m : merged["checks"]) {
          if (m.at("name") != c.at("name")) continue;
          found = true;
          for (const char* k : {"cases", "failed", "discarded"})
            m[k] = m.at(k).get<std::uint64_t>() + c.at(k).get<std::uint64_t>();
          if (c.contains("decisions_differ"))
            m["decisions_differ"] = m.value("decisions_differ", std::uint64_t{0}) +
                                    c.at("decisions_differ").get<std::uint64_t>();
          if (c.contains("max_time_difference"))
            m["max_time_difference"] = std::max(m.value("max_time_difference", 0.0),
                                                c.at("max_time_difference").get<double>());
          for (const auto& f : c.at("failures"))
            if (m["failures"].size() < 50) m["failures"].push_back(f);
          merge_check_extras(m, c);
        }
        if (!found) merged["checks"].push_back(c);
      }
      if (r.contains("quality") && merged.contains("quality")) merge_quality(merged["quality"], r.at("quality"));
      if (r.contains("step2") && merged.contains("step2")) {  // type4: the Step 2 figures
        auto& m = merged["step2"];
        for (const char* k : {"profiles", "no_profile", "no_profile_at_a_boundary",
                              "no_profile_within_motion_tolerance", "found_by_retry", "oracle_disagrees"})
          m[k] = u64(m, k) + u64(r.at("step2"), k);
        for (const auto& x : r.at("step2").value("oracle_disagree_examples", nlohmann::json::array()))
          if (m["oracle_disagree_examples"].size() < 20) m["oracle_disagree_examples"].push_back(x);
      }
      // trees by name, edges by (from, to, branch), leaves by node
      for (const auto& t : r.at("trees")) {
        bool found = false;
        for (auto& m : merged["trees"]) {
          if (m.at("tree") != t.at("tree")) continue;
          found = true;
          if (m.at("sha256") != t.at("sha256")) {
            error = "tree " + t.at("tree").get<std::string>() +
                    ": the inputs were made from different versions of the tree (sha256 differs)";
            return false;
          }
          std::map<std::string, std::uint64_t> hits;
          for (const auto& e : t.at("edges")) hits[edge_key(e)] += e.at("hits").get<std::uint64_t>();
          for (auto& e : m["edges"]) e["hits"] = e.at("hits").get<std::uint64_t>() + hits[edge_key(e)];
          std::map<std::string, std::uint64_t> leaf_hits;
          for (const auto& l : t.at("leaves")) leaf_hits[l.at("node")] += l.at("hits").get<std::uint64_t>();
          for (auto& l : m["leaves"]) l["hits"] = l.at("hits").get<std::uint64_t>() + leaf_hits[l.at("node")];
          for (const char* k : {"domain_checks", "domain_violations"})
            m[k] = m.at(k).get<std::uint64_t>() + t.at(k).get<std::uint64_t>();
          // (type4 Step 1 trees: the cases that stopped before the tree, optional)
          if (m.contains("not_evaluated") || t.contains("not_evaluated"))
            m["not_evaluated"] = m.value("not_evaluated", std::uint64_t{0}) + t.value("not_evaluated", std::uint64_t{0});
          for (const auto& x : t.at("domain_violation_examples"))
            if (m["domain_violation_examples"].size() < 20) m["domain_violation_examples"].push_back(x);
        }
        if (!found) merged["trees"].push_back(t);
      }
    }
  } catch (const nlohmann::json::exception& e) {
    error = std::string("malformed result document: ") + e.what();
    return false;
  }
  return true;
}

}  // namespace otg::reports
