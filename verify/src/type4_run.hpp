// `otg verify --family type4`: the Type IV Step 1 checks on a budget (type4_checks.hpp), the
// coverage of trees 1A, 1B, 1C, steering, and the tree-quality figures (verify/RESULT_FORMAT.md).
#pragma once

#include <string>

#include <nlohmann/json.hpp>

#include "run.hpp"

namespace otg::verify::type4_run {

// The body of the result document: checks, trees, steering, steering_failures, quality,
// skipped_checks.
nlohmann::json run(const RunOptions& options);

// Reruns one check ("step1_oracle" or "precision") on one case {"input": <otg solve keys, with
// current_acceleration and max_jerk>}; {"check", "applicable", "failed", "message"}, or
// {"error"} for an unknown check.
nlohmann::json replay(const std::string& check, const nlohmann::json& c);

}  // namespace otg::verify::type4_run
