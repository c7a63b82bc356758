// The independent Type IV reference results of ../shared/reference (Ruckig 0.17.3; columns and
// how the inputs were drawn: ../shared/reference/README.md), read for the tests of the oracle
// (tests/verify), the library (tests/runtime) and the CLI (tests/cli). Header-only, standard
// library only. The test targets define OTG_TYPE4_REFERENCE_DIR (the folder of the files).
#pragma once

#include <cmath>
#include <cstddef>
#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <map>
#include <sstream>
#include <string>
#include <utility>
#include <vector>

namespace otg::test {

inline constexpr const char* kReferenceK1 = "ruckig-0.17.3-type4-k1.csv";
inline constexpr const char* kReferenceK6 = "ruckig-0.17.3-type4-k6.csv";

struct Csv {
  std::vector<std::string> names;
  std::map<std::string, std::size_t> col;
  std::vector<std::vector<double>> rows;

  double at(std::size_t r, const std::string& name) const { return rows[r][col.at(name)]; }
  // Column `quantity_k` (e.g. "tmin", 2 -> "tmin_2") of row r.
  double dof(std::size_t r, const std::string& quantity, std::size_t k) const {
    return at(r, quantity + "_" + std::to_string(k));
  }
  // The number of DOFs K (columns p0_0 .. p0_{K-1}).
  std::size_t dofs() const {
    std::size_t k = 0;
    while (col.count("p0_" + std::to_string(k)) != 0) ++k;
    return k;
  }
};

// A clone of the project alone has no ../shared beside it: the tests that read these files are
// skipped then, with this message (empty when the file is there). OTG_REQUIRE_REFERENCE=1 in the
// environment makes a missing file a failure instead (the message is empty then too, and reading
// fails with its own message).
inline std::string reference_skip_reason(const std::string& path) {
  if (std::ifstream(path)) return "";
  if (const char* r = std::getenv("OTG_REQUIRE_REFERENCE"); r != nullptr && std::string(r) == "1") return "";
  return path + " is not there (the reference results of ../shared/reference, beside the clone); "
         "skipped. Set OTG_REQUIRE_REFERENCE=1 to make this a failure.";
}

// Reads the whole file; an empty `rows` with a message in `error` when it cannot.
inline Csv read_csv(const std::string& path, std::string& error) {
  Csv c;
  std::ifstream f(path);
  if (!f) { error = "cannot open reference file " + path + " (shared/ must lie beside the clone)"; return c; }
  std::string line;
  if (!std::getline(f, line)) { error = "empty reference file " + path; return c; }
  {
    std::stringstream ss(line);
    std::string x;
    while (std::getline(ss, x, ',')) { c.col[x] = c.names.size(); c.names.push_back(x); }
  }
  while (std::getline(f, line)) {
    if (line.empty()) continue;
    std::vector<double> v;
    std::stringstream ss(line);
    std::string x;
    while (std::getline(ss, x, ',')) v.push_back(std::strtod(x.c_str(), nullptr));  // "nan" -> NaN
    if (v.size() != c.names.size()) { error = "malformed row in " + path + ": " + line; c.rows.clear(); return c; }
    c.rows.push_back(std::move(v));
  }
  if (c.rows.empty()) error = "no rows in " + path;
  return c;
}

// Row r's problem as an `otg solve` input line (numbers in %.17g: read back exactly).
inline std::string solve_line(const Csv& c, std::size_t r) {
  const std::size_t K = c.dofs();
  const std::pair<const char*, const char*> keys[] = {
      {"current_position", "p0"}, {"current_velocity", "v0"}, {"current_acceleration", "a0"},
      {"target_position", "pf"},  {"target_velocity", "vf"},  {"max_velocity", "vmax"},
      {"max_acceleration", "amax"}, {"max_jerk", "jmax"}};
  std::string s = "{";
  for (const auto& [key, quantity] : keys) {
    if (s.size() > 1) s += ",";
    s += '"';
    s += key;
    s += "\":[";
    for (std::size_t k = 0; k < K; ++k) {
      char buf[32];
      std::snprintf(buf, sizeof buf, "%.17g", c.dof(r, quantity, k));
      if (k) s += ',';
      s += buf;
    }
    s += "]";
  }
  return s + "}";
}

// The project's stated tolerance of a time against the reference: 1e-6 s + 1e-6 t.
inline double reference_tolerance(double t) { return 1e-6 + 1e-6 * std::fabs(t); }

// The largest difference of a set of comparisons, where it occurred, and every comparison above
// 1e-9 s (issue 3: each must be explained).
struct DiffStats {
  double max_diff = 0;
  std::string max_where;
  int compared = 0;
  std::vector<std::string> above_1e9;

  // Records |ref - got|; returns it.
  double add(const std::string& where, double ref, double got) {
    const double d = std::fabs(ref - got);
    ++compared;
    if (std::isnan(d) || d > max_diff) { max_diff = d; max_where = where; }
    if (!(d <= 1e-9)) {
      char buf[96];
      std::snprintf(buf, sizeof buf, ": reference %.17g, got %.17g", ref, got);
      above_1e9.push_back(where + buf);
    }
    return d;
  }
};

}  // namespace otg::test
