// Writing generated files to disk.
#pragma once

#include <filesystem>
#include <string>
#include <vector>

#include "otg/codegen/generated_file.hpp"

namespace otg::codegen {

// Writes every file below dir, creating directories. A file whose content is already identical
// is left untouched (so that its timestamp does not trigger rebuilds). Returns false and sets
// error on the first failure.
bool write_files(const std::filesystem::path& dir, const std::vector<GeneratedFile>& files, std::string& error);

}  // namespace otg::codegen
