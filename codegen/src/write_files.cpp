#include "otg/codegen/write_files.hpp"

#include <fstream>
#include <sstream>
#include <system_error>

namespace otg::codegen {
namespace {

bool same_content(const std::filesystem::path& p, const std::string& content) {
  std::ifstream in(p, std::ios::binary);
  if (!in) return false;
  std::ostringstream s;
  s << in.rdbuf();
  return s.str() == content;
}

}  // namespace

bool write_files(const std::filesystem::path& dir, const std::vector<GeneratedFile>& files, std::string& error) {
  for (const GeneratedFile& f : files) {
    std::filesystem::path p = dir / std::filesystem::path(f.path);
    if (same_content(p, f.content)) continue;
    std::error_code ec;
    std::filesystem::create_directories(p.parent_path(), ec);
    if (ec) {
      error = "cannot create directory " + p.parent_path().string() + ": " + ec.message();
      return false;
    }
    std::ofstream out(p, std::ios::binary | std::ios::trunc);
    out << f.content;
    out.close();
    if (!out) {
      error = "cannot write " + p.string();
      return false;
    }
  }
  return true;
}

}  // namespace otg::codegen
