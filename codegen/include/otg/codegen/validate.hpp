// Semantic validation of a loaded family (trees/FORMAT.md, "Validation").
#pragma once

#include <string>

#include "otg/codegen/diagnostic.hpp"
#include "otg/codegen/model.hpp"

namespace otg::codegen {

// Parses all expressions, resolves node references and root, and appends every problem found.
void validate_family(Family& family, Diagnostics& diags);

// Profile name with every "Pos" and "Neg" token swapped ("PosZeroNeg" -> "NegZeroPos").
// Tokens start at upper-case letters.
std::string mirror_profile_name(const std::string& name);

}  // namespace otg::codegen
