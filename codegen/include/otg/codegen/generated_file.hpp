// A file produced by an emitter, not yet written.
#pragma once

#include <string>

namespace otg::codegen {

struct GeneratedFile {
  std::string path;     // relative to the output directory, '/' separated: "<family>/<name>"
  std::string content;
};

}  // namespace otg::codegen
