// The real tree families, loaded and validated once per test binary (for the tests of the
// interpreter and of the mutants). A validation problem fails the test that loads it.
#pragma once

#include <map>
#include <string>

#include <gtest/gtest.h>

#include <otg/codegen/model.hpp>

namespace otg::verify::test {

// The family in `dir` (e.g. trees/type4), relative to the source root OTG_SOURCE_DIR.
inline const otg::codegen::Family& checked_family(const std::string& dir) {
  static std::map<std::string, otg::codegen::Family> loaded;
  auto it = loaded.find(dir);
  if (it == loaded.end()) {
    otg::codegen::Diagnostics d;
    it = loaded.emplace(dir, otg::codegen::load_checked_family(dir, OTG_SOURCE_DIR, d)).first;
    for (const auto& x : d) ADD_FAILURE() << x.to_string();
  }
  return it->second;
}

#ifdef OTG_TREES_DIR
inline const otg::codegen::Family& type2_family() { return checked_family(OTG_TREES_DIR); }
#endif
#ifdef OTG_TYPE4_TREES_DIR
inline const otg::codegen::Family& type4_family() { return checked_family(OTG_TYPE4_TREES_DIR); }
#endif

}  // namespace otg::verify::test
