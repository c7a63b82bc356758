// The tree set of Type IV: members t1a, t1b, t1c, t2 with evaluate(Context<T>&, Probe&) and
// computes. Every step function takes one, so that the verifier can substitute interpreted
// trees; GeneratedTrees is the generated one (production).
#pragma once

#include <otg/generated/type4/trees.hpp>

namespace otg::type4 {

using gen::type4::mirror;

struct GeneratedTrees {
  gen::type4::Tree1A t1a;
  gen::type4::Tree1B t1b;
  gen::type4::Tree1C t1c;
  gen::type4::Tree2 t2;
};

}  // namespace otg::type4
