// otg verify, otg report and otg plot-tree, through the built binary.
#include <filesystem>
#include <fstream>
#include <sstream>
#include <utility>

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include "otg_process.hpp"

namespace {

using otg::cli::test::run_otg;
using otg::cli::test::write_temp_file;
using otg::cli::test::temp_path;

nlohmann::json read_json(const std::filesystem::path& p) {
  std::ifstream in(p);
  return nlohmann::json::parse(in);
}

std::string read_text(const std::filesystem::path& p) {
  std::ifstream in(p);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

TEST(CliVerify, ShortRunPassesAndReportsEveryCheckAndTree) {
  const auto out = temp_path("verify-short.json");
  // 20000 cases: enough to hit the rarest edge (1C.010, about 3 in 10^4 cases) with this seed
  const auto r = run_otg({"verify", "--samples", "20000", "--seed", "5", "--quiet", "--output", out.string()});
  ASSERT_EQ(r.status, 0) << r.err;
  const auto doc = read_json(out);
  EXPECT_EQ(doc.at("format"), "otg-verify-result/1");
  ASSERT_EQ(doc.at("checks").size(), 5u);
  for (const auto& c : doc.at("checks")) {
    EXPECT_EQ(c.at("failed"), 0) << c.at("name");
    EXPECT_GT(c.at("cases").get<int>(), 1000) << c.at("name");
  }
  ASSERT_EQ(doc.at("trees").size(), 4u);
  for (const auto& t : doc.at("trees"))
    for (const auto& e : t.at("edges")) EXPECT_GT(e.at("hits").get<int>(), 0) << t.at("tree") << " " << e.dump();
}

TEST(CliVerify, ShardsMergeIntoTheUnshardedRun) {
  const auto full = temp_path("full.json"), s0 = temp_path("s0.json"), s1 = temp_path("s1.json"),
             s2 = temp_path("s2.json"), merged = temp_path("merged.json");
  ASSERT_LE(run_otg({"verify", "--samples", "900", "--quiet", "--output", full.string()}).status, 1);
  // shards may miss edges on their own (exit 0 is only about failures then)
  EXPECT_EQ(run_otg({"verify", "--samples", "900", "--shard", "0/3", "--quiet", "--output", s0.string()}).status, 0);
  EXPECT_EQ(run_otg({"verify", "--samples", "900", "--shard", "1/3", "--quiet", "--output", s1.string()}).status, 0);
  EXPECT_EQ(run_otg({"verify", "--samples", "900", "--shard", "2/3", "--quiet", "--output", s2.string()}).status, 0);
  const auto r = run_otg({"report", "merge", s0.string(), s1.string(), s2.string(), "--output", merged.string()});
  ASSERT_EQ(r.status, 0) << r.err;
  const auto a = read_json(full), b = read_json(merged);
  for (std::size_t i = 0; i < a.at("checks").size(); ++i) {
    EXPECT_EQ(a["checks"][i]["cases"], b["checks"][i]["cases"]);
    EXPECT_EQ(a["checks"][i]["discarded"], b["checks"][i]["discarded"]);
  }
  for (std::size_t i = 0; i < a.at("trees").size(); ++i) EXPECT_EQ(a["trees"][i]["edges"], b["trees"][i]["edges"]);
}

// A check that failed in one shard only: the other has no failures by kind for it, and merging
// them aborted ("cannot use value() with null"). The merged counts are the failing shard's.
TEST(CliReport, MergesFailuresByKindPresentInOneShardOnly) {
  const auto s0 = temp_path("k0.json"), s1 = temp_path("k1.json"), merged = temp_path("k.json");
  ASSERT_LE(run_otg({"verify", "--family", "type4", "--samples", "40", "--shard", "0/2", "--quiet", "--output", s0.string()}).status, 1);
  ASSERT_LE(run_otg({"verify", "--family", "type4", "--samples", "40", "--shard", "1/2", "--quiet", "--output", s1.string()}).status, 1);
  auto a = read_json(s0), b = read_json(s1);
  for (auto& c : a["checks"]) c.erase("failed_by_kind");
  for (auto& c : b["checks"]) c["failed_by_kind"] = {{"wrong", 2}};
  const auto fa = write_temp_file("k0m.json", a.dump()), fb = write_temp_file("k1m.json", b.dump());
  const auto r = run_otg({"report", "merge", fa.string(), fb.string(), "--output", merged.string()});
  ASSERT_EQ(r.status, 0) << r.err;
  for (const auto& c : read_json(merged).at("checks"))
    EXPECT_EQ(c.at("failed_by_kind").value("wrong", 0), 2) << c.at("name");
}

TEST(CliVerify, UsageErrors) {
  EXPECT_EQ(run_otg({"verify", "--samples", "0"}).status, 2);
  EXPECT_EQ(run_otg({"verify", "--shard", "3/3"}).status, 2);
  EXPECT_EQ(run_otg({"verify", "--family", "type9"}).status, 2);
  EXPECT_EQ(run_otg({"verify", "--bogus"}).status, 2);
  const auto bad = run_otg({"verify", "--domain", "everything"});
  EXPECT_EQ(bad.status, 2);
  EXPECT_NE(bad.err.find("--domain needs hard or whole"), std::string::npos) << bad.err;
  const auto h = run_otg({"verify", "--help"});
  EXPECT_EQ(h.status, 0);
  EXPECT_NE(h.out.find("--shard I/N"), std::string::npos);
  EXPECT_NE(h.out.find("--domain D"), std::string::npos);
}

// --domain whole draws the whole documented domain (README "Whole-domain record (issue 21)"); the
// document says which inputs were drawn, and no check fails (a short run: edges may stay unhit,
// which the exit status counts).
TEST(CliVerify, WholeDomainRunIsRecorded) {
  for (const char* family : {"type2", "type4"}) {
    const auto res = temp_path(std::string("whole-") + family + ".json");
    const auto r = run_otg({"verify", "--family", family, "--domain", "whole", "--samples", "3000", "--seed", "3",
                            "--quiet", "--output", res.string()});
    EXPECT_TRUE(r.status == 0 || r.status == 1) << family << ": " << r.err;
    const nlohmann::json doc = read_json(res);
    EXPECT_EQ(doc.at("domain"), "whole") << family;
    EXPECT_FALSE(doc.at("checks").empty()) << family;
    for (const auto& c : doc.at("checks")) {
      EXPECT_GT(c.at("cases").get<int>(), 0) << family << " " << c.at("name");
      EXPECT_EQ(c.at("failed"), 0) << family << " " << c.at("name") << " " << c.dump().substr(0, 2000);
    }
  }
  const auto res = temp_path("hard.json");
  ASSERT_EQ(run_otg({"verify", "--samples", "100", "--quiet", "--output", res.string()}).status, 0);
  EXPECT_EQ(read_json(res).at("domain"), "hard");
}

TEST(CliReport, HtmlWithEveryTreeDrawn) {
  const auto res = temp_path("for-report.json"), dir = temp_path("report");
  ASSERT_EQ(run_otg({"verify", "--samples", "20000", "--quiet", "--output", res.string()}).status, 0);
  const auto r = run_otg({"report", "html", res.string(), "--output", dir.string(), "--source-root", OTG_SOURCE_DIR});
  ASSERT_EQ(r.status, 0) << r.err;
  const std::string html = read_text(dir / "index.html");
  EXPECT_NE(html.find("PASS"), std::string::npos);
  for (const char* t : {"1A", "1B", "1C", "2"}) {
    const auto svg = dir / "trees" / "type2" / (std::string(t) + ".svg");
    ASSERT_TRUE(std::filesystem::exists(svg)) << svg;
    EXPECT_NE(read_text(svg).find("<svg"), std::string::npos);
    EXPECT_NE(html.find("trees/type2/" + std::string(t) + ".svg"), std::string::npos);
  }
  EXPECT_EQ(run_otg({"report", "html", res.string()}).status, 2);  // --output missing
}

TEST(CliPlotTree, CoverageColoursAndStaleCoverageIsRefused) {
  const auto res = temp_path("for-plot.json"), svg = temp_path("1a.svg");
  const std::string tree = std::string(OTG_SOURCE_DIR) + "/trees/type2/1A.json";
  // 500 cases may leave rare edges unhit (exit status 1); the drawing shows them red
  ASSERT_LE(run_otg({"verify", "--samples", "500", "--quiet", "--output", res.string()}).status, 1);
  auto r = run_otg({"plot-tree", tree, "--coverage", res.string(), "--output", svg.string(), "--source-root", OTG_SOURCE_DIR});
  ASSERT_EQ(r.status, 0) << r.err;
  EXPECT_NE(read_text(svg).find("hits"), std::string::npos);
  // a coverage document made from another version of the tree is refused, naming the tree
  auto doc = read_json(res);
  for (auto& t : doc["trees"]) t["sha256"] = "0000";
  const auto stale = temp_path("stale.json");
  std::ofstream(stale) << doc.dump();
  r = run_otg({"plot-tree", tree, "--coverage", stale.string(), "--output", svg.string(), "--source-root", OTG_SOURCE_DIR});
  EXPECT_EQ(r.status, 1);
  EXPECT_NE(r.err.find("1A.json"), std::string::npos) << r.err;
  EXPECT_EQ(run_otg({"plot-tree", "no-such-tree.json", "--output", svg.string()}).status, 2);
}

// Bad paths and bad inputs end with a message naming them and an exit status, never an abort
// (each of these aborted with an uncaught exception, lost the write error or blamed the input).
TEST(CliReport, BadPathsAndInputsNeverAbort) {
  const auto res = temp_path("small.json");
  ASSERT_LE(run_otg({"verify", "--samples", "50", "--quiet", "--output", res.string()}).status, 1);
  const auto folder = temp_path("a-folder");
  std::filesystem::create_directories(folder);
  for (const char* cmd : {"merge", "html"}) {
    const auto r = run_otg({"report", cmd, folder.string(), "--output", temp_path("out").string()});
    EXPECT_EQ(r.status, 2) << cmd << ": " << r.err;
    EXPECT_NE(r.err.find("is a folder"), std::string::npos) << r.err;
  }
  // valid JSON that is no result document, and no JSON at all: both input errors
  const auto empty = write_temp_file("empty.json", "{}"), garbage = write_temp_file("garbage.json", "not json");
  for (const auto& f : {empty, garbage}) {
    const auto r = run_otg({"report", "merge", f.string(), "--output", temp_path("m.json").string()});
    EXPECT_EQ(r.status, 2) << f << ": " << r.err;
    EXPECT_NE(r.err.find(f.string()), std::string::npos) << r.err;
  }
  // outputs that cannot be written: the output is named, not the input
  auto r = run_otg({"report", "html", res.string(), "--output", "/dev/full"});
  EXPECT_EQ(r.status, 1) << r.err;
  EXPECT_NE(r.err.find("cannot create the folder /dev/full"), std::string::npos) << r.err;
  EXPECT_EQ(r.err.find("malformed"), std::string::npos) << r.err;
  r = run_otg({"report", "merge", res.string(), "--output", "/dev/full"});
  EXPECT_EQ(r.status, 1) << r.err;
  EXPECT_NE(r.err.find("cannot write '/dev/full'"), std::string::npos) << r.err;
  r = run_otg({"plot-tree", std::string(OTG_SOURCE_DIR) + "/trees/type2/1A.json", "--output",
               (res / "x.svg").string()});
  EXPECT_EQ(r.status, 1) << r.err;
  EXPECT_NE(r.err.find("cannot create the folder"), std::string::npos) << r.err;
  r = run_otg({"verify", "--samples", "10", "--quiet", "--output", "/dev/full"});
  EXPECT_EQ(r.status, 2) << r.err;
  EXPECT_NE(r.err.find("cannot write '/dev/full'"), std::string::npos) << r.err;
  // --samples and --time together: refused, not one silently ignored
  r = run_otg({"verify", "--samples", "10", "--time", "5"});
  EXPECT_EQ(r.status, 2);
  EXPECT_NE(r.err.find("exclude each other"), std::string::npos) << r.err;
}

TEST(CliVerify, SteeringHitsTheEdgesATinyBudgetMisses) {
  const auto out = temp_path("steered.json");
  const auto r = run_otg({"verify", "--samples", "3", "--quiet", "--output", out.string()});
  ASSERT_EQ(r.status, 0) << r.err;  // every edge hit, by sampling or steering, and no failure
  const auto doc = read_json(out);
  ASSERT_FALSE(doc.at("steering").empty());  // 3 cases cannot reach every edge by themselves
  for (const auto& s : doc.at("steering")) {
    EXPECT_TRUE(s.at("hit").get<bool>()) << s.dump();
    EXPECT_EQ(s.at("failure"), "") << s.dump();
  }
  for (const auto& t : doc.at("trees"))
    for (const auto& e : t.at("edges")) EXPECT_GT(e.at("hits").get<int>(), 0) << t.at("tree") << " " << e.dump();
  EXPECT_NE(r.err.find("steering"), std::string::npos);
}

// `otg verify --family type4` (Step 1 trees 1A/1B/1C): a short run must pass every check and,
// with steering, hit every edge. 3000 cases per check (the precision check runs
// the trees in cpp_bin_float_50), plus the steering of the edges the sample left unhit. The
// edges that random draws reach only a few times in 10^6 cases (the three ramps, 1B.019 -> 1B.020
// and 1C.019 -> 1C.020 with the edges out of 1B.020 and 1C.020, and 1C.034 -> 1C.036) and the 2
// measure-zero edges (1C.022 -> 1C.025, 1C.023 -> 1C.026) are steered for with constructed
// problems (step1_ramp_problem, step1_threshold_problem: trees/type4/README.md "Known limits"),
// each hit within about a thousand of them (the run takes ~2.5 s).
TEST(CliVerifyType4, ShortRunPassesAndHitsEveryEdge) {
  const auto out = temp_path("verify-type4.json");
  const auto r = run_otg({"verify", "--family", "type4", "--samples", "3000", "--seed", "5", "--quiet",
                          "--output", out.string()});
  const auto doc = read_json(out);
  EXPECT_EQ(doc.at("family"), "type4");
  ASSERT_EQ(doc.at("checks").size(), 6u);
  EXPECT_EQ(doc["checks"][0]["name"], "step1_oracle");
  EXPECT_EQ(doc["checks"][1]["name"], "precision");
  EXPECT_EQ(doc["checks"][2]["name"], "step2_outside");
  EXPECT_EQ(doc["checks"][3]["name"], "step2_inside");
  EXPECT_EQ(doc["checks"][4]["name"], "boundary");
  EXPECT_EQ(doc["checks"][5]["name"], "sync");
  for (const auto& c : doc.at("checks")) {
    EXPECT_EQ(c.at("failed"), 0) << c.at("name") << ": " << c.value("failed_by_kind", nlohmann::json::object()).dump();
    for (const auto& f : c.at("failures")) ADD_FAILURE() << c.at("name") << ": " << f.at("message") << "\n  " << f.at("replay_check");
    // (step2_inside and boundary discard the cases without an interval, resp. a boundary)
    if (c.at("name") != "step2_inside" && c.at("name") != "boundary") {
      EXPECT_GT(c.at("cases").get<int>(), 2500) << c.at("name");
    }
  }
  for (const auto& s : doc.at("steering"))
    EXPECT_EQ(s.at("failure"), "") << s.dump();
  ASSERT_EQ(doc.at("trees").size(), 4u);
  for (const auto& t : doc.at("trees")) {
    EXPECT_EQ(t.at("domain_violations"), 0) << t.at("tree") << " " << t.at("domain_violation_examples").dump();
    for (const auto& e : t.at("edges")) EXPECT_GT(e.at("hits").get<int>(), 0) << t.at("tree") << " " << e.dump();
  }
  // the tree-quality figures
  const auto& q = doc.at("quality");
  EXPECT_EQ(q.at("oracle_families_per_step1"), 40);
  EXPECT_GT(q.at("step1_calls").get<int>(), 2500);
  EXPECT_GE(q.at("mean_solves_per_step1").get<double>(), 1.0);
  ASSERT_EQ(q.at("trees").size(), 4u);
  for (const auto& t : q.at("trees")) EXPECT_GT(t.at("nodes").get<int>(), 0);
  EXPECT_EQ(doc.at("skipped_checks").at(0).at("check"), "step1_profile");
  EXPECT_EQ(r.status, 0) << r.err;
}

// A short run's document carries every Type IV check and the Step 2 figures (whatever its exit
// status: so few cases leave edges unhit).
TEST(CliVerifyType4, ShortRunDocument) {
  const std::string out = temp_path("verify-type4-short.json");
  const auto r = run_otg({"verify", "--family", "type4", "--samples", "300", "--seed", "3", "--output", out});
  EXPECT_NE(r.err.find(" of its tolerance ("), std::string::npos) << r.err;
  const auto doc = read_json(out);
  ASSERT_EQ(doc.at("checks").size(), 6u);
  for (const char* k : {"profiles", "no_profile", "no_profile_at_a_boundary", "no_profile_within_motion_tolerance",
                        "found_by_retry", "oracle_disagrees"})
    EXPECT_TRUE(doc.at("step2").contains(k)) << k;
  EXPECT_GT(doc.at("step2").at("profiles").get<int>(), 0);
  EXPECT_EQ(doc.at("trees").size(), 4u);
  EXPECT_TRUE(doc["checks"][5].contains("t_sync_after_interval"));
  // the precision figures relative to their tolerance: the same decisions agree within it
  const auto& precision = doc["checks"][1];
  EXPECT_LE(precision.at("max_time_difference_over_tolerance").get<double>(), 1.0);
  EXPECT_TRUE(precision.contains("max_sensitive_difference_over_tolerance"));
  for (const auto& t : doc.at("trees"))
    if (t.at("tree") != "2") {
      EXPECT_EQ(t.at("not_evaluated"), 0) << t.at("tree");
    }
}

// Failures of the whole-domain Type IV run at seed 6 (2026-12-24) that pass since Step 2 holds its
// candidates to the motion's tolerance (a profile 1.6e9 m off returned at t = 0, an end off its
// target within eps_p), at() is compared with the forward evaluation to the motion's tolerances
// carried from the end (motions of 1e6 s), and the boundary segments scale with the motion (sides
// left 1e-5 of it apart), and since the verifier's position slack holds the DOF's unit of length,
// synchronize counts another DOF's time precision only up to the DOF's own, and the junction of
// two halves is solved in its offset from the start velocity, and a dip's velocities are held to
// vmax to their own rounding, and since the boundary check tries every target within the motion's
// tolerance in the exact reach: each replay applies and passes.
TEST(CliVerifyType4, FormerWholeDomainFailuresPass) {
  const std::pair<const char*, const char*> cases[] = {
      {"step2_outside", "{\"choice\":5,\"input\":{\"current_acceleration\":[-1.998525562921403e-08],\"current_position\":[19115.77895849521],\"current_velocity\":[-0.007316873337903015],\"max_acceleration\":[1.2236240377799592e-08],\"max_jerk\":[17040722.334091626],\"max_velocity\":[0.003281073808130771],\"target_position\":[19115.780670902357],\"target_velocity\":[-0.003281073808130771]},\"u\":0.86822}"},
      {"step2_outside", "{\"choice\":3,\"input\":{\"current_acceleration\":[-5.031770837714211e-08],\"current_position\":[562.1963219482757],\"current_velocity\":[0.13436557036586053],\"max_acceleration\":[1.945969369586351e-07],\"max_jerk\":[9279744.095807629],\"max_velocity\":[0.13436557036586053],\"target_position\":[682.9276573425393],\"target_velocity\":[0]},\"u\":0.592418}"},
      {"step2_outside", "{\"choice\":3,\"input\":{\"current_acceleration\":[5.605082672395559e-08],\"current_position\":[0],\"current_velocity\":[-0.15573139671063063],\"max_acceleration\":[5.6101697223219944e-08],\"max_jerk\":[71962128.42530249],\"max_velocity\":[0.17782794100389226],\"target_position\":[-120702.47197806444],\"target_velocity\":[0.1778279280168576]},\"u\":0.647501}"},
      // a dip profile whose velocity left vmax by 8e-10 of it, within the dip's acceleration
      // tolerance (amax + jmax t), which its velocity check used (dip.hpp)
      {"step2_outside", "{\"choice\":5,\"input\":{\"current_acceleration\":[0.00046046986425381806],\"current_position\":[0],\"current_velocity\":[0.26794644530938994],\"max_acceleration\":[0.0013461826842792355],\"max_jerk\":[1718.5730615896227],\"max_velocity\":[0.26794644538096507],\"target_position\":[0.21874638466681293],\"target_velocity\":[-0.26684518549044933]},\"u\":0.161126}"},
      {"step2_outside", "{\"choice\":0,\"input\":{\"current_acceleration\":[5.175916860853613e-07],\"current_position\":[0],\"current_velocity\":[7.3597658907546],\"max_acceleration\":[1.8096725547887912e-06],\"max_jerk\":[0.0001302950749387467],\"max_velocity\":[7.359765891782656],\"target_position\":[14965733.492360046],\"target_velocity\":[0]},\"u\":0.443867}"},
      {"step2_inside", "{\"choice\":5,\"input\":{\"current_acceleration\":[-2.6911578612442576e-05],\"current_position\":[3641765.690046626],\"current_velocity\":[1.0201480369658898e-05],\"max_acceleration\":[37505589.85027232],\"max_jerk\":[7.946502054299814e-06],\"max_velocity\":[5.286497120655025e-06],\"target_position\":[3641765.689910372],\"target_velocity\":[5.286497120655025e-06]},\"u\":0.998401}"},
      {"step2_inside", "{\"choice\":0,\"input\":{\"current_acceleration\":[-18.416665866735464],\"current_position\":[31201537.857633337],\"current_velocity\":[-0.004268365861027936],\"max_acceleration\":[24.529912553724458],\"max_jerk\":[484538.1758736253],\"max_velocity\":[0.19919571873380323],\"target_position\":[31201537.857633337],\"target_velocity\":[-0.004618362619317876]},\"u\":0.730725}"},
      {"step2_inside", "{\"choice\":5,\"input\":{\"current_acceleration\":[0.05099636072723267],\"current_position\":[6.559156602785205],\"current_velocity\":[-1.862171817654123e-07],\"max_acceleration\":[0.09955521165236872],\"max_jerk\":[4735436.311364922],\"max_velocity\":[2.7030619551613604e-07],\"target_position\":[6.559156602785205],\"target_velocity\":[-1.8594258945369854e-07]},\"u\":0.738685}"},
      // t_sync set by a DOF barely moving at a far coordinate (time precision 47 s, eps_p / |v|)
      // within that of another's t_begin: the other, retimed by 0.05 s from it, missed its target
      // by 1.7e-4 m; the setter's precision counts up to the DOF's own (otg::sync_within)
      {"sync", "{\"input\":{\"current_acceleration\":[-2.2360320221869574e-07,-5.133233336291836e-08],\"current_position\":[-255839.73702758277,-68971869.84772857],\"current_velocity\":[0.0033297469739252726,-4.235259253333877e-08],\"max_acceleration\":[2.3628709339197696e-06,1.0238209215149859e-06],\"max_jerk\":[6.341032805110191,55.883036987177924],\"max_velocity\":[0.0036715377678058552,4.2352592534265176e-08],\"target_position\":[-255839.7370275877,-68971869.84772937],\"target_velocity\":[0.00332974697392133,9.97996490477425e-09]}}"},
      {"sync", "{\"input\":{\"current_acceleration\":[0,-4.2725564923349365e-07],\"current_position\":[263.02679918953817,-37122054.15767886],\"current_velocity\":[4.089006891279236e-07,3.1285057644892627e-07],\"max_acceleration\":[7.4177467165859865e-06,4.583191459913493e-07],\"max_jerk\":[4.862549103570586,53.69328805683115],\"max_velocity\":[2.0912213301552866e-06,1.1909787152640146e-07],\"target_position\":[263.0267994791045,-37122054.15767877],\"target_velocity\":[2.0912213301552866e-06,1.1909787152640146e-07]}}"},
      // a segment of 2.9e-15 s at t = 2.7e6 s evaluated to its end in absolute times, an ulp of
      // t (4.7e-10 s) beyond it: 3.5e-12 m/s above vmax at jmax = 3.3e7 (limit_violation)
      {"sync", "{\"input\":{\"current_acceleration\":[-0.01876282166250553,0.024437625636097957,4.3964406962211124e-08],\"current_position\":[0,0,-0.43181328545807585],\"current_velocity\":[0.2785699268345021,0.30659490809501416,0.26868350186125894],\"max_acceleration\":[0.026156763158672852,0.025004374795206098,9.615591391936295e-08],\"max_jerk\":[0.44000336718916244,2922859.9065052415,32948830.183787927],\"max_velocity\":[0.3275759430696005,0.660036571918517,0.014547889712157099],\"target_position\":[-2.5452114479703,-6.831761083541556,375706.77882767294],\"target_velocity\":[0.06883811898041815,-0.6600365649518026,0.01454788971213859]}}"},
      // a DOF braked from 487 amax to a target 2.8e-13 m away, solved at t_sync = 3920 s: the
      // cruise family's end within eps_p of the target taken for its crossing missed the
      // motion's tolerance (1.6 times); the crossing proper is solved (Step 2's snap_tol)
      {"sync", "{\"input\":{\"current_acceleration\":[0.01434451932778286,-1.1235516256546454e-06,1.1346927019237966e-06,-0.0007476662508041107,1.1917256492301707],\"current_position\":[0,0,1.9990884040862075e-06,1.0285845579288189e-08,0],\"current_velocity\":[0,2.0902200148668293e-07,-8.269927073981643e-05,-2.9678521677753427,450.75938208354916],\"max_acceleration\":[2.945994963273307e-05,1.7007481217014348e-06,2.9379743509429874e-06,0.0007569862657075014,7.3316208902721085],\"max_jerk\":[25334.480311743027,233.6382797917354,0.08206840632484512,63.254000838478916,97947.19427025664],\"max_velocity\":[1464.7921369717972,2.0902200052278757e-07,0.00036753271265450925,5.15513449140075,2992.374877742035],\"target_position\":[2.814321091331931e-13,-8.709901981391513e-18,1.969708114951376e-06,-5817.903834586659,120799.11775851127],\"target_velocity\":[0,1.3899963034765467e-09,0.0002714728927442761,0,1405.1653798398602]}}"},
      // velocities far larger than their changes: t_min early by up to 5.7e-9 of itself, and no
      // profile within the motion's tolerance at it (`imprecise`; pair.hpp, pair_at_w)
      {"sync", "{\"input\":{\"current_acceleration\":[-0.024115658335165522,0],\"current_position\":[0,0],\"current_velocity\":[2218907.152053823,-1247.8203395146381],\"max_acceleration\":[0.025059707641433608,19346.03637448093],\"max_jerk\":[0.32409475300933255,7321.094285539918],\"max_velocity\":[3895471.219099709,1330.3073788474533],\"target_position\":[6820045.321934918,-273.65902792221505],\"target_velocity\":[2218907.152053823,1330.3068622265196]}}"},
      {"sync", "{\"input\":{\"current_acceleration\":[-0.00011008226642689203,-0.604673009507303,-3.848672179979318e-07],\"current_position\":[0,0,-5.0039389212844924e-08],\"current_velocity\":[3.350948122107295e-07,8.527129613295069e-06,2.00425048267334],\"max_acceleration\":[0.00032975546363985274,6.701314494938637,1.1773240073353682e-06],\"max_jerk\":[45233063.27009858,57180506.7656814,0.00027386466396650316],\"max_velocity\":[1.1690686108791332e-06,8.523932462123211e-06,2.00425049717194],\"target_position\":[-9.901955669178818e-09,4.5887642661009287e-11,0.032108214446496405],\"target_velocity\":[-3.256604285209349e-07,0,2.00425048267334]}}"},
      {"boundary", "{\"choice\":4,\"input\":{\"current_acceleration\":[36.78409184143872],\"current_position\":[0],\"current_velocity\":[-3.1573604347271505e-07],\"max_acceleration\":[26.135571431014682],\"max_jerk\":[98591619.3765573],\"max_velocity\":[5.529934661966642e-07],\"target_position\":[3.1913265748023066e-12],\"target_velocity\":[4.963702532189229e-07]},\"relative_segment\":0.001,\"u\":0.70826}"},
      {"boundary", "{\"choice\":6,\"input\":{\"current_acceleration\":[1.7602296555755676e-09],\"current_position\":[0],\"current_velocity\":[-4.028180658036034e-09],\"max_acceleration\":[3.900353768170999e-08],\"max_jerk\":[0.0006514843687163702],\"max_velocity\":[1.6137639146987086e-08],\"target_position\":[-9.537305554915967e-13],\"target_velocity\":[-4.028180658036034e-09]},\"relative_segment\":0.1,\"u\":0.152108}"},
      // the target 2.9e-8 m beyond the end of a triangle's family, within the runtime's eps_p
      // (8e-13 of the path): t_min 1.5e-4 s early is the exact one of a target within it, which
      // the slack counts once it holds the DOF's unit of length (position_slack)
      {"step1_oracle", "{\"input\":{\"current_acceleration\":[857.1446308720454],\"current_position\":[0],\"current_velocity\":[2.377518746949811],\"max_acceleration\":[340.1073362987033],\"max_jerk\":[114.09431361281017],\"max_velocity\":[0.8107668811927476],\"target_position\":[36206.889589474005],\"target_velocity\":[0]}}"},
      // a DOF at rest with its target 4.2e-313 m (subnormal) away: its unit of length 2^-1040
      // overflowed the factor 2^1040 (seed 7); a path below 2^-1020 is solved in the caller's
      // units and reached within the end check's floor
      {"sync", "{\"input\":{\"current_acceleration\":[0,0],\"current_position\":[1.166573213310827e-08,0],\"current_velocity\":[0,0],\"max_acceleration\":[66.3571920083052,4.88643358116632e-08],\"max_jerk\":[0.0008838284964498689,149.5106053860104],\"max_velocity\":[2281770.704744348,2425046.105962309],\"target_position\":[1.166573213310827e-08,-4.2009685611e-313],\"target_velocity\":[0,0]}}"},
      // a profile without a cruise retimed by 1.2e-7 s: the shift went to its hold at amax and
      // the end left vt = vmax by 1.75e-11 m/s (seed 7; Step2Motion.ARetimedProfileWithoutACruise...)
      {"step2_outside", "{\"choice\":6,\"input\":{\"current_acceleration\":[0.00014385335661724614],\"current_position\":[-50.070738855862764],\"current_velocity\":[9.145580030022414],\"max_acceleration\":[0.00014294994743600225],\"max_jerk\":[0.08480080988896915],\"max_velocity\":[12.027517570006909],\"target_position\":[213379.69542656848],\"target_velocity\":[12.027517570006909]},\"u\":0.860486}"},
      // sides whose accelerations differ by 0.01 (amax 0.2) at v = 86074: the motion's tolerance
      // (1e-6 m) is a seventh of the reachable span at t_sync, and the targets within it, tried
      // although every move by a fraction of the slack (0.17 m) fails, move the low side's
      // trajectory by more than that
      {"boundary", "{\"choice\":3,\"input\":{\"current_acceleration\":[-0.18315725002443467],\"current_position\":[-50.474497034104644],\"current_velocity\":[86073.66502935087],\"max_acceleration\":[0.20729651455085232],\"max_jerk\":[94.49830092823548],\"max_velocity\":[169949.54257413303],\"target_position\":[945.3180624918252],\"target_velocity\":[86073.66502935087]},\"relative_segment\":0.1,\"u\":0.886258}"},
  };
  for (const auto& [check, c] : cases) {
    const auto s = run_otg({"verify", "--family", "type4", "--replay", check, "--case", c});
    EXPECT_EQ(s.status, 0) << check << ": " << s.out << s.err;
    EXPECT_NE(s.out.find("\"applicable\":true"), std::string::npos) << check << ": " << s.out;
    EXPECT_NE(s.out.find("\"failed\":false"), std::string::npos) << check << ": " << s.out;
  }
  // Boundaries where the reachable positions at t_sync span less than the motion's tolerance of
  // the target: every member of the duration is right, and the boundary check does not apply. A
  // cruise at -vmax corrected by 3e-8 m/s (1.5e-13 m reachable by cpp_bin_float_50, the long-double
  // reach spanned 6.9e-8 m; the tolerance 1.8e-11 m), one side with a first triangle to +amax, one
  // without; and v = vt = -2388 (passed since the boundary segments scale with the motion).
  const char* discarded[] = {
      "{\"choice\":3,\"input\":{\"current_acceleration\":[0.0013677889543472863],\"current_position\":[0],\"current_velocity\":[-3801.333736686293],\"max_acceleration\":[0.034660913140420725],\"max_jerk\":[39610.28799081239],\"max_velocity\":[3801.333736686293],\"target_position\":[-0.017600986101707357],\"target_velocity\":[-3801.333736686293]},\"relative_segment\":0.1,\"u\":0.563241}",
      "{\"choice\":0,\"input\":{\"current_acceleration\":[-4.751239864903121],\"current_position\":[0],\"current_velocity\":[-2388.089417826954],\"max_acceleration\":[6.298889649585602],\"max_jerk\":[25026493.257310826],\"max_velocity\":[7127.348587796078],\"target_position\":[-0.0021218368773417155],\"target_velocity\":[-2388.089417826954]},\"relative_segment\":0.1,\"u\":0.274222}",
  };
  for (const char* c : discarded) {
    const auto s = run_otg({"verify", "--family", "type4", "--replay", "boundary", "--case", c});
    EXPECT_EQ(s.status, 0) << s.out << s.err;
    EXPECT_NE(s.out.find("\"applicable\":false"), std::string::npos) << s.out;
    EXPECT_NE(s.out.find("\"failed\":false"), std::string::npos) << s.out;
  }
}

TEST(CliVerifyType4, ReplayAndUsage) {
  // the first row of shared/reference/ruckig-0.17.3-type4-k1.csv: t_min 4.1573116914687436, no interval
  const std::string row =
      "{\"input\":{\"current_position\":[-6.8564509583506474],\"current_velocity\":[-0.49234526492260272],"
      "\"current_acceleration\":[1.2893497768326645],\"target_position\":[0.7122273085805213],"
      "\"target_velocity\":[-0.13604408439239568],\"max_velocity\":[9.6092299549795079],"
      "\"max_acceleration\":[2.249209071944172],\"max_jerk\":[7.6470299618090438]}}";
  auto passes = [](const char* check, const std::string& c) {
    const auto s = run_otg({"verify", "--family", "type4", "--replay", check, "--case", c});
    EXPECT_EQ(s.status, 0) << check << ": " << s.out << s.err;
    EXPECT_NE(s.out.find("\"failed\":false"), std::string::npos) << check << ": " << s.out;
  };
  // every check on that row (t_min, no interval: step2_inside discards it), and the sync check on
  // two DOFs
  for (const char* check : {"step1_oracle", "precision", "step2_outside", "step2_inside", "boundary"}) passes(check, row);
  passes("sync",
         "{\"input\":{\"current_position\":[-6.8564509583506474,0],\"current_velocity\":[-0.49234526492260272,0],"
         "\"current_acceleration\":[1.2893497768326645,0],\"target_position\":[0.7122273085805213,1],"
         "\"target_velocity\":[-0.13604408439239568,0],\"max_velocity\":[9.6092299549795079,1],"
         "\"max_acceleration\":[2.249209071944172,1],\"max_jerk\":[7.6470299618090438,1]}}");
  EXPECT_EQ(run_otg({"verify", "--family", "type4", "--replay", "no_such_check", "--case", row}).status, 2);
  EXPECT_NE(run_otg({"verify", "--family", "type4", "--replay", "no_such_check", "--case", row}).err.find("sync"),
            std::string::npos);
  const auto h = run_otg({"verify", "--help"});
  EXPECT_NE(h.out.find("type4"), std::string::npos);
  EXPECT_NE(h.out.find("MUTANTS_TYPE4.md"), std::string::npos);
}

// Tree 2's leaf 2.031 lists 10 candidates; no case of the mutation run solves first with
// PosTriDipPosTrap or NegRampPosTrapZero, but these whole-domain cases (far coordinates, extreme
// limit ratios) need them: without the two, step 2 ends off the target or finds no profile.
TEST(CliVerifyType4, Tree2sLateCandidatesAreNeeded) {
  const char* cases[] = {
      "{\"choice\":5,\"input\":{\"current_acceleration\":[-0.8478923281374213],\"current_position\":[-50033.85896078363],\"current_velocity\":[-1108.1817659739845],\"max_acceleration\":[1.6438265855585095],\"max_jerk\":[13592395.413072063],\"max_velocity\":[1.4308166985430977],\"target_position\":[-423572.8430735473],\"target_velocity\":[0.4486526072619678]},\"u\":0.070225}",
      "{\"choice\":6,\"input\":{\"current_acceleration\":[-0.49344385801032115],\"current_position\":[-17068996.918803588],\"current_velocity\":[42.2528403998372],\"max_acceleration\":[0.3918790079927962],\"max_jerk\":[9301650.129229838],\"max_velocity\":[32.80469467663127],\"target_position\":[-17067198.806998823],\"target_velocity\":[-19.391183070303512]},\"u\":0.638045}",
      "{\"choice\":1,\"input\":{\"current_acceleration\":[-0.45926461787895245],\"current_position\":[0.00032208314629076084],\"current_velocity\":[271.0553482974223],\"max_acceleration\":[2.655583734981771],\"max_jerk\":[0.024333792967168113],\"max_velocity\":[556.5292565741681],\"target_position\":[-44427.326255993874],\"target_velocity\":[-475.6855906471781]},\"u\":0.229671}",
      "{\"choice\":3,\"input\":{\"current_acceleration\":[96.43912622028171],\"current_position\":[-0.010817925842431459],\"current_velocity\":[-4503.204100739778],\"max_acceleration\":[433.5667809500509],\"max_jerk\":[25930327.384008285],\"max_velocity\":[18443.358155746864],\"target_position\":[138935.14756121064],\"target_velocity\":[11863.98522741466]},\"u\":0.262367}",
  };
  for (const char* c : cases) {
    const auto s = run_otg({"verify", "--family", "type4", "--replay", "step2_outside", "--case", c});
    EXPECT_EQ(s.status, 0) << c << ": " << s.out << s.err;
    EXPECT_NE(s.out.find("\"failed\":false"), std::string::npos) << s.out;
    EXPECT_NE(s.out.find("\"applicable\":true"), std::string::npos) << s.out;
  }
}

// The per-case watchdog: a case that runs longer than --case-timeout is reported as a hang with
// its check, index and replay command, and the run ends with status 1 at once (with a timeout of
// 1 us every case counts as hung; the run would take minutes otherwise).
TEST(CliVerify, ACaseThatHangsIsReportedWithItsReplay) {
  for (const char* family : {"type2", "type4"}) {
    const auto r = run_otg({"verify", "--family", family, "--samples", "1000000", "--case-timeout", "0.000001",
                            "--quiet", "--output", temp_path("hang.json").string()});
    EXPECT_EQ(r.status, 1) << family << ": " << r.err;
    EXPECT_NE(r.err.find("[hang] check step1_oracle case "), std::string::npos) << r.err;
    EXPECT_NE(r.err.find("did not finish within 0.000001 s; replay: otg verify "), std::string::npos) << r.err;
    EXPECT_NE(r.err.find("--replay step1_oracle --case '{\"input\":"), std::string::npos) << r.err;
  }
  EXPECT_EQ(run_otg({"verify", "--case-timeout", "-1"}).status, 2);
  EXPECT_EQ(run_otg({"verify", "--case-timeout", "soon"}).status, 2);
  EXPECT_EQ(run_otg({"verify", "--replay", "step1_oracle", "--case", "{}", "--case-timeout", "5"}).status, 2);
  EXPECT_NE(run_otg({"verify", "--help"}).out.find("--case-timeout"), std::string::npos);
}

// The mutation test has a watchdog on every thread that runs cases (the baseline's and each
// worker's): a hang names the run (the unmutated trees, or the mutant) and the command that
// runs it alone, and ends the run with status 1 instead of never ending.
TEST(CliVerify, AHangInTheMutationTestIsReported) {
  for (const char* family : {"type2", "type4"}) {
    const auto r = run_otg({"verify", "--family", family, "--mutants", "--samples", "20000", "--case-timeout",
                            "0.000001", "--quiet", "--output", temp_path("hang-mutants.json").string()});
    EXPECT_EQ(r.status, 1) << family << ": " << r.err;
    EXPECT_NE(r.err.find("[hang] check step1_oracle case "), std::string::npos) << r.err;
    EXPECT_NE(r.err.find(std::string("replay: the unmutated trees (otg verify --mutants --family ") + family +
                         " --domain hard --seed 1 --samples 20000)"),
              std::string::npos)
        << r.err;
  }
}

// `otg verify --mutants --family type4`: exit 0 where every mutant is killed or listed as
// equivalent, 1 where one survives unexplained; the document names the family.
TEST(CliVerifyType4, Mutants) {
  const auto out = temp_path("mutants-type4.json");
  const auto killed = run_otg({"verify", "--family", "type4", "--mutants", "--mutant-filter", "1A.033", "--samples",
                               "300", "--quiet", "--output", out.string()});
  EXPECT_EQ(killed.status, 0) << killed.err;
  std::ifstream in(out);
  const auto doc = nlohmann::json::parse(in);
  EXPECT_EQ(doc.at("family"), "type4");
  EXPECT_EQ(doc.at("domain"), "hard");
  EXPECT_EQ(doc.at("unexplained"), 0);
  EXPECT_GT(doc.at("trees").at(0).at("killed").get<int>(), 0);
  const auto equivalent = run_otg({"verify", "--family", "type4", "--mutants", "--mutant-filter", "prelude.002:swap",
                                   "--samples", "300", "--quiet", "--output", out.string()});
  EXPECT_EQ(equivalent.status, 0) << equivalent.err;
  EXPECT_NE(equivalent.err.find("equivalent: both edges of the prelude's node 002"), std::string::npos) << equivalent.err;
  // the drawn cases of the whole documented domain
  const auto whole = run_otg({"verify", "--family", "type4", "--mutants", "--domain", "whole", "--mutant-filter",
                              "1A.033", "--samples", "300", "--quiet", "--output", out.string()});
  EXPECT_LE(whole.status, 1) << whole.err;
  std::ifstream in_whole(out);
  EXPECT_EQ(nlohmann::json::parse(in_whole).at("domain"), "whole");
  // a shift of the brake's threshold by 1e-3 relative: no case of 300 lies in the band it moves
  const auto survivor = run_otg({"verify", "--family", "type4", "--mutants", "--mutant-filter", "prelude.005:shift+",
                                 "--samples", "300", "--quiet", "--output", out.string()});
  EXPECT_EQ(survivor.status, 1) << survivor.err;
  EXPECT_NE(survivor.err.find("UNEXPLAINED"), std::string::npos) << survivor.err;
  // the directed cases' budget: recorded, 0 runs none; a usage error without --mutants or with a
  // value that is no count
  const auto undirected = run_otg({"verify", "--family", "type4", "--mutants", "--mutant-filter", "prelude.005:shift+",
                                   "--samples", "300", "--directed-budget", "0", "--quiet", "--output", out.string()});
  EXPECT_EQ(undirected.status, 1) << undirected.err;
  std::ifstream in_undirected(out);
  const auto doc_undirected = nlohmann::json::parse(in_undirected);
  EXPECT_EQ(doc_undirected.at("directed_budget"), 0);
  EXPECT_FALSE(doc_undirected.at("mutants").at(0).contains("directed"));
  const auto alone = run_otg({"verify", "--family", "type4", "--directed-budget", "10"});
  EXPECT_EQ(alone.status, 2);
  EXPECT_NE(alone.err.find("--directed-budget need --mutants"), std::string::npos) << alone.err;
  const auto bad = run_otg({"verify", "--family", "type4", "--mutants", "--directed-budget", "many"});
  EXPECT_EQ(bad.status, 2);
  EXPECT_NE(bad.err.find("--directed-budget needs a non-negative integer, not 'many'"), std::string::npos) << bad.err;
  EXPECT_NE(run_otg({"verify", "--help"}).out.find("--directed-budget N"), std::string::npos);
}

}  // namespace
