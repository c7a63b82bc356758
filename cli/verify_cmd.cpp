#include <cerrno>
#include <charconv>
#include <cstdio>
#include <cstring>
#include <fstream>
#include <iostream>
#include <optional>

#include <mutants.hpp>
#include <run.hpp>
#include <watchdog.hpp>

#include "option_parser.hpp"
#include "tool_commands.hpp"

namespace otg::cli {

namespace {

template <class N>
bool parse_number(std::string_view s, N& out) {
  const auto r = std::from_chars(s.data(), s.data() + s.size(), out);
  return r.ec == std::errc() && r.ptr == s.data() + s.size();
}

}  // namespace

std::string_view verify_help() noexcept {
  return R"(Usage: otg verify [--family NAME] [--domain hard|whole] [--samples N | --time SECONDS]
                  [--seed S] [--shard I/N] [--case-timeout SECONDS] [--output FILE] [--quiet]
       otg verify --mutants [--family NAME] [--domain hard|whole] [--samples N] [--seed S]
                  [--mutant-filter PREFIX] [--trees DIR] [--directed-budget N]
                  [--equivalents FILE] [--jobs N] [--output FILE] [--quiet]

Runs every check of a tree family on random inputs and writes the result document (JSON,
format otg-verify-result/1, documented in verify/RESULT_FORMAT.md). Family type2:
  step1_oracle   completeness and optimality: trees 1A/1B/1C reach a leaf whose solver
                 succeeds; t_min and the inoperative interval equal the independent oracle's
  step2_outside  tree 2 reaches the target exactly, within the limits, at t_min, t_begin,
                 t_end and beyond, outside the inoperative interval
  step2_inside   strictly inside the interval tree 2 finds no profile (the holes, eq. 29)
  boundary       on every decision boundary of tree 2 (located by bisection on random
                 segments) both sides give the same trajectory (eq. 31)
  precision      the double path against the cpp_bin_float_50 path: decisions taken
                 differently (counted) and the largest difference of the results
Family type4 (trees 1A/1B/1C and 2; inputs: verify/TYPE4_INPUTS.md):
  step1_oracle   completeness (every valid input gets a result) and optimality: t_min and the
                 inoperative interval equal the enumerating oracle's (verify/TYPE4_ORACLE.md)
                 within 1e-9 (1 + t), or backward stable within the position precision;
                 failures are tagged [incomplete], [imprecise] (within 1e-6 (1 + t)) or [wrong]
  precision      the double path against the cpp_bin_float_50 path of the same trees
  step2_outside  tree 2 reaches the target exactly, within the limits, at t_min, t_begin,
                 t_end, beyond them and at t_begin + the time precision; the fixed-duration
                 oracle (verify/include/otg/verify/type4_reach.hpp) reaches it then too
  step2_inside   strictly inside the interval tree 2 finds no profile, and the fixed-duration
                 oracle confirms that none exists (the holes, eq. 28-30)
  boundary       on every decision boundary of tree 2 both sides give the same trajectory
  sync           2 to 6 DOFs through otg::calculate: t_sync is the smallest time >= every
                 t_min in no inoperative interval, every DOF reaches its target at t_sync
                 within its limits, and earlier candidates are infeasible by the oracle
                 (verify/include/otg/verify/type4_step2_checks.hpp has the tolerances)
and the tree-quality figures (nodes per tree, leaves with several candidate profiles, profile
solves per Step 1 call against the oracle's 40 families), printed and written under "quality".
For every family, on every case: the leaf-domain obligations (the path condition implies the
leaf's declared domain) and the hit count of every edge of every tree. Edges the budget left
unhit are steered for (unsharded runs): a case reaching the edge's source node is perturbed on
all scales until the edge is taken, and that case is checked too; edges still unhit are listed.

Options:
  --family NAME    tree family (default type2; known: type2, type4)
  --domain D       the inputs: hard (default: the family's hard-case mixture,
                   verify/include/otg/verify/type2_inputs.hpp, type4_inputs.hpp) or whole
                   (the whole documented domain: limits log-uniform in [1e-8, 1e8] each,
                   states up to 1e3 times beyond their limits, |p| up to 1e8, targets at
                   +-vmax, zero and few-ulp distances; whole_domain() there)
  --samples N      cases per check over all shards (default 10000)
  --time SECONDS   stop each check after its share of SECONDS (the budget of the whole run)
  --seed S         seed of the random inputs (default 1); the same seed draws the same cases
  --shard I/N      run only the cases i with i % N == I (0 <= I < N); the N shards of a run
                   together draw exactly the cases of the unsharded run. Merge their results
                   with 'otg report merge' or pass them all to 'otg report html'.
  --case-timeout SECONDS
                   a case of a check that runs longer than this is a hang: it is reported
                   on standard error with the check, the case index and its replay command
                   (with --mutants: the mutant and the command that runs it alone), and
                   otg verify exits with status 1 at once (default 60; 0: no watchdog)
  --output FILE    write the result to FILE (default: standard output)
  --quiet          no progress line on standard error
  -h, --help       print this help

Every failure in the result carries two replay commands: "replay" (the problem as an
'otg solve' line) and "replay_check" ('otg verify --replay CHECK --case JSON', which reruns the
check on exactly that case); failures are shrunk (RapidCheck's shrink trees) and the smallest
failing case is recorded under "shrunk" with its own replay command.
  --replay CHECK --case JSON   rerun one check on one case and print the outcome (exit 1 if it
                               fails); with --family type4 for the type4 checks

Mutation testing (--mutants, families type2 and type4): seeded faults are applied to copies of
the JSON trees (every decision: flip the comparison, shift the threshold up and down by a
relative 1e-3, swap the targets of then and else; every leaf: each other profile; every edge
action: drop it), each mutant is validated, interpreted and run through step1_oracle,
step2_outside, step2_inside and boundary (with the leaf-domain obligations) on N cases per check
(the cases of 'otg verify' with the same family, domain and seed). A mutant is killed when a check fails.
Writes a JSON document (format otg-mutants-result/1, verify/RESULT_FORMAT.md) and prints a summary
per tree and every survivor; survivors proven equivalent are listed with the proof in
verify/MUTANTS.md (type2) or verify/MUTANTS_TYPE4.md (type4).
  --mutants              run the mutation test instead of the checks
  --samples N            cases per check (default with --mutants: 20000 for type2, enough to
                         reach its rarest edge, 1C.010, about 6 times; 2000 for type4)
  --mutant-filter PREFIX only the mutants whose id starts with PREFIX (e.g. 1A, 2.004, 1B.005:flip)
  --trees DIR            the family's tree folder (default: trees/FAMILY of the source tree)
  --equivalents FILE     the equivalence table (default: the family's, of the source tree)
  --jobs N               worker threads (default: one per core)
  --directed-budget N    type4: a mutant that survives these cases gets directed ones: up to N
                         cases near its node (bisection across its decision, perturbations of
                         the cases that reach it) evaluated with and without the mutant, and
                         those on which it decides differently run through the checks; the
                         unmutated trees must pass them too (default 20000; 0: none)

Exit status: 0 no failure (and, for an unsharded run, every edge hit); 1 failures, edges never
hit, or a case that hung (--case-timeout); 2 usage error, or the document could not be written. With --mutants: 0 when every valid mutant is killed or listed as equivalent,
1 otherwise (or when the unmutated trees fail a check), 2 usage error or unreadable trees.

Examples:
  otg verify --samples 100000 --seed 7 --output nightly.json
  otg verify --family type4 --time 480 --output type4.json
  otg verify --mutants --output mutants.json
  otg verify --mutants --family type4 --mutant-filter 1A --output mutants-type4-1A.json
)";
}

namespace {

// Opens `output` for writing unless it is empty (standard output); false (and a message) if not.
bool open_output(const std::string& output, std::ofstream& file, OptionParser& p) {
  if (output.empty()) return true;
  file.open(output);
  return file ? true : p.fail("cannot write '" + output + "'");
}

// Writes the document to `output` (or standard output); false (and a message naming the file)
// when it could not be written completely, e.g. a full disk.
bool write_document(const nlohmann::json& doc, const std::string& output, std::ofstream& file, Streams io) {
  std::ostream& os = output.empty() ? io.out : file;
  os << doc.dump(2) << "\n";
  os.flush();
  if (!output.empty()) file.close();
  if (os && (output.empty() || file)) return true;
  io.err << "otg verify: cannot write " << (output.empty() ? std::string("standard output") : "'" + output + "'")
         << ": " << std::strerror(errno) << "\n";
  return false;
}

// `otg verify --mutants`: the summary on `err`, the document on `out`.
int run_mutants(verify::mutants::Options m, const std::string& output, bool quiet, Streams io,
                OptionParser& p) {
  std::ofstream file;
  if (!open_output(output, file, p)) return kExitUsage;
  if (!quiet) m.progress = [&](const std::string& line) { io.err << "\r" << line << "          " << std::flush; };
  nlohmann::json r;
  try {
    r = verify::mutants::run(m);
  } catch (const std::exception& e) {
    if (!quiet) io.err << "\n";
    io.err << "otg verify: " << e.what() << "\n";
    return kExitUsage;
  }
  if (!quiet) io.err << "\n";
  if (!write_document(r, output, file, io)) return kExitUsage;

  const auto& base = r.at("baseline");
  if (!base.at("passed").get<bool>()) {
    const auto& f = base.at("failures").at(0);
    io.err << "baseline FAILED: the unmutated trees fail " << base.at("failed") << " cases (left out of the mutant "
           << "runs), e.g. " << f.at("check").get<std::string>() << " case " << f.at("case_index") << ": "
           << f.at("message").get<std::string>() << "\n";
  }
  for (const auto& t : r.at("trees")) {
    char rate[32];
    std::snprintf(rate, sizeof rate, "%.1f%%", 100 * t.at("kill_rate").get<double>());
    const std::string name = t.at("tree").get<std::string>();  // "prelude": the family's, in every tree
    io.err << (name == "prelude" ? "prelude of " + t.at("source").get<std::string>() : "tree " + name) << ": "
           << t.at("total") << " mutants, "
           << t.at("killed") << " killed, " << t.at("survived") << " survived (" << t.at("equivalent")
           << " equivalent, " << t.at("unexplained") << " unexplained), " << t.at("invalid") << " invalid; kill rate "
           << rate << "\n";
  }
  for (const auto& x : r.at("mutants")) {
    if (x.at("status") != "survived") continue;
    io.err << "  survived " << x.at("id").get<std::string>() << ": " << x.at("description").get<std::string>() << "\n";
    if (x.at("equivalent").get<bool>()) io.err << "    equivalent: " << x.at("reason").get<std::string>() << "\n";
    else io.err << "    UNEXPLAINED: not listed in " << r.at("equivalents_file").get<std::string>() << "\n";
  }
  for (const auto& id : r.at("stale_equivalents"))
    io.err << "warning: " << id.get<std::string>() << " is listed as equivalent but was killed\n";
  for (const auto& id : r.at("unknown_equivalents"))
    io.err << "warning: " << id.get<std::string>() << " is listed as equivalent but is no mutant of the trees\n";
  return verify::mutants::passed(r) ? kExitOk : kExitLineErrors;
}

// The tree-quality figures of a type4 result (verify/RESULT_FORMAT.md, "quality").
void print_quality(const nlohmann::json& q, std::ostream& err) {
  char line[256];
  std::snprintf(line, sizeof line,
                "quality: %.4f profile solves per Step 1 call (%llu calls; the oracle solves %d families "
                "per call); %.1f us per Step 1 call, %.1f us per oracle call (long double)\n",
                q.at("mean_solves_per_step1").get<double>(),
                static_cast<unsigned long long>(q.at("step1_calls").get<std::uint64_t>()),
                q.at("oracle_families_per_step1").get<int>(), q.at("mean_step1_microseconds").get<double>(),
                q.at("mean_oracle_microseconds").get<double>());
  err << line;
  for (const auto& t : q.at("trees")) {
    err << "  tree " << t.at("tree").get<std::string>() << ": " << t.at("nodes") << " nodes (" << t.at("decisions")
        << " decisions, " << t.at("leaves") << " leaves), " << t.at("edges") << " edges; "
        << t.at("mean_candidates_per_call").get<double>() << " candidates per call; leaves with several candidates:";
    if (t.at("multi_candidate_leaves").empty()) err << " none";
    for (const auto& l : t.at("multi_candidate_leaves"))
      err << " " << l.at("node").get<std::string>() << " (" << l.at("profiles").size() << " candidates, "
          << l.at("hits") << " hits)";
    err << "\n";
  }
}

}  // namespace

int run_verify(std::span<const std::string_view> args, Streams io) {
  verify::RunOptions o;
  verify::mutants::Options m;
  std::string trees_dir, equivalents;  // --trees, --equivalents ("" = the family's defaults)
  std::string output;
  bool quiet = false, mutants = false, samples_given = false, time_or_shard = false, mutant_only = false;
  bool time_given = false;
  std::string replay, replay_case;
  OptionParser p("verify", args, io.err);
  double case_timeout = 60;
  bool case_timeout_given = false;
  const std::string_view with_value[] = {"--family", "--domain", "--samples", "--time", "--seed", "--shard", "--case-timeout",
                                         "--output", "--mutant-filter", "--trees", "--equivalents",
                                         "--jobs", "--replay", "--case", "--directed-budget"};
  const std::string_view flags[] = {"--quiet", "--help", "-h", "--mutants"};
  bool help = false;
  const bool ok = p.parse(with_value, flags, [&](std::string_view name, std::string_view value) {
    if (name == "--help" || name == "-h") help = true;
    else if (name == "--quiet") quiet = true;
    else if (name == "--mutants") mutants = true;
    else if (name == "--replay") replay = value;
    else if (name == "--case") replay_case = value;
    else if (name == "--family") o.family = value;
    else if (name == "--domain") {
      if (value != "hard" && value != "whole")
        return p.fail("--domain needs hard or whole, not '" + std::string(value) + "'");
      o.domain = value;
    }
    else if (name == "--output") output = value;
    else if (name == "--mutant-filter") { m.filter = value; mutant_only = true; }
    else if (name == "--trees") { trees_dir = std::string(value); mutant_only = true; }
    else if (name == "--equivalents") { equivalents = std::string(value); mutant_only = true; }
    else if (name == "--jobs") {
      mutant_only = true;
      if (!parse_number(value, m.jobs) || m.jobs == 0)
        return p.fail("--jobs needs a positive integer, not '" + std::string(value) + "'");
    } else if (name == "--directed-budget") {
      mutant_only = true;
      if (!parse_number(value, m.directed_budget))
        return p.fail("--directed-budget needs a non-negative integer, not '" + std::string(value) + "'");
    } else if (name == "--samples") {
      samples_given = true;
      if (!parse_number(value, o.samples) || o.samples == 0)
        return p.fail("--samples needs a positive integer, not '" + std::string(value) + "'");
    } else if (name == "--time") {
      time_or_shard = true;
      time_given = true;
      if (!parse_number(value, o.seconds) || !(o.seconds > 0))
        return p.fail("--time needs a positive number of seconds, not '" + std::string(value) + "'");
      o.samples = ~std::uint64_t{0} >> 1;  // the time budget decides
    } else if (name == "--case-timeout") {
      case_timeout_given = true;
      if (!parse_number(value, case_timeout) || !(case_timeout >= 0))
        return p.fail("--case-timeout needs a number of seconds >= 0, not '" + std::string(value) + "'");
    } else if (name == "--seed") {
      if (!parse_number(value, o.seed))
        return p.fail("--seed needs a non-negative integer, not '" + std::string(value) + "'");
    } else if (name == "--shard") {
      time_or_shard = true;
      const auto slash = value.find('/');
      if (slash == std::string_view::npos || !parse_number(value.substr(0, slash), o.shard) ||
          !parse_number(value.substr(slash + 1), o.shards) || o.shards == 0 || o.shard >= o.shards)
        return p.fail("--shard needs I/N with 0 <= I < N, not '" + std::string(value) + "'");
    }
    return true;
  });
  if (!ok) return kExitUsage;
  if (help) {
    io.out << verify_help();
    return kExitOk;
  }
  if (samples_given && time_given) {
    p.fail("--samples and --time exclude each other (--time sets the number of cases by the budget)");
    return kExitUsage;
  }
  if (!p.positional().empty()) {
    p.fail("unexpected argument '" + p.positional().front() + "'");
    return kExitUsage;
  }
  if (!verify::known_family(o.family)) {
    p.fail("unknown family '" + o.family + "' (known: type2, type4)");
    return kExitUsage;
  }
  if (case_timeout_given && (!replay.empty() || !replay_case.empty())) {
    p.fail("--case-timeout applies to the checks' runs and to --mutants, not to --replay");
    return kExitUsage;
  }
  if (!replay.empty() || !replay_case.empty()) {
    if (replay.empty() || replay_case.empty()) {
      p.fail("--replay CHECK and --case JSON go together");
      return kExitUsage;
    }
    const nlohmann::json c = nlohmann::json::parse(replay_case, nullptr, false);
    if (c.is_discarded() || !c.is_object() || !c.contains("input") || !c.at("input").is_object()) {
      p.fail("--case needs a JSON object with \"input\" (as in a failure of the result document)");
      return kExitUsage;
    }
    nlohmann::json r;
    try {
      r = verify::replay_check(o.family, replay, c);
    } catch (const nlohmann::json::exception& e) {
      p.fail(std::string("--case: ") + e.what());
      return kExitUsage;
    }
    if (r.contains("error")) {
      p.fail("unknown check '" + replay + "' (" +
             (o.family == "type4" ? "step1_oracle, precision, step2_outside, step2_inside, boundary, sync"
                                  : "step1_oracle, step2_outside, step2_inside, boundary, precision") + ")");
      return kExitUsage;
    }
    io.out << r.dump() << "\n";
    return r.at("failed").get<bool>() ? kExitLineErrors : kExitOk;
  }
  if (mutants) {
    const verify::mutants::Options defaults = verify::mutants::default_options(o.family);
    m.source_root = defaults.source_root;
    m.trees_dir = trees_dir.empty() ? defaults.trees_dir : std::filesystem::path(trees_dir);
    m.equivalents = equivalents.empty() ? defaults.equivalents : std::filesystem::path(equivalents);
    if (time_or_shard) {
      p.fail("--time and --shard do not apply to --mutants");
      return kExitUsage;
    }
    m.samples = samples_given ? o.samples : (o.family == "type4" ? 2000 : 20000);
    m.domain = o.domain;
    m.seed = o.seed;
    m.case_timeout = case_timeout;
    return run_mutants(m, output, quiet, io, p);
  }
  if (mutant_only) {
    p.fail("--mutant-filter, --trees, --equivalents, --jobs and --directed-budget need --mutants");
    return kExitUsage;
  }
  std::ofstream file;
  if (!open_output(output, file, p)) return kExitUsage;
  if (!quiet) o.progress = [&](const std::string& line) { io.err << "\r" << line << "   " << std::flush; };
  std::optional<verify::Watchdog> watchdog;
  if (case_timeout > 0) {
    watchdog.emplace(case_timeout, [&](const std::string& message) {
      if (!quiet) io.err << "\n";
      io.err << "otg verify: " << message << std::endl;
    });
    o.watchdog = &*watchdog;
  }
  const nlohmann::json result = verify::run_checks(o);
  watchdog.reset();
  if (!quiet) io.err << "\n";
  if (!write_document(result, output, file, io)) return kExitUsage;

  std::uint64_t failed = 0, unhit = 0;
  for (const auto& c : result.at("checks")) {
    failed += c.at("failed").get<std::uint64_t>();
    io.err << c.at("name").get<std::string>() << ": " << c.at("cases") << " cases, "
           << c.at("failed") << " failed, " << c.at("discarded") << " discarded";
    if (c.contains("failed_by_kind")) {
      const char* sep = " (";
      for (const auto& [kind, n] : c.at("failed_by_kind").items()) {
        io.err << sep << n << " " << kind;
        sep = ", ";
      }
      io.err << ")";
    }
    io.err << "\n";
    if (c.contains("oracle"))
      io.err << "  oracle: " << c.at("oracle").at("cpp_bin_float_50") << " cases also in cpp_bin_float_50, "
             << c.at("oracle").at("nearby_targets") << " with nearby targets, " << c.at("oracle").at("even_readings")
             << " by an even boundary list, " << c.at("oracle").at("inconclusive") << " inconclusive (discarded)\n";
    if (o.family != "type2" && c.contains("decisions_differ")) {  // (type2: in the document only, as before)
      // differences relative to their own tolerance 1e-9 (1 + t) (the times span 1e-9 .. 1e37 s)
      io.err << "  decisions differ in " << c.at("decisions_differ") << " cases; largest time difference with the same "
             << "decisions " << c.value("max_time_difference_over_tolerance", 0.0) << " of its tolerance ("
             << c.at("max_time_difference").get<double>() << " s at most)";
      if (c.contains("sensitive"))
        io.err << "; " << c.at("sensitive") << " more cases differ beyond the tolerance but are backward stable, by up to "
               << c.value("max_sensitive_difference_over_tolerance", 0.0) << " times it ("
               << c.at("max_sensitive_difference").get<double>() << " s at most)";
      io.err << "\n";
    }
  }
  for (const auto& s : result.at("steering")) {
    io.err << "steering " << s.at("tree").get<std::string>() << " " << s.at("edge").get<std::string>()
           << ": " << (s.at("hit").get<bool>() ? "hit" : "NOT hit") << " after " << s.at("attempts")
           << " cases" << (s.at("failure").get<std::string>().empty() ? "" : ", FAILED: ")
           << s.at("failure").get<std::string>() << "\n";
  }
  failed += result.at("steering_failures").get<std::uint64_t>();
  for (const auto& t : result.at("trees")) {
    std::uint64_t u = 0;
    for (const auto& e : t.at("edges")) u += e.at("hits").get<std::uint64_t>() == 0;
    unhit += u;
    failed += t.at("domain_violations").get<std::uint64_t>();
    // an edge is "never hit" only where every case evaluated the tree; where an earlier tree
    // failed on some cases, they did not, and its unhit edges are "not hit" (with the count)
    const std::uint64_t skipped = t.value("not_evaluated", std::uint64_t{0});
    io.err << "tree " << t.at("tree").get<std::string>() << ": " << t.at("edges").size() << " edges, " << u
           << (skipped > 0 && u > 0 ? " not hit (" + std::to_string(skipped) +
                                          " cases stopped before this tree: an earlier tree failed)"
                                    : std::string(" never hit"))
           << ", " << t.at("domain_violations") << " leaf-domain violations\n";
  }
  if (result.contains("quality")) print_quality(result.at("quality"), io.err);
  if (result.contains("step2")) {
    const auto& s2 = result.at("step2");
    io.err << "step 2: " << s2.at("profiles") << " profiles, " << s2.at("no_profile") << " durations without one ("
           << s2.at("no_profile_at_a_boundary") << " within the oracle's margin of a boundary, "
           << s2.value("no_profile_within_motion_tolerance", 0)
           << " where none reaches the target within the motion's tolerance), "
           << s2.at("found_by_retry") << " found by the retry at t_min / t_begin; valid profiles the "
           << "fixed-duration oracle rules out: " << s2.at("oracle_disagrees") << "\n";
  }
  for (const auto& x : result.value("skipped_checks", nlohmann::json::array()))
    io.err << "skipped " << x.at("check").get<std::string>() << ": " << x.at("reason").get<std::string>() << "\n";
  return failed > 0 || (o.shards == 1 && unhit > 0) ? kExitLineErrors : kExitOk;
}

}  // namespace otg::cli
