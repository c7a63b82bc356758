// RapidCheck generators shared by the input distributions of every family (type2_inputs.hpp,
// type4_inputs.hpp). All of them ignore RapidCheck's size parameter, so that the documented
// distributions are what is drawn at every size.
#pragma once

#include <cmath>

#include <rapidcheck.h>

namespace otg::verify {

// An integer uniform in [lo, hi) whatever the size parameter. (rc::gen::inRange scales its range
// with the size: at size s it draws from [lo, lo + (hi - lo) s / 100], so with the sizes 0..100 of
// a run its values lean towards lo. Found by `otg verify --mutants`: velocities just below +vmax,
// the mirror image of common ones, were practically never drawn. The documented distributions
// hold only with the size fixed.)
inline rc::Gen<int> uniform_int(int lo, int hi) { return rc::gen::resize(rc::kNominalSize, rc::gen::inRange<int>(lo, hi)); }

// log-uniform in [lo, hi] (10^6 steps)
inline rc::Gen<double> log_uniform(double lo, double hi) {
  return rc::gen::map(uniform_int(0, 1000001), [lo, hi](int k) {
    return lo * std::pow(hi / lo, k / 1000000.0);
  });
}

// Which inputs the families' problems() draw (`otg verify --domain`): their hard-case mixtures,
// or only the whole documented domain (whole_domain(), README "Tolerances and numeric range").
enum class Domain { hard, whole };
inline Domain& sampled_domain() {
  static Domain d = Domain::hard;
  return d;
}

// uniform in [0, 1] (10^6 steps)
inline rc::Gen<double> unit() {
  return rc::gen::map(uniform_int(0, 1000001), [](int k) { return k / 1000000.0; });
}

}  // namespace otg::verify
