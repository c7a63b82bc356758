#include <filesystem>
#include <fstream>
#include <sstream>
#include <system_error>
#include <utility>

#include <otg/svg_plot.hpp>

#include "report.hpp"

namespace otg::reports {

namespace {

std::string esc(const std::string& s) { return svg::detail::escape(s); }

std::string num(const nlohmann::json& j) { return j.is_number_unsigned() ? std::to_string(j.get<std::uint64_t>()) : j.dump(); }

constexpr const char* kStyle = R"(
body { font-family: sans-serif; margin: 2em; color: #222; }
table { border-collapse: collapse; margin: 0.5em 0 1.5em; }
th, td { border: 1px solid #ccc; padding: 0.25em 0.6em; text-align: left; }
td.n { text-align: right; font-variant-numeric: tabular-nums; }
.ok { color: #0a0; font-weight: bold; } .bad { color: #c00; font-weight: bold; }
code, pre { background: #f4f4f4; padding: 0.1em 0.3em; }
pre { padding: 0.5em; overflow-x: auto; white-space: pre-wrap; }
img.tree { max-width: 100%; border: 1px solid #ddd; }
)";

}  // namespace

bool write_report(const nlohmann::json& merged, const std::filesystem::path& source_root,
                  const std::filesystem::path& out_dir, std::string& error) {
  // the output folder first: a write error names the output, not the input
  std::error_code ec;
  std::filesystem::create_directories(out_dir, ec);
  if (ec || !std::filesystem::is_directory(out_dir)) {
    error = "cannot create the folder " + out_dir.string() + (ec ? ": " + ec.message() : ": not a folder");
    return false;
  }
  try {
    const std::string family = merged.at("family").get<std::string>();
    std::uint64_t failures = 0, unhit = 0, violations = 0;
    for (const auto& c : merged.at("checks")) failures += c.at("failed").get<std::uint64_t>();
    failures += merged.value("steering_failures", std::uint64_t{0});
    for (const auto& t : merged.at("trees")) {
      violations += t.at("domain_violations").get<std::uint64_t>();
      for (const auto& e : t.at("edges")) unhit += e.at("hits").get<std::uint64_t>() == 0;
    }
    const bool pass = failures == 0 && unhit == 0 && violations == 0;

    std::ostringstream h;
    h << "<!DOCTYPE html>\n<html lang=\"en\"><head><meta charset=\"utf-8\">"
      << "<title>otg verification: " << esc(family) << "</title><style>" << kStyle
      << "</style></head><body>\n";
    h << "<h1>otg verification report: " << esc(family) << "</h1>\n";
    h << "<p>Status: <span class=\"" << (pass ? "ok\">PASS" : "bad\">FAIL") << "</span> — "
      << failures << " failed cases, " << unhit << " edges never hit, " << violations
      << " leaf-domain violations. Seed " << num(merged.at("seed")) << ", "
      << num(merged.at("samples_per_check")) << " cases per check, shards "
      << esc(merged.at("shard").dump()) << ".</p>\n";

    h << "<h2>Checks</h2>\n<table><tr><th>check</th><th>what it shows</th><th>cases</th>"
         "<th>failed</th><th>discarded</th></tr>\n";
    for (const auto& c : merged.at("checks"))
      h << "<tr><td><code>" << esc(c.at("name")) << "</code></td><td>" << esc(c.at("doc"))
        << "</td><td class=\"n\">" << num(c.at("cases")) << "</td><td class=\"n "
        << (c.at("failed").get<std::uint64_t>() ? "bad" : "ok") << "\">" << num(c.at("failed"))
        << "</td><td class=\"n\">" << num(c.at("discarded")) << "</td></tr>\n";
    h << "</table>\n";
    for (const auto& c : merged.at("checks"))
      if (c.contains("decisions_differ"))
        h << "<p>Precision: the double and the cpp_bin_float_50 path took different decisions in "
          << num(c.at("decisions_differ")) << " of " << num(c.at("cases"))
          << " cases (double roundings on a decision boundary); with the same decisions the "
             "largest time difference was "
          << c.at("max_time_difference").get<double>() << " s"
          << (c.contains("max_time_difference_over_tolerance")
                  ? " (at most " + std::to_string(c.at("max_time_difference_over_tolerance").get<double>()) +
                        " of its tolerance 1e-9 (1 + t))"
                  : std::string())
          << ".</p>\n";

    for (const auto& c : merged.at("checks")) {
      if (c.contains("failed_by_kind")) {
        h << "<p><code>" << esc(c.at("name")) << "</code> failures by kind:";
        for (const auto& [kind, n] : c.at("failed_by_kind").items()) h << " " << esc(kind) << " " << num(n) << ";";
        h << "</p>\n";
      }
      if (c.contains("oracle"))
        h << "<p>Oracle of <code>" << esc(c.at("name")) << "</code>: " << num(c.at("oracle").at("cpp_bin_float_50"))
          << " cases also solved in cpp_bin_float_50, " << num(c.at("oracle").at("nearby_targets"))
          << " compared with nearby targets, " << num(c.at("oracle").at("even_readings"))
          << " by a reading of an even boundary list, " << num(c.at("oracle").at("inconclusive"))
          << " inconclusive (discarded).</p>\n";
    }
    if (merged.contains("quality")) {
      const auto& q = merged.at("quality");
      h << "<h2>Tree quality</h2>\n<p>" << q.at("mean_solves_per_step1").get<double>()
        << " profile solves per Step 1 call (" << num(q.at("step1_calls")) << " calls); the enumerating "
        << "oracle solves " << num(q.at("oracle_families_per_step1")) << " families per call. Mean time per call: "
        << q.at("mean_step1_microseconds").get<double>() << " µs (trees), "
        << q.at("mean_oracle_microseconds").get<double>() << " µs (oracle, long double).</p>\n"
        << "<table><tr><th>tree</th><th>nodes</th><th>decisions</th><th>leaves</th><th>edges</th>"
           "<th>candidates per call</th><th>leaves with several candidates (hits)</th></tr>\n";
      for (const auto& t : q.at("trees")) {
        h << "<tr><td>" << esc(t.at("tree")) << "</td><td class=\"n\">" << num(t.at("nodes"))
          << "</td><td class=\"n\">" << num(t.at("decisions")) << "</td><td class=\"n\">" << num(t.at("leaves"))
          << "</td><td class=\"n\">" << num(t.at("edges")) << "</td><td class=\"n\">"
          << t.at("mean_candidates_per_call").get<double>() << "</td><td>";
        for (const auto& l : t.at("multi_candidate_leaves"))
          h << esc(l.at("node")) << " (" << l.at("profiles").size() << ": " << num(l.at("hits")) << ") ";
        h << "</td></tr>\n";
      }
      h << "</table>\n";
    }
    for (const auto& x : merged.value("skipped_checks", nlohmann::json::array()))
      h << "<p>Skipped check <code>" << esc(x.at("check")) << "</code>: " << esc(x.at("reason")) << "</p>\n";

    if (merged.contains("steering") && !merged.at("steering").empty()) {
      h << "<h2>Steered coverage</h2>\n<p>Edges the budget left unhit, steered for (a case "
           "reaching the edge's source node perturbed until the edge is taken; that case is "
           "checked and counted):</p>\n<table><tr><th>tree</th><th>edge</th><th>hit</th>"
           "<th>cases</th><th>check</th></tr>\n";
      for (const auto& st : merged.at("steering"))
        h << "<tr><td>" << esc(st.at("tree")) << "</td><td>" << esc(st.at("edge")) << "</td><td class=\""
          << (st.at("hit").get<bool>() ? "ok\">yes" : "bad\">no") << "</td><td class=\"n\">"
          << num(st.at("attempts")) << "</td><td>"
          << (st.at("failure").get<std::string>().empty() ? std::string("passed")
                                                          : esc(st.at("failure").get<std::string>()))
          << "</td></tr>\n";
      h << "</table>\n";
    }
    h << "<h2>Failures</h2>\n";
    if (failures == 0) h << "<p>None.</p>\n";
    for (const auto& c : merged.at("checks"))
      for (const auto& f : c.at("failures"))
        h << "<h3><code>" << esc(c.at("name")) << "</code></h3><p>" << esc(f.at("message"))
          << "</p><p>Replay:</p><pre>" << esc(f.value("replay", "")) << "</pre>\n";

    h << "<h2>Trees</h2>\n";
    for (const auto& t : merged.at("trees")) {
      const std::string name = t.at("tree").get<std::string>();
      const std::string source = t.at("source").get<std::string>();
      const std::string svg_rel = "trees/" + family + "/" + name + ".svg";
      std::string plot_error;
      const bool drawn = plot_tree(source_root / source, &merged, source_root, out_dir / svg_rel,
                                   plot_error);
      std::uint64_t tree_unhit = 0;
      for (const auto& e : t.at("edges")) tree_unhit += e.at("hits").get<std::uint64_t>() == 0;
      h << "<h3>Tree " << esc(name) << " <small>(<code>" << esc(source) << "</code>, sha256 "
        << esc(t.at("sha256").get<std::string>().substr(0, 12)) << "…)</small></h3>\n";
      h << "<p>" << t.at("edges").size() << " edges, <span class=\""
        << (tree_unhit ? "bad" : "ok") << "\">" << tree_unhit << " never hit</span>; "
        << num(t.at("domain_checks")) << " leaf-domain checks, <span class=\""
        << (t.at("domain_violations").get<std::uint64_t>() ? "bad" : "ok") << "\">"
        << num(t.at("domain_violations")) << " violations</span>.</p>\n";
      if (drawn)
        h << "<p><img class=\"tree\" src=\"" << esc(svg_rel) << "\" alt=\"tree " << esc(name)
          << " with edge hit counts\"></p>\n";
      else
        h << "<p class=\"bad\">Drawing failed: " << esc(plot_error) << "</p>\n";
      h << "<table><tr><th>edge</th><th>branch</th><th>hits</th></tr>\n";
      for (const auto& e : t.at("edges")) {
        const bool zero = e.at("hits").get<std::uint64_t>() == 0;
        h << "<tr><td>" << esc(e.at("from")) << " → " << esc(e.at("to")) << "</td><td>"
          << esc(e.at("branch")) << "</td><td class=\"n" << (zero ? " bad" : "") << "\">"
          << num(e.at("hits")) << "</td></tr>\n";
      }
      h << "</table>\n<table><tr><th>leaf</th><th>profiles</th><th>hits</th></tr>\n";
      for (const auto& l : t.at("leaves"))
        h << "<tr><td>" << esc(l.at("node")) << "</td><td>" << esc(l.at("profiles"))
          << "</td><td class=\"n\">" << num(l.at("hits")) << "</td></tr>\n";
      h << "</table>\n";
      for (const auto& x : t.at("domain_violation_examples"))
        h << "<p class=\"bad\">domain violated: " << esc(x.get<std::string>()) << "</p>\n";
    }
    h << "<p><a href=\"result.json\">result.json</a> (format <code>"
      << esc(merged.at("format").get<std::string>()) << "</code>)</p>\n</body></html>\n";

    for (const auto& [name, text] : {std::pair{std::string("index.html"), h.str()},
                                     std::pair{std::string("result.json"), merged.dump(2) + "\n"}}) {
      std::ofstream f(out_dir / name, std::ios::binary | std::ios::trunc);
      f << text;
      f.close();
      if (!f) {
        error = "cannot write " + (out_dir / name).string();
        return false;
      }
    }
  } catch (const std::filesystem::filesystem_error& e) {
    error = std::string("cannot write the report: ") + e.what();
    return false;
  } catch (const std::exception& e) {
    error = std::string("malformed result document: ") + e.what();
    return false;
  }
  return true;
}

}  // namespace otg::reports
