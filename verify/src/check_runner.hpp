// One check of `otg verify` over its budget, for any family: draws case i from the i-th split of
// one seeded RapidCheck generator (so that shards draw exactly the cases of the unsharded run),
// runs the check, counts, records the first failures with their replay commands and shrinks them
// along RapidCheck's shrink tree. The probe set (one coverage probe per tree, members with an
// `edges` array) is passed through to the check and counted on the progress line.
#pragma once

#include <algorithm>
#include <chrono>
#include <cstdint>
#include <map>
#include <optional>
#include <sstream>
#include <string>
#include <type_traits>

#include <nlohmann/json.hpp>
#include <rapidcheck.h>

#include "run.hpp"
#include "watchdog.hpp"

namespace otg::verify::runner {

struct CheckCounts {
  std::uint64_t cases = 0, failed = 0, discarded = 0;
  nlohmann::json failures = nlohmann::json::array();
  // failures by the kind a check gives in front of its message ("[kind] ..."); empty for checks
  // that give none
  std::map<std::string, std::uint64_t> kinds;
};

// The kind in front of a message, "[incomplete] step 1 failed" -> "incomplete"; "" if none.
inline std::string failure_kind(const std::string& m) {
  if (m.size() < 3 || m[0] != '[') return "";
  const auto e = m.find(']');
  return e == std::string::npos ? "" : m.substr(1, e - 1);
}

// Edges hit so far and all edges, over the probes of a family's trees.
template <class... P>
std::size_t edges_hit(const P&... p) {
  std::size_t n = 0;
  ([&] { for (auto h : p.edges) n += h != 0; }(), ...);
  return n;
}
template <class... P>
std::size_t edge_total(const P&... p) {
  return (p.edges.size() + ... + 0);
}

// The one-line command that reruns check `name` on one case (see replay_check); `family_option`
// is "" for type2 (the default family) or e.g. "--family type4 ".
inline std::string replay_command(const std::string& family_option, const std::string& name,
                                  const nlohmann::json& described) {
  nlohmann::json c = {{"input", described.at("input")}};
  for (const char* k : {"choice", "u", "relative_segment"})
    if (described.contains(k)) c[k] = described.at(k);
  return "otg verify " + family_option + "--replay " + name + " --case '" + c.dump() + "'";
}

// Runs check `name`: `check(case, applicable, probes)` returns a failure message or nothing
// (applicable false: discarded); `describe(case)` gives the failure's JSON ("input", "replay",
// ...); `coverage(probes)` gives {edges hit, edge total} for the progress line. Shrinking a
// failure evaluates at most `shrink_tries` candidate cases.
template <class Case, class Probes, class Check, class Describe, class Coverage>
CheckCounts run_one(const std::string& name, const RunOptions& o, const rc::Gen<Case>& gen,
                    std::uint64_t salt, Probes& probes, Check&& check, Describe&& describe,
                    Coverage&& coverage, const std::string& family_option = "",
                    std::uint64_t shrink_tries = ~std::uint64_t{0}) {
  using Clock = std::chrono::steady_clock;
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
    // what the watchdog needs to describe this case if it hangs (it reads it while the case runs)
    struct InFlight {
      const std::remove_reference_t<Describe>* describe;
      const Case* value;
      const std::string* family_option;
      const std::string* name;
    } in_flight{&describe, &value, &family_option, &name};
    if (o.watchdog)
      o.watchdog->begin(name.c_str(), index, [](const void* p) {
        const auto& f = *static_cast<const InFlight*>(p);
        return replay_command(*f.family_option, *f.name, (*f.describe)(*f.value));
      }, &in_flight);
    const auto failure = check(value, applicable, probes);
    if (o.watchdog) o.watchdog->end();
    if (!applicable) { ++c.discarded; continue; }
    ++c.cases;
    if (failure) {
      ++c.failed;
      if (const auto k = failure_kind(*failure); !k.empty()) ++c.kinds[k];
      if (c.failures.size() < 20) {
        nlohmann::json f = describe(value);
        f["message"] = *failure;
        f["case_index"] = index;
        f["replay_check"] = replay_command(family_option, name, f);
        // shrink along RapidCheck's shrink tree: repeatedly take the first smaller case that
        // still fails (its own probes, so that the coverage counts stay those of the run)
        auto smallest = shrinkable;
        std::string message = *failure;
        int steps = 0;
        std::uint64_t tries = 0;
        for (bool smaller = true; smaller && steps < 500;) {
          smaller = false;
          auto shrinks = smallest.shrinks();
          while (tries < shrink_tries) {
            auto s = shrinks.next();
            if (!s) break;
            ++tries;
            Probes scratch;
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
          f["shrunk"]["replay_check"] = replay_command(family_option, name, f["shrunk"]);
          f["shrink_steps"] = steps;
        }
        c.failures.push_back(f);
      }
    }
    const auto now = Clock::now();
    if (o.progress && now - last_report > std::chrono::seconds(1)) {
      last_report = now;
      const auto [hit, total] = coverage(probes);
      std::ostringstream s;
      s << name << ": " << c.cases << " cases, " << c.failed << " failed, edges hit " << hit << "/"
        << total;
      // how far: the share of the samples (or of the time budget) and the time left at this rate
      const double elapsed = std::chrono::duration<double>(now - start).count();
      const double done = budget > 0 ? std::min(1.0, elapsed / budget)
                                     : static_cast<double>(index + 1) / static_cast<double>(o.samples);
      if (budget > 0 || o.samples > 0) {
        s << "; " << (budget > 0 ? "" : std::to_string(index + 1) + "/" + std::to_string(o.samples) + ", ")
          << static_cast<int>(100 * done) << "%";
        if (done > 0) s << ", about " << static_cast<long long>(elapsed * (1 - done) / done + 0.5) << " s left in this check";
      }
      o.progress(s.str());
    }
    if (budget > 0 && std::chrono::duration<double>(now - start).count() > budget) break;
  }
  return c;
}

inline nlohmann::json check_json(const std::string& name, const std::string& doc, const CheckCounts& c) {
  nlohmann::json j = {{"name", name}, {"doc", doc}, {"cases", c.cases}, {"failed", c.failed},
                      {"discarded", c.discarded}, {"failures", c.failures}};
  if (!c.kinds.empty()) j["failed_by_kind"] = c.kinds;
  return j;
}

}  // namespace otg::verify::runner
