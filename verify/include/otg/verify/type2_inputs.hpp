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
// That is the *hard-case* distribution. problems() draws from three equally often:
//   hard cases as above;
//   hard cases in other units: every length times lambda and every time times tau, lambda and
//     tau log-uniform in [1e-6, 1e6] (kept when the problem stays inside the domain, else 1);
//   the whole documented domain (README "Tolerances and numeric range", whole_domain()):
//     vmax, amax log-uniform in [1e-8, 1e8] independently; v within the limit (35%), 1 to 1e3
//     times beyond it (log-uniform, 20%), exactly +-vmax (10%), zero (10%), a few ulps of vmax
//     (5%), or toward the target (20%); vt 40% uniform, 20% exactly +-vmax, 15% zero, 10% a few
//     ulps off +-vmax, 15% equal to v (clipped); |p| log-uniform in [1e-8, 1e8] (or 0);
//     the distance log-uniform in [1e-12, 1e12] times the motion's own scale (vmax^2 / amax
//     capped by the velocities), exactly 0 (5%), a few ulps (5%), or on a threshold (10%);
//     |pt| <= 1e8.
#pragma once

#include <cmath>
#include <limits>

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

inline rc::Gen<Draw> hard_cases() {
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

// The documented domain of inputs (validate.hpp): what every draw must lie in.
inline bool in_domain(const Draw& d) {
  auto limit = [](double x) { return x >= 1e-8 && x <= 1e8; };
  return limit(d.vmax) && limit(d.amax) && std::fabs(d.p) <= 1e8 && std::fabs(d.pt) <= 1e8 &&
         std::fabs(d.v) <= 1e3 * d.vmax && std::fabs(d.vt) <= d.vmax;
}

// d in units where a length is lambda and a time tau of d's.
inline Draw in_units(const Draw& d, double lambda, double tau) {
  const double v = lambda / tau, a = lambda / (tau * tau);
  return {d.p * lambda, d.v * v, d.pt * lambda, d.vt * v, d.vmax * v, d.amax * a};
}

inline rc::Gen<Draw> scaled_hard_cases() {
  return rc::gen::exec([] {
    const Draw d = *hard_cases();
    const Draw s = in_units(d, std::pow(10.0, -6 + 12 * *unit()), std::pow(10.0, -6 + 12 * *unit()));
    return in_domain(s) ? s : d;
  });
}

inline rc::Gen<Draw> whole_domain() {
  return rc::gen::exec([] {
    Draw d{};
    d.vmax = *log_uniform(1e-8, 1e8);
    d.amax = *log_uniform(1e-8, 1e8);
    const double sgn = *rc::gen::element(-1.0, 1.0);
    const double ulps = (*uniform_int(1, 9)) * std::numeric_limits<double>::epsilon();
    const int kt = *uniform_int(0, 100), kv = *uniform_int(0, 100), kd = *uniform_int(0, 100);
    if (kt < 40) d.vt = (2 * *unit() - 1) * d.vmax;
    else if (kt < 60) d.vt = sgn * d.vmax;
    else if (kt < 75) d.vt = 0;
    else if (kt < 85) d.vt = sgn * d.vmax * (1 - ulps);
    else d.vt = 2 * d.vmax;  // equal to v, set below
    if (kv < 35) d.v = (2 * *unit() - 1) * d.vmax;
    else if (kv < 55) d.v = sgn * d.vmax * *log_uniform(1, 1e3);
    else if (kv < 65) d.v = sgn * d.vmax;
    else if (kv < 75) d.v = 0;
    else if (kv < 80) d.v = sgn * d.vmax * ulps;
    else d.v = (d.vt > 0 ? 1.0 : d.vt < 0 ? -1.0 : sgn) * *unit() * d.vmax * 1.2;
    if (d.vt > d.vmax) d.vt = std::fmax(-d.vmax, std::fmin(d.vmax, d.v));
    const double pmag = *rc::gen::element(0.0, 1.0) * *log_uniform(1e-8, 1e8);
    d.p = *rc::gen::element(-1.0, 1.0) * pmag;
    // the motion's own length scale: the travel at vmax, or the distances of its velocities
    const double w = std::fmax(std::fabs(d.v), std::fabs(d.vt));
    const double scale = std::fmax(d.vmax * d.vmax, w * w) / d.amax;
    const double A = d.amax, V = d.vmax;
    const double vin = std::fmax(-V, std::fmin(V, d.v));
    const double pin_shift = (d.v * d.v - vin * vin) / (2 * A) * (d.v > 0 ? 1 : -1);
    double dist;
    if (kd < 5) dist = -pin_shift;  // at the target after the brake (or exactly at it)
    else if (kd < 10) dist = (*uniform_int(-4, 5)) * std::numeric_limits<double>::epsilon() * (1 + std::fabs(d.p));
    else if (kd < 20) {
      const double d_direct = std::fabs(d.vt - vin) * (d.vt + vin) / (2 * A);
      const double d_stop = (vin * vin + d.vt * d.vt) / (2 * A) * (vin > 0 ? 1 : -1);
      dist = *rc::gen::element(d_direct, d_stop) * (1 + (*uniform_int(-4, 5)) * ulps);
    } else {
      dist = sgn * *log_uniform(1e-12, 1e12) * scale;
    }
    d.pt = d.p + pin_shift + dist;
    if (!(std::fabs(d.pt) <= 1e8)) d.pt = d.p + pin_shift + std::fmod(dist, 1e7);
    if (!in_domain(d)) d.pt = d.p;
    return d;
  });
}

#ifndef OTG_TYPE2_DOMAIN_SHARE
#define OTG_TYPE2_DOMAIN_SHARE 2
#endif
inline constexpr int kDomainShare = OTG_TYPE2_DOMAIN_SHARE;
inline rc::Gen<Draw> problems() {
  if (sampled_domain() == Domain::whole) return whole_domain();
  return rc::gen::exec([] {
    switch (*uniform_int(0, kDomainShare)) {
      case 0: return *hard_cases();
      case 1: return *scaled_hard_cases();
      default: return *whole_domain();
    }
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
