// The text of `otg solve --help`. Keep it in step with problem_json.cpp, result_json.cpp and
// line_error.hpp; tests/cli checks that it names every key and every error code.
#include "solve.hpp"

namespace otg::cli {

namespace {
constexpr std::string_view kSolveHelp = R"(Usage: otg solve [--input FILE] [--output FILE]

Calculate the time-optimal synchronized trajectory of every problem of a JSON
Lines stream: one problem (a JSON object) per input line, one result (a JSON
object) per output line, in input order. Blank lines are skipped but counted
for the line numbers in messages. A bad line never stops the others.

Options:
  --input FILE, --input=FILE    read problems from FILE (default, or '-': stdin)
  --output FILE, --output=FILE  write results to FILE (default, or '-': stdout)
  -h, --help                    print this help and exit

Input keys (one entry per DOF; the DOF count is the length of current_position):
  current_position      array of numbers, required
  current_velocity      array of numbers, optional (default: zeros)
  current_acceleration  array of numbers, optional (default: zeros)
  target_position       array of numbers, required
  target_velocity       array of numbers, optional (default: zeros);
                        |target_velocity| <= max_velocity
  max_velocity          array of numbers > 0, required
  max_acceleration      array of numbers > 0, required
  max_jerk              optional: absent or the string "inf" (no jerk
                        limit: Type II), or an array whose entries are
                        numbers or "inf"; a finite entry is the DOF's jerk
                        limit (Type IV)
  enabled               array of booleans, optional (default: all true);
                        a DOF that is false is not planned: its entries
                        must still have the right types, but their values
                        are not checked
A one-DOF value is still an array: write [5], not 5. Any other key is an error.
JSON has no NaN or infinity; the strings "nan", "inf" and "-inf" are read as
numbers only to be rejected (not_finite), except "inf" in max_jerk. Values and
limits must lie in the supported range: positions and target velocities
|x| <= 1e8, limits in [1e-8, 1e8], current velocities and accelerations
|x| <= 1e11 (also far beyond their limits); durations up to 1e7 s. Each DOF is
solved in its own units, so the results hold to these tolerances everywhere in
the range: position 1e-9 max(|p|, |pt|, path travelled), velocity 1e-9 of the
largest velocity the motion passes, time 1e-9 of the duration.

Output line on success:
  {"result":"ok","duration":T,"min_durations":[...],"inoperative":[...],
   "profiles":[...]}
  duration       t_sync, the duration of the synchronized trajectory
  min_durations  per DOF: t_min, the shortest duration of that DOF alone
  inoperative    per DOF: [[t_begin,t_end]] when the DOF cannot reach its target
                 at any time strictly between t_begin and t_end, else []
  profiles       per DOF: the name of the profile of the synchronized
                 trajectory (Type II: PosNeg, NegPos, PosZeroNeg, NegZeroPos,
                 PosZeroPos, NegZeroNeg; Type IV: acceleration triangles and
                 trapezoids, e.g. PosTrapZeroNegTrap)
  For a DOF that is not enabled: min_durations null, inoperative [],
  profile null.
  Numbers are written with enough digits to read back exactly.

Output line on error:
  {"result":"error","code":CODE,"message":"line N: ..."}
  The message names the line number and, where there is one, the field and the
  DOF index, e.g. "line 3: max_velocity[1] = -2 must be > 0". CODE is one of:
  malformed_json                 the line is not valid JSON (the message gives
                                 the column), or repeats a key
  not_an_object                  the line is JSON but not an object
  missing_field                  a required key is absent
  unknown_field                  a key that is not listed above (a typo?)
  wrong_type                     e.g. a number instead of an array, a string
                                 instead of a number, a number in enabled
  wrong_length                   an array's length differs from that of
                                 current_position (both lengths are given),
                                 or current_position is []
  not_finite                     "nan", "inf" or "-inf" where a finite number is
                                 required, or a number too large for a double
  non_positive_limit             a max_* entry is <= 0
  target_velocity_exceeds_limit  |target_velocity| > max_velocity
  out_of_range                   a value or limit outside the supported range
  unsupported_type               a limit combination this version cannot
                                 plan (none at present)
  no_solution, action_failed, inconsistent
                                 internal failures of the calculation on a valid
                                 input: a defect, please report the line
  imprecise                      the trajectory found misses its target by more
                                 than the tolerance above (extreme limit ratios
                                 whose precision is coarser than the motion):
                                 refused rather than returned; a defect too

Exit status:
  0  every line was solved
  1  at least one line had an error (all lines are still processed)
  2  usage error: unknown option or argument, unreadable input file or
     unwritable output file (the message names the file)

Example (one DOF, paper Fig. 6):
  $ echo '{"current_position":[50],"current_velocity":[80],"target_position":[300],"target_velocity":[70],"max_velocity":[1000],"max_acceleration":[20]}' | otg solve
  {"result":"ok","duration":2.819883720275147,"min_durations":[2.819883720275147],"inoperative":[[[4.950490243203608,10.049509756796393]]],"profiles":["PosZeroNeg"]}
)";
}  // namespace

std::string_view solve_help() noexcept { return kSolveHelp; }

}  // namespace otg::cli
