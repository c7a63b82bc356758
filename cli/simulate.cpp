// `otg simulate`: the online loop (paper Fig. 3) for a scenario with events. Only the generic
// otg::Generator API is used, so every family the generator supports runs unchanged.
#include "simulate.hpp"

#include <algorithm>
#include <cerrno>
#include <cmath>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <sstream>
#include <string>
#include <vector>

#include <otg/otg.hpp>
#include <otg/svg_plot.hpp>

#include "line_error.hpp"
#include "option_parser.hpp"
#include "result_json.hpp"

namespace otg::cli {

namespace {

using nlohmann::ordered_json;

const char* result_name(otg::Result r) {
  switch (r) {
    case otg::Result::working: return "working";
    case otg::Result::finished: return "finished";
    case otg::Result::error_invalid_input: return "error_invalid_input";
    case otg::Result::error_unsupported: return "error_unsupported";
    case otg::Result::error_no_solution: return "error_no_solution";
  }
  return "error";
}

bool is_error(otg::Result r) {
  return r != otg::Result::working && r != otg::Result::finished;
}

// Time of cycle i. When the cycle time is 1/R for an integer rate R (0.001, 0.0005, 0.004, ...)
// this is i / R, so that times read as written (1674 / 1000 = 1.674, but 1674 * 0.001 need not).
class Clock {
 public:
  explicit Clock(double cycle_time) : dt_(cycle_time) {
    const double rate = 1 / cycle_time;
    if (std::abs(rate - std::round(rate)) <= 1e-9 * rate) rate_ = std::round(rate);
  }
  double at(std::size_t i) const {
    const auto x = static_cast<double>(i);
    return rate_ > 0 ? x / rate_ : x * dt_;
  }
  // An event at time `t` fires in the first cycle whose time is >= t (up to rounding).
  bool reached(std::size_t i, double t) const { return at(i) >= t - 1e-6 * dt_; }

 private:
  double dt_;
  double rate_ = 0;
};

struct Row {
  double t = 0;
  std::vector<double> p, v, a;       // the cycle's current state (after the events it fired)
  std::vector<double> target_p, target_v;
  double duration = 0;               // time left to the target (NaN on error)
  otg::Result result = otg::Result::working;
  bool calculated = false;           // Steps 1 and 2 ran in the cycle
  double since = 0;                  // time since that calculation (NaN on error)
  std::vector<double> vmax, amax;    // the cycle's limits (kept for the plot only)
};

struct FiredEvent {
  std::size_t cycle = 0;
  double time = 0;
};

struct Reached {
  long after_event = -1;  // the last event fired before, -1 = the input's target
  std::size_t cycle = 0;
  double time = 0;         // cycle time + duration: when the trajectory ends at the target
  std::vector<double> target_p, target_v;
  std::vector<double> p, v, a;  // the state of the trajectory at that time
};

struct RunError {
  std::size_t cycle = 0;
  double time = 0;
  LineError error{LineErrorCode::no_solution, ""};
};

enum class End { completed, duration_limit, error };

const char* end_name(End e) {
  switch (e) {
    case End::completed: return "completed";
    case End::duration_limit: return "duration_limit";
    case End::error: return "error";
  }
  return "error";
}

struct Run {
  End end = End::completed;
  std::size_t cycles = 0;
  std::vector<std::optional<FiredEvent>> events;
  std::vector<Reached> reached;
  std::optional<RunError> error;
  bool target_reached = false;  // at the end: the generator had reached the current target
  Row last;
  std::vector<Row> rows;  // every row, kept only for the plot
  std::size_t calculations = 0;  // cycles that ran Steps 1 and 2
  std::string replanning;        // on_change or every_cycle (--recompute)
};

void write_csv_header(std::ostream& csv, std::size_t dofs) {
  csv << "t";
  for (std::size_t k = 0; k < dofs; ++k) csv << ",p" << k << ",v" << k << ",a" << k;
  csv << ",duration,result,calculated,time_since_calculation\n";
}

void write_csv_row(std::ostream& csv, const Row& r) {
  csv << format_number(r.t);
  for (std::size_t k = 0; k < r.p.size(); ++k)
    csv << ',' << format_number(r.p[k]) << ',' << format_number(r.v[k]) << ','
        << format_number(r.a[k]);
  csv << ',';
  if (!is_error(r.result)) csv << format_number(r.duration);
  csv << ',' << result_name(r.result) << ',' << (r.calculated ? 1 : 0) << ',';
  if (!is_error(r.result)) csv << format_number(r.since);
  csv << '\n';
}

// The online loop. Cycle i at time t_i: fire the events that are due, call the generator with
// the current state, write the row, feed the output back.
Run simulate(const Scenario& s, std::ostream& csv, bool keep_rows, otg::Replanning mode) {
  const std::size_t n = s.input.dofs();
  const Clock clock(s.cycle_time);
  otg::Generator<0> gen(s.cycle_time, n, mode);
  DynInput in = s.input;
  otg::Output<0> out(n);
  Run run;
  run.replanning = mode == otg::Replanning::on_change ? "on_change" : "every_cycle";
  run.events.resize(s.events.size());
  std::size_t next = 0;     // the next event to fire
  bool reached = false;     // the generator returned finished since the last event fired
  long last_event = -1;
  write_csv_header(csv, n);
  for (std::size_t i = 0;; ++i) {
    const double t = clock.at(i);
    // the last target is the current state and no event is left: write this state and stop
    const bool final_cycle = next == s.events.size() && reached;
    if (!final_cycle && t > s.duration_limit + 1e-6 * s.cycle_time) {
      run.end = End::duration_limit;
      break;
    }
    while (next < s.events.size()) {
      const ScenarioEvent& ev = s.events[next];
      const bool due = ev.trigger == ScenarioEvent::Trigger::at ? clock.reached(i, ev.at) : reached;
      if (!due) break;
      (void)update_problem(ev.set, "input.current_position", in);  // checked when parsed
      run.events[next] = FiredEvent{i, t};
      last_event = static_cast<long>(next);
      reached = false;
      ++next;
    }
    const otg::Result r = gen.update(in, out);
    Row row{t, in.current_position, in.current_velocity, in.current_acceleration,
            in.target_position, in.target_velocity,
            is_error(r) ? std::nan("") : out.duration, r,
            !is_error(r) && out.new_calculation,
            is_error(r) ? std::nan("") : out.time_since_calculation, {}, {}};
    run.calculations += row.calculated;
    if (keep_rows) {
      row.vmax = in.max_velocity;
      row.amax = in.max_acceleration;
    }
    write_csv_row(csv, row);
    run.cycles = i + 1;
    if (keep_rows) run.rows.push_back(row);
    run.last = std::move(row);
    if (is_error(r)) {
      run.end = End::error;
      run.error = RunError{i, t, error_of_diagnostic(in, gen.diagnostic())};
      break;
    }
    if (final_cycle) {
      run.end = End::completed;
      break;
    }
    if (r == otg::Result::finished && !reached) {
      reached = true;
      Reached rec{last_event, i, t + out.duration, in.target_position, in.target_velocity,
                  {}, {}, {}};
      for (std::size_t k = 0; k < n; ++k) {
        const auto x = gen.trajectory().at(k, gen.trajectory().duration);  // its end
        rec.p.push_back(x.p);
        rec.v.push_back(x.v);
        rec.a.push_back(x.a);
      }
      run.reached.push_back(std::move(rec));
    }
    out.pass_to_input(in);
  }
  run.target_reached = reached;
  return run;
}

ordered_json summary_of(const Scenario& s, const std::string& file, const Run& run) {
  ordered_json o;
  o["format"] = "otg-simulate-summary/1";
  o["scenario"] = s.name;
  o["file"] = file;
  o["dofs"] = s.input.dofs();
  o["cycle_time"] = s.cycle_time;
  o["duration_limit"] = s.duration_limit;
  o["end"] = end_name(run.end);
  o["replanning"] = run.replanning;
  o["cycles"] = run.cycles;
  o["calculations"] = run.calculations;
  o["duration"] = run.last.t;
  ordered_json events = ordered_json::array();
  for (std::size_t i = 0; i < s.events.size(); ++i) {
    const ScenarioEvent& ev = s.events[i];
    ordered_json e;
    e["index"] = i;
    if (!ev.name.empty()) e["name"] = ev.name;
    if (ev.trigger == ScenarioEvent::Trigger::at) e["at"] = ev.at;
    else e["when"] = "target_reached";
    e["fired"] = run.events[i].has_value();
    e["cycle"] = run.events[i] ? ordered_json(run.events[i]->cycle) : ordered_json(nullptr);
    e["time"] = run.events[i] ? ordered_json(run.events[i]->time) : ordered_json(nullptr);
    e["set"] = ev.set;
    events.push_back(std::move(e));
  }
  o["events"] = std::move(events);
  ordered_json reached = ordered_json::array();
  for (const Reached& r : run.reached) {
    ordered_json e;
    e["after_event"] = r.after_event < 0 ? ordered_json(nullptr) : ordered_json(r.after_event);
    e["cycle"] = r.cycle;
    e["time"] = r.time;
    e["target_position"] = r.target_p;
    e["target_velocity"] = r.target_v;
    e["position"] = r.p;
    e["velocity"] = r.v;
    e["acceleration"] = r.a;
    reached.push_back(std::move(e));
  }
  o["targets_reached"] = std::move(reached);
  ordered_json final_state;
  final_state["time"] = run.last.t;
  final_state["position"] = run.last.p;
  final_state["velocity"] = run.last.v;
  final_state["acceleration"] = run.last.a;
  final_state["target_position"] = run.last.target_p;
  final_state["target_velocity"] = run.last.target_v;
  o["final_state"] = std::move(final_state);
  ordered_json errors = ordered_json::array();
  if (run.end == End::duration_limit) {
    ordered_json e;
    e["code"] = "duration_limit";
    e["time"] = run.last.t;
    const auto fired = std::count_if(run.events.begin(), run.events.end(),
                                     [](const auto& f) { return f.has_value(); });
    e["message"] = "duration_limit = " + format_number(s.duration_limit) + " s reached with " +
                   std::to_string(s.events.size() - static_cast<std::size_t>(fired)) +
                   " event(s) not fired; the current target was " +
                   (run.target_reached ? "reached" : "not reached");
    errors.push_back(std::move(e));
  }
  if (run.error) {
    ordered_json e;
    e["code"] = line_error_code_name(run.error->error.code);
    e["cycle"] = run.error->cycle;
    e["time"] = run.error->time;
    e["message"] = run.error->error.message;
    errors.push_back(std::move(e));
  }
  o["errors"] = std::move(errors);
  return o;
}

otg::svg::Figure figure_of(const Scenario& s, const Run& run) {
  const std::size_t n = s.input.dofs();
  otg::svg::Figure fig;
  fig.title = s.name + " (otg simulate, cycle " + format_number(s.cycle_time) + " s)";
  for (const Row& r : run.rows) fig.t.push_back(r.t);
  const char* quantity[] = {"position", "velocity", "acceleration"};
  auto panel = [&](std::size_t q, std::size_t k) {
    otg::svg::Panel p;
    p.title = "DOF " + std::to_string(k) + " " + quantity[q];
    otg::svg::Series actual{quantity[q], {}}, target{"target", {}};
    for (const Row& r : run.rows) {
      const std::vector<double>& x = q == 0 ? r.p : q == 1 ? r.v : r.a;
      actual.y.push_back(x[k]);
      if (q == 0) target.y.push_back(r.target_p[k]);
      if (q == 1) target.y.push_back(r.target_v[k]);
    }
    p.series.push_back(std::move(actual));
    if (q < 2) p.series.push_back(std::move(target));
    if (q > 0) {  // the limits as the input had them in each cycle (events may change them)
      const char* name = q == 1 ? "vmax" : "amax";
      otg::svg::Series up{std::string("+") + name, {}, true}, down{std::string("-") + name, {}, true};
      for (const Row& r : run.rows) {
        const double m = (q == 1 ? r.vmax : r.amax)[k];
        up.y.push_back(m);
        down.y.push_back(-m);
      }
      p.series.push_back(std::move(up));
      p.series.push_back(std::move(down));
    }
    p.include_zero = q != 0;
    return p;
  };
  if (n <= 3) {  // a column per DOF, a row per quantity (as Fig. 19)
    fig.columns = n;
    for (std::size_t q = 0; q < 3; ++q)
      for (std::size_t k = 0; k < n; ++k) fig.panels.push_back(panel(q, k));
  } else {
    for (std::size_t k = 0; k < n; ++k)
      for (std::size_t q = 0; q < 3; ++q) fig.panels.push_back(panel(q, k));
  }
  auto event_label = [&](std::size_t i) {
    return s.events[i].name.empty() ? "event " + std::to_string(i) : s.events[i].name;
  };
  for (std::size_t i = 0; i < run.events.size(); ++i)
    if (run.events[i]) fig.markers.push_back({run.events[i]->time, event_label(i), "#777", false});
  for (const Reached& r : run.reached)
    fig.markers.push_back({r.time, "reached", "#2ca02c", true});

  if (n == 2 && !run.rows.empty()) {  // the path in the plane (as Fig. 18)
    otg::svg::XYPanel xy;
    xy.title = "path (DOF 0, DOF 1)";
    xy.x_label = "DOF 0";
    xy.y_label = "DOF 1";
    otg::svg::Path path{"path", {}, {}};
    for (const Row& r : run.rows) {
      path.x.push_back(r.p[0]);
      path.y.push_back(r.p[1]);
    }
    xy.paths.push_back(std::move(path));
    xy.points.push_back({run.rows.front().p[0], run.rows.front().p[1], "start", "#000"});
    // every target once ("target 0, 2" when the run returns to it)
    std::vector<std::vector<double>> targets;
    std::vector<std::string> labels;
    std::size_t count = 0;
    for (std::size_t j = 0; j < run.rows.size(); ++j) {
      const std::vector<double>& target = run.rows[j].target_p;
      if (j > 0 && target == run.rows[j - 1].target_p) continue;
      const auto it = std::find(targets.begin(), targets.end(), target);
      if (it == targets.end()) {
        targets.push_back(target);
        labels.push_back("target " + std::to_string(count++));
      } else {
        labels[static_cast<std::size_t>(it - targets.begin())] += ", " + std::to_string(count++);
      }
    }
    for (std::size_t j = 0; j < targets.size(); ++j)
      xy.points.push_back({targets[j][0], targets[j][1], labels[j], "#d62728"});
    // where the events at a time fired (those at a target fire there)
    for (std::size_t i = 0; i < run.events.size(); ++i)
      if (run.events[i] && s.events[i].trigger == ScenarioEvent::Trigger::at &&
          run.events[i]->cycle < run.rows.size()) {
        const Row& r = run.rows[run.events[i]->cycle];
        xy.points.push_back({r.p[0], r.p[1], event_label(i), "#777"});
      }
    fig.xy.push_back(std::move(xy));
  }
  return fig;
}

struct Options {
  std::string scenario;
  std::string csv = "-";
  std::optional<std::string> summary;
  std::optional<std::string> plot;
  bool recompute = false;
  bool help = false;
};

// JSON with objects indented and arrays of numbers on one line.
void write_pretty(std::ostream& os, const ordered_json& v, int indent = 0) {
  const auto dump = [](const ordered_json& x) {
    return x.dump(-1, ' ', false, ordered_json::error_handler_t::replace);
  };
  const std::string pad(static_cast<std::size_t>(indent + 2), ' ');
  const bool flat_array =
      v.is_array() && std::none_of(v.begin(), v.end(), [](const ordered_json& x) {
        return x.is_object() || (x.is_array() && !x.empty());
      });
  if (v.is_object() && !v.empty()) {
    os << "{\n";
    std::size_t i = 0;
    for (const auto& item : v.items()) {
      os << pad << dump(ordered_json(item.key())) << ": ";
      write_pretty(os, item.value(), indent + 2);
      os << (++i < v.size() ? ",\n" : "\n");
    }
    os << std::string(static_cast<std::size_t>(indent), ' ') << '}';
  } else if (v.is_array() && !v.empty() && !flat_array) {
    os << "[\n";
    for (std::size_t i = 0; i < v.size(); ++i) {
      os << pad;
      write_pretty(os, v[i], indent + 2);
      os << (i + 1 < v.size() ? ",\n" : "\n");
    }
    os << std::string(static_cast<std::size_t>(indent), ' ') << ']';
  } else if (v.is_array() && !v.empty()) {
    os << '[';
    for (std::size_t i = 0; i < v.size(); ++i) os << (i ? ", " : "") << dump(v[i]);
    os << ']';
  } else {
    os << dump(v);
  }
}

std::string reason() { return std::strerror(errno); }

// A stream buffer that accepts and drops everything.
struct NullBuffer : std::streambuf {
  int overflow(int c) override { return traits_type::not_eof(c); }
  std::streamsize xsputn(const char*, std::streamsize n) override { return n; }
};

bool read_all(std::istream& in, std::string& text) {
  std::ostringstream s;
  s << in.rdbuf();
  text = s.str();
  return !in.bad();
}

}  // namespace

int run_simulate(std::span<const std::string_view> args, Streams io) {
  Options o;
  OptionParser parser("simulate", args, io.err);
  constexpr std::string_view with_value[] = {"--csv", "--summary", "--plot"};
  constexpr std::string_view flags[] = {"-h", "--help", "--recompute"};
  std::vector<std::string> seen;
  bool csv_given = false;
  const bool parsed = parser.parse(with_value, flags, [&](std::string_view name, std::string_view value) {
    if (name == "-h" || name == "--help") {
      o.help = true;
      return true;
    }
    for (const auto& s : seen)
      if (s == name) return parser.fail(std::string(name) + " given twice");
    seen.emplace_back(name);
    if (name == "--recompute") {
      o.recompute = true;
      return true;
    }
    if (value.empty()) return parser.fail(std::string(name) + " needs a non-empty file name");
    if (name == "--csv") {
      o.csv = value;
      csv_given = true;
    }
    else if (name == "--summary") o.summary = std::string(value);
    else o.plot = std::string(value);
    return true;
  });
  if (!parsed) return kExitUsage;
  if (o.help) {
    io.out << simulate_help();
    return kExitOk;
  }
  if (parser.positional().size() != 1) {
    parser.fail(parser.positional().empty()
                    ? std::string("missing the scenario file")
                    : "expected one scenario file, got " +
                          std::to_string(parser.positional().size()));
    return kExitUsage;
  }
  o.scenario = parser.positional()[0];
  // with a plot and no --csv, no CSV (the plot is what was asked for); "" = none
  if (o.plot && !csv_given) o.csv = "";
  if (!o.summary) o.summary = o.csv == "-" ? "" : "-";  // "": standard error
  if (o.csv == "-" && *o.summary == "-") {
    parser.fail("--csv and --summary cannot both be standard output ('-')");
    return kExitUsage;
  }
  if (o.plot && *o.plot == "-") {
    parser.fail("--plot needs a file name, not '-'");
    return kExitUsage;
  }

  // the scenario
  std::string text;
  std::string file_name = o.scenario == "-" ? "standard input" : o.scenario;
  if (o.scenario == "-") {
    if (!read_all(io.in, text)) {
      io.err << "otg simulate: cannot read standard input\n";
      return kExitUsage;
    }
  } else {
    std::error_code ec;
    if (std::filesystem::is_directory(o.scenario, ec)) {
      io.err << "otg simulate: cannot read '" << o.scenario << "': it is a directory\n";
      return kExitUsage;
    }
    std::ifstream f(o.scenario, std::ios::binary);
    if (!f || !read_all(f, text)) {
      io.err << "otg simulate: cannot open '" << o.scenario << "': " << reason() << "\n";
      return kExitUsage;
    }
  }
  const std::string default_name =
      o.scenario == "-" ? "scenario" : std::filesystem::path(o.scenario).stem().string();
  std::string error;
  const auto scenario = parse_scenario(text, default_name, error);
  if (!scenario) {
    io.err << "otg simulate: " << file_name << ": " << error << "\n";
    return kExitUsage;
  }

  // the outputs
  if (o.plot) {  // fail before the run, not after it
    std::ofstream probe(*o.plot, std::ios::binary | std::ios::trunc);
    if (!probe) {
      io.err << "otg simulate: cannot open '" << *o.plot << "' for writing: " << reason() << "\n";
      return kExitUsage;
    }
  }

  std::ofstream csv_file, summary_file;
  NullBuffer discard;
  std::ostream no_csv(&discard);  // --plot without --csv: the rows are not written anywhere
  std::ostream* csv = o.csv.empty() ? &no_csv : &io.out;
  if (!o.csv.empty() && o.csv != "-") {
    csv_file.open(o.csv, std::ios::binary | std::ios::trunc);
    if (!csv_file) {
      io.err << "otg simulate: cannot open '" << o.csv << "' for writing: " << reason() << "\n";
      return kExitUsage;
    }
    csv = &csv_file;
  }
  std::ostream* summary = o.summary->empty() ? &io.err : &io.out;
  if (!o.summary->empty() && *o.summary != "-") {
    summary_file.open(*o.summary, std::ios::binary | std::ios::trunc);
    if (!summary_file) {
      io.err << "otg simulate: cannot open '" << *o.summary << "' for writing: " << reason()
             << "\n";
      return kExitUsage;
    }
    summary = &summary_file;
  }

  const Run run = simulate(*scenario, *csv, o.plot.has_value(),
                           o.recompute ? otg::Replanning::every_cycle : otg::Replanning::on_change);
  csv->flush();
  write_pretty(*summary, summary_of(*scenario, file_name, run));
  *summary << '\n';
  summary->flush();
  if (!*csv || !*summary) {
    io.err << "otg simulate: cannot write the output\n";
    return kExitUsage;
  }
  if (o.plot && !otg::svg::write_svg(*o.plot, figure_of(*scenario, run))) {
    io.err << "otg simulate: cannot write the plot '" << *o.plot << "': " << reason() << "\n";
    return kExitUsage;
  }
  switch (run.end) {
    case End::completed: return kExitOk;
    case End::duration_limit:
      io.err << "otg simulate: " << file_name << ": duration_limit = "
             << format_number(scenario->duration_limit)
             << " s reached before the last target (see the summary)\n";
      return kExitLineErrors;
    case End::error:
      io.err << "otg simulate: " << file_name << ": cycle " << run.error->cycle << " (t = "
             << format_number(run.error->time) << " s): " << run.error->error.message << " ("
             << line_error_code_name(run.error->error.code) << ")\n";
      return kExitLineErrors;
  }
  return kExitLineErrors;
}

}  // namespace otg::cli
