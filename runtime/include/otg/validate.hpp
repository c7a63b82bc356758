// Input validation (paper eq. 15 and the numeric range of docs in README "Numeric range").
#pragma once

#include <cmath>

#include <otg/numeric.hpp>
#include <otg/parameters.hpp>
#include <otg/result.hpp>

namespace otg {

// The accepted range (README "Tolerances and numeric range"): positions and finite limits up to
// kMaxMagnitude, limits from kMinLimit, current velocities and accelerations up to
// kMaxStateMagnitude (a thousand times the largest limit). Each DOF is solved in its own units
// (units.hpp), so the tolerances README states hold across the whole range.
inline constexpr double kMaxMagnitude = 1e8;
inline constexpr double kMinLimit = 1e-8;
inline constexpr double kMaxStateMagnitude = 1e11;
// Longest synchronization time accepted [s]; beyond it times lose the precision README states.
inline constexpr double kMaxDuration = 1e7;

template <std::size_t N, class T>
Diagnostic validate(const Input<N, T>& in) noexcept {
  const std::size_t n = in.dofs();
  struct Field { const char* name; std::size_t size; };
  const Field sizes[] = {
      {"current_velocity", in.current_velocity.size()},
      {"current_acceleration", in.current_acceleration.size()},
      {"target_position", in.target_position.size()},
      {"target_velocity", in.target_velocity.size()},
      {"max_velocity", in.max_velocity.size()},
      {"max_acceleration", in.max_acceleration.size()},
      {"max_jerk", in.max_jerk.size()},
      {"enabled", in.enabled.size()}};
  for (const Field& f : sizes)
    if (f.size != n) return {ErrorCode::wrong_dof_count, -1, f.name};
  using std::abs;
  for (std::size_t k = 0; k < n; ++k) {
    if (!in.enabled[k]) continue;  // not considered by the algorithm (paper Sec. III)
    const int d = static_cast<int>(k);
    const struct { const char* name; const T& x; bool limit; double max; } values[] = {
        {"current_position", in.current_position[k], false, kMaxMagnitude},
        {"current_velocity", in.current_velocity[k], false, kMaxStateMagnitude},
        {"current_acceleration", in.current_acceleration[k], false, kMaxStateMagnitude},
        {"target_position", in.target_position[k], false, kMaxMagnitude},
        {"target_velocity", in.target_velocity[k], false, kMaxMagnitude},
        {"max_velocity", in.max_velocity[k], true, kMaxMagnitude},
        {"max_acceleration", in.max_acceleration[k], true, kMaxMagnitude}};
    for (const auto& f : values) {
      if (!num::is_finite(f.x)) return {ErrorCode::not_finite, d, f.name};
      if (f.limit && !(f.x > T(0))) return {ErrorCode::non_positive_limit, d, f.name};
      if (abs(f.x) > T(f.max) || (f.limit && f.x < T(kMinLimit)))
        return {ErrorCode::out_of_range, d, f.name};
    }
    const T& j = in.max_jerk[k];
    using std::isnan;
    if (isnan(j)) return {ErrorCode::not_finite, d, "max_jerk"};
    if (!(j > T(0))) return {ErrorCode::non_positive_limit, d, "max_jerk"};
    if (abs(in.target_velocity[k]) > in.max_velocity[k])
      return {ErrorCode::target_velocity_exceeds_limit, d, "target_velocity"};
    if (num::is_finite(j) && (j > T(kMaxMagnitude) || j < T(kMinLimit)))
      return {ErrorCode::out_of_range, d, "max_jerk"};
  }
  return {};
}

}  // namespace otg
