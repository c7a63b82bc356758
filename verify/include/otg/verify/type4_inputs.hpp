// Random Type IV problems (one DOF, jerk-limited, target acceleration 0) for `otg verify --family
// type4` and the property tests, drawn so that the hard cases are common: inoperative intervals,
// states outside the limits (|a| > amax, |v| > vmax, states bound to overshoot vmax), tiny
// distances, states and targets on or next to the decision thresholds of the trees, and extreme
// scales. The rationale and the measured frequencies are in verify/TYPE4_INPUTS.md.
//
// Distribution (per problem; all choices independent unless stated; "u" uniform in [0, 1]):
//   30% REFERENCE: the distribution of shared/reference (README there): p, pt ~ N(0, 4);
//       v, a, vt ~ N(0, 0.8), each non-zero with probability 0.9, 0.8, 0.7 (else 0);
//       vmax = U(0.1, 12) + |vt|, amax, jmax = U(0.1, 12).
//   70% CONSTRUCTED:
//     limits  85% vmax, amax, jmax log-uniform in [0.1, 10]; 15% the same, then one of them
//             multiplied by 10^(+-U(1, 3)) (amax^2 / jmax far above or below vmax: near Type II,
//             or never a trapezoid)
//     vt      55% uniform in [-vmax, vmax], 15% 0, 10% +-vmax, 10% +-vmax (1 - r), 10% equal to v
//             (clipped); r = 10^U(-12, -2) throughout
//     state   35% inside: v uniform in (-vmax, vmax) (1/12: 0), a uniform in (-amax, amax)
//                 (1/4: 0);
//             15% interval-friendly: v and vt of one sign, |v|, |vt| uniform in (0, vmax),
//                 a uniform in (-amax/2, amax/2);
//             30% outside (6 equal parts): |a| in (amax, 3 amax); |v| in (vmax, 3 vmax);
//                 both; bound to overshoot (|v| <= vmax, o = v + a|a|/(2 jmax) beyond the
//                 limit); coming back in (|v| > vmax, a towards the inside); o beyond -vmax
//                 while v > vmax;
//             20% on a threshold (8 equal parts): a = +-amax; v = +-vmax; o = +-vmax;
//                 vt = o; the first three with a relative offset +-r; amax^2 = jmax (vmax - vt)
//                 or jmax (vmax - v) + a^2/2 = amax^2 (the Tri/Trap decisions of 1A), exactly or
//                 times (1 +- r)
//     pt      relative to the state (pb, vb, ab) after the brake (verify/type4_brake.hpp; the
//             state itself when inside), with the distance scale S = vmax (vmax/amax + amax/jmax)
//             and the thresholds d_direct (time-optimal change to (vt, 0)), d_stop (to rest, then
//             to vt), p_up / p_down (the up-then-down / down-then-up profile touching +-vmax) and
//             the junction distances where a half becomes a trapezoid (v_up1, v_up2, v_dn1,
//             v_dn2 of trees/type4/family.json):
//             25% interval band: pb + d_direct + u (d_stop - d_direct);
//             15% tiny: pt - p = +-S 10^U(-9, -3) or exactly 0 (half), or
//                 pt - pb - d_direct = the same (half);
//             15% on a threshold (one of the 8) times (1 + {-1e-9, 0, 1e-9});
//              5% within the position precision of a threshold: +- {0.1, 0.5, 2} eps_p,
//                 eps_p = 1000 eps (1 + |p| + |pt| + (|v| + |vt| + vmax) (2 vmax/amax + 2 amax/jmax))
//                 (the runtime's, runtime/include/otg/type4/context.hpp);
//             40% normal: p + N(0, 1) 3 S
//     p       uniform in [-10, 10]
//   Then 10% of all problems (of both components) are SCALED: lengths by L = 10^U(-3, 3) and
//   times by tau = 10^U(-2, 2) (p, pt * L; v, vt, vmax * L/tau; a, amax * L/tau^2;
//   jmax * L/tau^3), the exponents halved until every value is in the accepted range
//   (runtime/include/otg/validate.hpp: magnitudes <= 1e6, limits in [1e-6, 1e6]).
// Every problem drawn is valid (|vt| <= vmax, limits in range).
#pragma once

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <limits>
#include <string>

#include <rapidcheck.h>

#include <otg/type4/context.hpp>
#include <otg/units.hpp>
#include <otg/verify/random_gen.hpp>
#include <otg/verify/type4_brake.hpp>
#include <otg/verify/type4_oracle.hpp>
#include <otg/verify/type4_thresholds.hpp>

namespace otg::verify::type4 {

struct Draw {
  double p, v, a, pt, vt, vmax, amax, jmax;
  // which parts of the mixture drew it (tags and statistics; not part of the problem)
  std::uint8_t state = 0, dist = 0;
  bool scaled = false;
};

// Names of the mixture components (Draw::state, Draw::dist).
inline const char* state_kind_name(int k) {
  static const char* const n[] = {"reference", "inside", "interval", "outside", "threshold"};
  return k >= 0 && k < 5 ? n[k] : "?";
}
inline const char* dist_kind_name(int k) {
  static const char* const n[] = {"reference", "band", "tiny", "threshold", "precision", "normal"};
  return k >= 0 && k < 6 ? n[k] : "?";
}

// Standard normal (Box-Muller on two of unit()'s 10^6 steps; |z| <= 5.3).
inline rc::Gen<double> normal() {
  return rc::gen::map(rc::gen::tuple(uniform_int(0, 1000000), uniform_int(0, 1000000)), [](const auto& k) {
    const double u1 = (std::get<0>(k) + 1) / 1000001.0, u2 = std::get<1>(k) / 1000000.0;
    return std::sqrt(-2 * std::log(u1)) * std::cos(6.283185307179586 * u2);
  });
}

// Position precision of the runtime for this problem, in the caller's units: the runtime's own
// eps_p (type4::Context::position_precision, runtime/include/otg/type4/context.hpp) of the problem
// in its units (units.hpp), converted back. The problems constructed on a surface within it
// (kd 55-59 below, the threshold problems of type4_step2_checks.hpp) must lie within the band the
// runtime decides by, not one of the verifier's own.
inline double position_precision(const Draw& d) {
  const DofProblem<double> q{d.p, d.v, d.a, d.pt, d.vt, d.vmax, d.amax, d.jmax};
  const Units u = units_of(q);
  return std::ldexp(otg::type4::Context<double>::position_precision(normalized(q, u)), u.len);
}

namespace detail {

inline double offset_r() { return std::pow(10.0, -12 + 10 * *unit()); }  // 10^U(-12, -2)

inline void draw_reference(Draw& d) {
  d.p = 4 * *normal();
  d.pt = 4 * *normal();
  d.v = *unit() < 0.9 ? 0.8 * *normal() : 0.0;
  d.a = *unit() < 0.8 ? 0.8 * *normal() : 0.0;
  d.vt = *unit() < 0.7 ? 0.8 * *normal() : 0.0;
  d.vmax = 0.1 + 11.9 * *unit() + std::fabs(d.vt);
  d.amax = 0.1 + 11.9 * *unit();
  d.jmax = 0.1 + 11.9 * *unit();
}

inline void draw_limits(Draw& d) {
  d.vmax = *log_uniform(0.1, 10);
  d.amax = *log_uniform(0.1, 10);
  d.jmax = *log_uniform(0.1, 10);
  if (*uniform_int(0, 100) < 15) {
    const double f = std::pow(10.0, (*rc::gen::element(-1.0, 1.0)) * (1 + 2 * *unit()));
    const int which = *uniform_int(0, 3);
    (which == 0 ? d.vmax : which == 1 ? d.amax : d.jmax) *= f;
  }
}

inline void draw_target_velocity(Draw& d, double sgn) {
  const int kt = *uniform_int(0, 100);
  const double u = *unit();
  if (kt < 55) d.vt = (2 * u - 1) * d.vmax;
  else if (kt < 70) d.vt = 0;
  else if (kt < 80) d.vt = sgn * d.vmax;
  else if (kt < 90) d.vt = sgn * d.vmax * (1 - offset_r());
  else d.vt = std::nan("");  // equal to v, set after the state
}

// The state (v, a), and the limits it refers to (threshold states may move amax or jmax).
inline void draw_state(Draw& d, double sgn) {
  const double V = d.vmax, A = d.amax, J = d.jmax;
  const int ks = *uniform_int(0, 100);
  const int sub = *uniform_int(0, 24);  // 0..23: divisible by 6 and 8
  const double u1 = *unit(), u2 = *unit();
  const double sg2 = *rc::gen::element(-1.0, 1.0);
  if (ks < 35) {
    d.state = 1;
    d.v = sub < 2 ? 0.0 : (2 * u1 - 1) * V;
    d.a = sub >= 20 || sub < 2 ? 0.0 : (2 * u2 - 1) * A;  // (a = 0 in 1/6 of the cases)
  } else if (ks < 50) {
    d.state = 2;
    d.v = sgn * u1 * V;
    d.vt = sgn * u2 * V;
    d.a = (*unit() - 0.5) * A;
  } else if (ks < 80) {
    d.state = 3;
    switch (sub % 6) {
      case 0: d.a = sgn * A * (1 + 2 * u1); d.v = (2 * u2 - 1) * V; break;
      case 1: d.v = sgn * V * (1 + 2 * u1); d.a = (2 * u2 - 1) * A; break;
      case 2: d.a = sgn * A * (1 + 2 * u1); d.v = sg2 * V * (1 + 2 * u2); break;
      case 3: {  // |v| <= V, but o beyond sgn V
        d.a = sgn * A * std::max(u1, 1e-3);
        d.v = sgn * (V - u2 * d.a * d.a / (2 * J));
        d.v = std::clamp(d.v, -3 * V, V);
        break;
      }
      case 4: d.v = sgn * V * (1 + 2 * u1); d.a = -sgn * A * u2; break;  // coming back in
      default: {  // v beyond +V but o beyond -V (the o side is braked first)
        d.v = sgn * V * (1 + u1);
        const double need = 2 * J * (std::fabs(d.v) + V);  // a^2 > need puts o beyond -sgn V
        d.a = -sgn * std::sqrt(need) * (1 + u2);
        break;
      }
    }
  } else {
    d.state = 4;
    const int which = sub % 8;
    const double rel = which >= 4 && which < 7 ? sg2 * offset_r() : 0.0;
    d.v = (2 * u1 - 1) * V;
    d.a = (2 * u2 - 1) * A;
    switch (which % 4) {
      case 0: d.a = sgn * A * (1 + rel); break;
      case 1: d.v = sgn * V * (1 + rel); break;
      case 2: d.v = sgn * V * (1 + rel) - d.a * std::fabs(d.a) / (2 * J); break;
      default:
        if (which == 3) {
          const double o = d.v + d.a * std::fabs(d.a) / (2 * J);
          d.vt = std::clamp(o, -V, V);
        } else {  // Tri/Trap thresholds of 1A (1A.030 - 1A.032)
          const double r = *rc::gen::element(0.0, 1.0, -1.0) * offset_r();
          if (u1 < 0.5) {
            if (std::isnan(d.vt)) d.vt = (2 * u2 - 1) * V;
            if (V - d.vt > 0) d.amax = std::sqrt(J * (V - d.vt)) * (1 + r);
          } else {
            d.a = (u2 - 0.5) * A;
            const double jj = (A * A - d.a * d.a / 2) / (V - d.v);
            if (jj > 0 && std::isfinite(jj)) d.jmax = jj * (1 + r);
          }
        }
    }
  }
}

// The target position: see the distribution above.
inline void draw_target(Draw& d, double sgn) {
  const State<double> b = brake(State<double>{d.p, d.v, d.a}, d.vmax, d.amax, d.jmax).end;
  const Thresholds th = thresholds(b.v, b.a, d.vt, d.vmax, d.amax, d.jmax);
  const double S = d.vmax * (d.vmax / d.amax + d.amax / d.jmax);
  const int kd = *uniform_int(0, 100);
  const double u = *unit();
  const int pick = *uniform_int(0, 8);
  if (kd < 25) {
    d.dist = 1;
    d.pt = b.p + th.direct + u * (th.stop - th.direct);
  } else if (kd < 40) {
    d.dist = 2;
    const double m = *uniform_int(0, 10) == 0 ? 0.0 : std::pow(10.0, -9 + 6 * *unit());
    d.pt = pick < 4 ? d.p + sgn * m * S : b.p + th.direct + sgn * m * S;
  } else if (kd < 55) {
    d.dist = 3;
    const double base = th.at(pick);
    d.pt = b.p + base * (1 + *rc::gen::element(-1e-9, 0.0, 1e-9));
  } else if (kd < 60) {
    d.dist = 4;
    d.pt = b.p + th.at(pick);
    d.pt += sgn * *rc::gen::element(0.1, 0.5, 2.0) * position_precision(d);
  } else {
    d.dist = 5;
    d.pt = d.p + 3 * S * *normal();
  }
}

inline bool in_range(const Draw& d) {
  auto lim = [](double x) { return std::isfinite(x) && x >= 1e-6 && x <= 1e6; };
  auto mag = [](double x) { return std::isfinite(x) && std::fabs(x) <= 1e6; };
  return lim(d.vmax) && lim(d.amax) && lim(d.jmax) && mag(d.p) && mag(d.v) && mag(d.a) &&
         mag(d.pt) && mag(d.vt) && std::fabs(d.vt) <= d.vmax;
}

// Lengths by 10^el, times by 10^et (exponents halved until the problem is in range).
inline Draw scale_units(const Draw& d0, double el, double et) {
  for (int k = 0; k < 6; ++k, el /= 2, et /= 2) {
    const double L = std::pow(10.0, el), tau = std::pow(10.0, et);
    Draw d = d0;
    d.p *= L; d.pt *= L;
    d.v *= L / tau; d.vt *= L / tau; d.vmax *= L / tau;
    d.a *= L / (tau * tau); d.amax *= L / (tau * tau);
    d.jmax *= L / (tau * tau * tau);
    d.vt = std::clamp(d.vt, -d.vmax, d.vmax);
    d.scaled = true;
    if (in_range(d)) return d;
  }
  return d0;
}

// The documented domain (README "Tolerances and numeric range"): limits in [1e-8, 1e8], |p|, |pt|,
// |vt| <= 1e8, |v|, |a| <= 1e11 and at most 1e3 times their limits, |vt| <= vmax.
inline bool in_domain(const Draw& d) {
  auto lim = [](double x) { return std::isfinite(x) && x >= 1e-8 && x <= 1e8; };
  auto mag = [](double x, double m) { return std::isfinite(x) && std::fabs(x) <= m; };
  return lim(d.vmax) && lim(d.amax) && lim(d.jmax) && mag(d.p, 1e8) && mag(d.pt, 1e8) &&
         mag(d.vt, d.vmax) && mag(d.v, std::fmin(1e11, 1e3 * d.vmax)) &&
         mag(d.a, std::fmin(1e11, 1e3 * d.amax));
}

}  // namespace detail

// The whole documented domain: vmax, amax, jmax log-uniform in [1e-8, 1e8] independently (every
// ratio); vt and the state as the constructed component above (inside, interval-friendly,
// outside, on a threshold), then in 20% of the problems v (10%) or a (10%) 1 to 1e3 times beyond
// its limit (log-uniform); |p| log-uniform in [1e-8, 1e8] (or 0, 50%); the target as above
// (bands, thresholds, tiny and few-ulp distances) where that stays in the domain, else the
// distance log-uniform in [1e-12, 1e3] times the motion's path bound (units.hpp) or a few ulps of
// p. Every problem drawn is in the domain (detail::in_domain).
inline rc::Gen<Draw> whole_domain() {
  return rc::gen::exec([] {
    Draw d{};
    d.vmax = *log_uniform(1e-8, 1e8);
    d.amax = *log_uniform(1e-8, 1e8);
    d.jmax = *log_uniform(1e-8, 1e8);
    const double sgn = *rc::gen::element(-1.0, 1.0);
    d.vt = std::nan("");
    detail::draw_target_velocity(d, sgn);
    detail::draw_state(d, sgn);
    const int kb = *uniform_int(0, 100);
    if (kb < 10) d.v = sgn * d.vmax * *log_uniform(1, 1e3);
    else if (kb < 20) d.a = sgn * d.amax * *log_uniform(1, 1e3);
    if (std::isnan(d.vt)) d.vt = std::clamp(d.v, -d.vmax, d.vmax);
    d.vt = std::clamp(d.vt, -d.vmax, d.vmax);
    d.p = *rc::gen::element(-1.0, 1.0) * *rc::gen::element(0.0, 1.0) * *log_uniform(1e-8, 1e8);
    const double sgn_t = *rc::gen::element(-1.0, 1.0);
    const int kt = *uniform_int(0, 100);
    const double u = *unit();
    const int ulps = *uniform_int(-4, 5);
    if (kt < 60) detail::draw_target(d, sgn_t);
    if (kt >= 60 || !detail::in_domain(d)) {
      const otg::DofProblem<double> q{d.p, d.v, d.a, d.p, d.vt, d.vmax, d.amax, d.jmax};
      const double path = std::fmax(otg::motion_scale(q).path, std::numeric_limits<double>::min());
      d.dist = 5;
      d.pt = u < 0.1 ? d.p + ulps * std::numeric_limits<double>::epsilon() * std::fabs(d.p)
                     : d.p + sgn_t * *log_uniform(1e-12, 1e3) * path;
      if (!(std::fabs(d.pt) <= 1e8)) d.pt = d.p;
    }
    if (!detail::in_domain(d)) {  // a constructed threshold may leave the domain
      d.pt = d.p;
      d.a = std::clamp(d.a, -1e3 * d.amax, 1e3 * d.amax);
      d.v = std::clamp(d.v, -1e3 * d.vmax, 1e3 * d.vmax);
      if (!detail::in_domain(d)) {
        d.vmax = d.amax = d.jmax = 1;
        d.v = d.a = d.vt = 0;
      }
    }
    return d;
  });
}

inline rc::Gen<Draw> problems() {
  if (sampled_domain() == Domain::whole) return whole_domain();
  return rc::gen::exec([] {
    Draw d{};
    const double sgn = *rc::gen::element(-1.0, 1.0);
    if (*uniform_int(0, 100) < 30) {
      detail::draw_reference(d);
    } else {
      detail::draw_limits(d);
      detail::draw_target_velocity(d, sgn);
      detail::draw_state(d, sgn);
      if (std::isnan(d.vt)) d.vt = std::clamp(d.v, -d.vmax, d.vmax);
      d.vt = std::clamp(d.vt, -d.vmax, d.vmax);
      d.p = 20 * *unit() - 10;
      detail::draw_target(d, *rc::gen::element(-1.0, 1.0));
    }
    if (*uniform_int(0, 100) < 10) d = detail::scale_units(d, 6 * *unit() - 3, 4 * *unit() - 2);
    if (!detail::in_range(d)) {  // (a constructed threshold may leave the range: fall back)
      const Draw keep = d;
      detail::draw_reference(d);
      d.state = keep.state;
    }
    return d;
  });
}

// The REFERENCE component alone (the distribution of shared/reference).
inline rc::Gen<Draw> reference_problems() {
  return rc::gen::exec([] {
    Draw d{};
    detail::draw_reference(d);
    return d;
  });
}

// The problem as an `otg solve` input line (replays a counterexample; %.17g round-trips).
inline std::string to_json(const Draw& d) {
  char buf[640];
  std::snprintf(buf, sizeof buf,
                "{\"current_position\":[%.17g],\"current_velocity\":[%.17g],"
                "\"current_acceleration\":[%.17g],\"target_position\":[%.17g],"
                "\"target_velocity\":[%.17g],\"max_velocity\":[%.17g],"
                "\"max_acceleration\":[%.17g],\"max_jerk\":[%.17g]}",
                d.p, d.v, d.a, d.pt, d.vt, d.vmax, d.amax, d.jmax);
  return buf;
}

template <class T>
Type4Problem<T> oracle_problem(const Draw& d) {
  return {T(d.p), T(d.v), T(d.a), T(d.pt), T(d.vt), T(d.vmax), T(d.amax), T(d.jmax)};
}

}  // namespace otg::verify::type4

namespace rc {
template <>
struct Arbitrary<otg::verify::type4::Draw> {
  static Gen<otg::verify::type4::Draw> arbitrary() { return otg::verify::type4::problems(); }
};
}  // namespace rc
