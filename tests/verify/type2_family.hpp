// The real type2 tree family, loaded and validated once per test binary (for the tests of the
// interpreter and of the mutants). A validation problem fails the test that loads it.
#pragma once

#include <gtest/gtest.h>

#include <otg/codegen/model.hpp>

namespace otg::verify::test {

inline const otg::codegen::Family& type2_family() {
  static const otg::codegen::Family f = [] {
    otg::codegen::Diagnostics d;
    auto fam = otg::codegen::load_checked_family(OTG_TREES_DIR, OTG_SOURCE_DIR, d);
    for (const auto& x : d) ADD_FAILURE() << x.to_string();
    return fam;
  }();
  return f;
}

}  // namespace otg::verify::test
