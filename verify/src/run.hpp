// `otg verify`: run every check of a tree family on a budget of random inputs and return the
// result document (format: verify/RESULT_FORMAT.md).
#pragma once

#include <cstdint>
#include <functional>
#include <string>

#include <nlohmann/json.hpp>

namespace otg::verify {

class Watchdog;  // watchdog.hpp

struct RunOptions {
  std::string family = "type2";
  std::uint64_t samples = 10000;   // cases per check, over all shards
  double seconds = 0;              // > 0: stop each check after this share of the time budget
  std::uint64_t seed = 1;
  std::string domain = "hard";       // the inputs drawn: hard (the mixtures) or whole (random_gen.hpp)
  std::uint32_t shard = 0, shards = 1;  // this run draws the cases i with i % shards == shard
  std::function<void(const std::string&)> progress;  // called with a progress line, may be empty
  // watches every case of the checks (a case that runs longer than its timeout is reported as a
  // hang and ends the process, watchdog.hpp); nullptr: none
  Watchdog* watchdog = nullptr;
};

// The families `otg verify` knows: type2 (Step 1 and Step 2 trees) and type4 (Step 1 trees).
bool known_family(const std::string& family);

// Reruns one check on one case: `c` is {"input": <otg solve keys>, "choice", "u",
// "relative_segment"} as a failure of the result document records it. Returns
// {"check", "applicable", "failed", "message"} (or {"error"} for an unknown check).
nlohmann::json replay_check(const std::string& check, const nlohmann::json& c);

// The same for a family: type2 as above; type4: "step1_oracle" or "precision" on
// {"input": <otg solve keys, with current_acceleration and max_jerk>}.
nlohmann::json replay_check(const std::string& family, const std::string& check, const nlohmann::json& c);

// Runs the checks; the result document is returned (never throws for failing checks: they are
// reported in the document).
nlohmann::json run_checks(const RunOptions& options);

}  // namespace otg::verify
