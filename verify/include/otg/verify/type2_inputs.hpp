// Random Type II problems for the properties, drawn so that the hard cases are common:
// inoperative intervals, velocities outside the limits, tiny and zero distances, states exactly
// on the limits, targets at rest, and distances on or near the decision thresholds.
//
// Distribution (per problem; all choices independent unless stated):
//   vmax, amax   log-uniform in [0.05, 50]
//   v            40% uniform in (-vmax, vmax), 20% beyond the limit (|v| in (vmax, 3 vmax)),
//                5% exactly +-vmax, 5% near +-vmax (+-vmax (1 +- r), r log-uniform in
//                [1e-12, 1e-2]: both sides of the limit decisions), 5% zero, 5% near zero
//                (+-vmax r: both sides of the sign decisions), 20% same sign as vt (for intervals)
//   vt           60% uniform in [-vmax, vmax], 15% zero, 10% +-vmax, 15% equal to v (clipped)
//   p            uniform in [-10, 10]
//   pt - p       30% "interval band": d_direct + u (d_stop - d_direct) (v, vt of one sign),
//                15% tiny (|.| <= 1e-6 times a scale, or exactly 0),
//                10% on a threshold (d_direct, d_stop, the vmax-peak distance) times (1 +- 1e-9),
//                5% within the position precision of d_direct or d_stop (+- 3e-14, 1e-13),
//                40% normal with the scale (vmax^2 / amax)
#pragma once

#include <cmath>

#include <rapidcheck.h>

#include <otg/verify/random_gen.hpp>
#include <otg/verify/type2_oracle.hpp>

namespace otg::verify::type2 {

struct Draw {
  double p, v, pt, vt, vmax, amax;
};

// the generators of random_gen.hpp (uniform_int, log_uniform, unit), also under type2::
using otg::verify::log_uniform;
using otg::verify::uniform_int;
using otg::verify::unit;

inline rc::Gen<Draw> problems() {
  return rc::gen::exec([] {
    Draw d{};
    d.vmax = *log_uniform(0.05, 50);
    d.amax = *log_uniform(0.05, 50);
    const double u1 = *unit(), u2 = *unit(), u3 = *unit();
    const int kv = *uniform_int(0, 100);
    const int kt = *uniform_int(0, 100);
    const int kd = *uniform_int(0, 100);
    const double sgn = *rc::gen::element(-1.0, 1.0);
    // target velocity
    if (kt < 60) d.vt = (2 * u1 - 1) * d.vmax;
    else if (kt < 75) d.vt = 0;
    else if (kt < 85) d.vt = sgn * d.vmax;
    else d.vt = -1;  // set after v
    // current velocity
    if (kv < 40) d.v = (2 * u2 - 1) * d.vmax;
    else if (kv < 60) d.v = sgn * d.vmax * (1 + 2 * u2);
    else if (kv < 65) d.v = sgn * d.vmax;
    else if (kv < 70) d.v = sgn * d.vmax * (1 + (*rc::gen::element(-1.0, 1.0)) * std::pow(10.0, -12 + 10 * u2));
    else if (kv < 75) d.v = 0;
    else if (kv < 80) d.v = sgn * d.vmax * std::pow(10.0, -12 + 10 * u2);
    else d.v = (d.vt == 0 ? sgn : (d.vt > 0 ? 1.0 : -1.0)) * u2 * d.vmax * 1.2;
    if (kt >= 85) d.vt = std::fmax(-d.vmax, std::fmin(d.vmax, d.v));
    d.p = 20 * u3 - 10;
    // distance
    const double A = d.amax, V = d.vmax;
    const double vin = std::fmax(-V, std::fmin(V, d.v));  // after the limit phase
    const double pin_shift = (d.v * d.v - vin * vin) / (2 * A) * (d.v > 0 ? 1 : -1);
    const double d_direct = std::fabs(d.vt - vin) * (d.vt + vin) / (2 * A);
    const double d_stop = (vin * vin + d.vt * d.vt) / (2 * A) * (vin > 0 ? 1 : -1);
    const double d_peak = (2 * V * V - vin * vin - d.vt * d.vt) / (2 * A);
    const double scale = V * V / A;
    const double u4 = *unit();
    double dist;
    if (kd < 30) dist = d_direct + u4 * (d_stop - d_direct);
    else if (kd < 45) dist = (*rc::gen::element(0.0, 1e-12, 1e-9, 1e-6)) * sgn * scale;
    else if (kd < 55) {
      const double base = *rc::gen::element(d_direct, d_stop, d_peak, -d_peak);
      dist = base * (1 + (*rc::gen::element(-1e-9, 0.0, 1e-9)));
    } else if (kd < 60) {
      // within the position precision of a switching surface (absolute offsets of 1e-13)
      const double base = *rc::gen::element(d_direct, d_stop);
      dist = base + (*rc::gen::element(-1e-13, -3e-14, 3e-14, 1e-13));
    } else {
      dist = *rc::gen::map(uniform_int(-3000000, 3000001),
                           [](int k) { return k / 1000000.0; }) * scale;
    }
    d.pt = d.p + pin_shift + dist;
    return d;
  });
}

template <class T>
OracleProblem<T> oracle_problem(const Draw& d) {
  return {T(d.p), T(d.v), T(d.pt), T(d.vt), T(d.vmax), T(d.amax)};
}

}  // namespace otg::verify::type2

namespace rc {
template <>
struct Arbitrary<otg::verify::type2::Draw> {
  static Gen<otg::verify::type2::Draw> arbitrary() { return otg::verify::type2::problems(); }
};
}  // namespace rc
