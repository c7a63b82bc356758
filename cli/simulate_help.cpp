// The text of `otg simulate --help`. Keep it in step with simulate.cpp, simulate_scenario.cpp
// and cli/SCENARIO_FORMAT.md; tests/cli/simulate_test.cpp checks that it names every key.
#include "simulate.hpp"

namespace otg::cli {

namespace {
constexpr std::string_view kSimulateHelp = R"help(Usage: otg simulate SCENARIO.json [--csv FILE] [--summary FILE] [--plot FILE.svg]
                    [--recompute]

Run the online loop (paper Fig. 3) for a scenario: from its input, call the
generator once per control cycle, feed its output back, and fire the
scenario's events, which change the target, the limits, the selection or the
current state. Write every cycle's state as CSV, a JSON summary and, with
--plot, an SVG plot. SCENARIO.json '-' reads the scenario from stdin.

Options:
  --csv FILE        write the CSV to FILE ('-': stdout; default: stdout, or
                    none when --plot is given)
  --summary FILE    write the JSON summary to FILE ('-': stdout); default:
                    stdout when --csv names a file, else stderr
  --plot FILE.svg   draw position, velocity and acceleration of every DOF over
                    time (event times dashed grey, target-reached times green)
                    and, for 2 DOFs, the path in the plane
  --recompute       calculate the trajectory anew in every cycle (the paper's
                    loop) instead of continuing it while nothing changes
  -h, --help        print this help and exit

Scenario (JSON object; full description and examples: cli/SCENARIO_FORMAT.md):
  format          "otg-scenario/1", required
  name            string, optional (default: the file name without .json)
  description     string, optional
  cycle_time      control cycle in s, > 0, required
  duration_limit  s, > 0, optional (default 60); at most 1e6 cycles
  input           the initial input: an object with the keys of otg solve
                  (current_position, current_velocity, current_acceleration,
                  target_position, target_velocity, max_velocity,
                  max_acceleration, max_jerk, enabled), required
  events          array, optional; each event is an object with
    at            a time in s: fires in the first cycle whose time >= at
    when          "target_reached": fires in the cycle after the generator
                  returned finished for the current target
                  (exactly one of at and when)
    set           the input keys it changes (any of the keys of input), e.g.
                  {"target_position": [800, 600], "target_velocity": [100, 100]}
    name          string, optional (labels the event in summary and plot)
Events fire in order, each only after the one before it; "at" times must
increase. The run ends in the cycle in which the last target is the current
state and no event is left, or after the cycle at duration_limit.

The loop, cycle i at time t = i * cycle_time: fire the events that are due,
call the generator with the current state, write a CSV row, feed the output
back as the next cycle's current state. The generator calculates (Steps 1
and 2) in the first cycle and in every cycle an event changed the input;
in the other cycles it continues the trajectory it calculated last (with
--recompute: it calculates in every cycle; the time left then drifts by up to
1e-9 s + cycles * ulp(p) / (2 |v|), README "Online generator").

CSV: one row per cycle, columns
t,p0,v0,a0,p1,v1,a1,...,duration,result,calculated,time_since_calculation:
  t             the cycle's time
  pK, vK, aK    DOF K's current state at t (after the events fired in the
                cycle; the generator's output of the cycle before)
  duration      the time left to the target from the cycle's state (t_sync
                when calculated in the cycle; empty on error)
  result        working, finished (the target is reached within this cycle),
                or error_invalid_input, error_unsupported, error_no_solution
  calculated    1: the trajectory was calculated in the cycle; 0: continued
                (or an error)
  time_since_calculation  the cycle's time on that trajectory: cycles since
                the calculation times cycle_time (empty on error)

Summary (JSON object, "format": "otg-simulate-summary/1"):
  scenario, file, dofs, cycle_time, duration_limit
  end              completed, duration_limit or error
  replanning       on_change (the default) or every_cycle (--recompute)
  cycles           the number of cycles (CSV rows); duration: the last row's t
  calculations     the number of cycles that calculated (CSV calculated = 1)
  events           per event: index, at or when, fired, cycle and time when it
                   fired (null if it did not), set
  targets_reached  per target reached: after_event (null: the input's target),
                   cycle (its CSV row says finished), time (= that row's t +
                   duration: when the trajectory reaches the target),
                   target_position, target_velocity
  final_state      the last row's time, position, velocity, acceleration and
                   target
  errors           [] or per error: code, message, cycle and time (codes as
                   in otg solve --help, e.g. no_solution or unsupported_type),
                   or code duration_limit

Exit status:
  0  the run completed: the last target was reached
  1  the generator returned an error (e.g. no_solution, an internal failure)
     or duration_limit was reached; the CSV and summary are written up to
     there
  2  usage error, unreadable scenario, or a bad scenario: the message names the
     field or the event, e.g. "events[1]: at = 1 is not after events[0].at = 2
     (event times must increase)"; nothing is written

Example (paper Fig. 19; fig19_type2.json: the same without the jerk limit):
  otg simulate examples/scenarios/fig19.json --csv fig19.csv \
      --summary fig19.json --plot fig19.svg
)help";
}  // namespace

std::string_view simulate_help() noexcept { return kSimulateHelp; }

}  // namespace otg::cli
