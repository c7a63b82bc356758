// The result of one problem of `otg solve` as one JSON object (one output line).
#pragma once

#include <string>

#include <otg/result.hpp>
#include <otg/trajectory.hpp>

#include "line_error.hpp"
#include "problem_json.hpp"

namespace otg::cli {

using DynTrajectory = otg::Trajectory<0, double>;

// The LineError for a failed otg::calculate(in, traj, diag). `traj` (optional) is the trajectory
// it filled: a synchronization time beyond the maximum is named with its figure and the DOF that
// sets it.
LineError error_of_diagnostic(const DynInput& in, const otg::Diagnostic& diag, const DynTrajectory* traj = nullptr);

// {"result":"ok","duration":t_sync,"min_durations":[...],"inoperative":[...],"profiles":[...]}
// A DOF that is not enabled has min_durations null, inoperative [] and profile null.
std::string format_solution(const DynInput& in, const DynTrajectory& traj);

// {"result":"error","code":"...","message":"..."}
std::string format_error(const LineError& error);

}  // namespace otg::cli
