// "Did you mean" hints: the closest of a list of known names to a misspelt one (used by the
// validation of trees, codegen/src/validate.cpp, and by the CLI's problem parser).
#pragma once

#include <cstddef>
#include <string>
#include <string_view>
#include <vector>

namespace otg::codegen {

// Levenshtein distance of a and b (insertions, deletions, substitutions); letters compared
// without case when `ignore_case`.
std::size_t edit_distance(std::string_view a, std::string_view b, bool ignore_case = false);

// The known name closest to `name` with a distance below `below` (the first of equally close
// ones), or empty when none is that close.
std::string_view closest_name(std::string_view name, const std::vector<std::string_view>& known, std::size_t below,
                              bool ignore_case = false);

// "; did you mean 'X'?" for the closest known name within a third of the name's length (at least
// one edit), "" when none is that close: a typo, not a different name (a name of one or two
// letters is never taken for a typo).
std::string did_you_mean_text(const std::string& name, const std::vector<std::string>& known);

}  // namespace otg::codegen
