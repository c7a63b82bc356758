// Validation messages: "FILE: node ID: problem", "FILE: field NAME: problem" or "FILE: problem".
#pragma once

#include <string>
#include <vector>

namespace otg::codegen {

struct Diagnostic {
  std::string file;     // display path of the file (relative to the source root, '/')
  std::string subject;  // "node 1A.004", "field root", or "" for the file as a whole
  std::string problem;

  std::string to_string() const {
    return subject.empty() ? file + ": " + problem : file + ": " + subject + ": " + problem;
  }
};

using Diagnostics = std::vector<Diagnostic>;

}  // namespace otg::codegen
