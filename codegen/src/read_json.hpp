// Reading one JSON file of a family (internal to otg_codegen_lib): bytes, SHA-256, parse, and
// the check that no object repeats a key (the parser would keep only the last value silently).
#pragma once

#include <filesystem>
#include <string>

#include <nlohmann/json.hpp>

#include "otg/codegen/diagnostic.hpp"

namespace otg::codegen {

using Json = nlohmann::ordered_json;

// Reads and parses path; problems are reported with the display path. Returns false when the
// file cannot be opened or is not valid JSON (a repeated key is reported, but the parsed value is
// still returned).
bool read_json(const std::filesystem::path& path, const std::string& display, Diagnostics& diags, Json& out,
               std::string& sha);

}  // namespace otg::codegen
