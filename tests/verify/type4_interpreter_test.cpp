// Differential test of the tree interpreter on family type4 (verify/include/otg/verify/
// interpreter.hpp, family functions included) against the generated code
// (runtime/include/otg/generated/type4): the tables are equal; on random problems of the
// verifier's Type IV generator, every tree reaches the same leaf with bitwise equal contexts,
// segments and probe calls and agrees on every decision margin and on the leaf's domain check;
// Step 1 and Step 2 (with the calculator's retries) give bitwise equal results with either tree
// set; and a check gives the same verdict and the same coverage counts with either set.
#include <bit>
#include <cstdint>
#include <cstdio>
#include <stdexcept>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "families.hpp"
#include <rapidcheck.h>

#include <otg/codegen/model.hpp>
#include <otg/codegen/validate.hpp>
#include <otg/verify/interpreter.hpp>

#include "interpreter_compare.hpp"
#include <otg/verify/step2_times.hpp>
#include <otg/verify/type4_checks.hpp>
#include <otg/verify/type4_step2_checks.hpp>

namespace {

using otg::verify::test::bits;
using otg::verify::test::expect_same_tables;
using otg::verify::test::segments;

namespace t4 = otg::verify::type4;
namespace gen = otg::gen::type4;
using otg::verify::Type4InterpretedTrees;
using otg::verify::Type4TreeInterpreter;
using Ctx = otg::type4::Context<double>;

const otg::codegen::Family& family() { return otg::verify::test::type4_family(); }

const Type4InterpretedTrees& interpreted() {
  static const Type4InterpretedTrees t = Type4InterpretedTrees::from(family());
  return t;
}


std::vector<std::uint64_t> state(const Ctx& c) {
  std::vector<std::uint64_t> r;
  for (double x : {c.p, c.v, c.a, c.pt, c.vt, c.vmax, c.amax, c.jmax, c.t, c.eps_p, c.eps_v, c.vtol, c.eps_d,
                   c.elapsed, c.sign})
    r.push_back(bits(x));
  return r;
}

// Every probe call, with the context's state at node calls.
struct RecordingProbe {
  std::vector<std::uint64_t> events;
  void node(int i, const Ctx& c) {
    events.push_back(0x100000000ull | static_cast<std::uint32_t>(i));
    for (std::uint64_t x : state(c)) events.push_back(x);
  }
  void edge(int k) { events.push_back(0x200000000ull | static_cast<std::uint32_t>(k)); }
  void leaf(int i) { events.push_back(0x300000000ull | static_cast<std::uint32_t>(i)); }
};

TEST(Type4Interpreter, TablesEqualTheGeneratedOnes) {
  expect_same_tables<gen::Tree1A>(interpreted().t1a);
  expect_same_tables<gen::Tree1B>(interpreted().t1b);
  expect_same_tables<gen::Tree1C>(interpreted().t1c);
  expect_same_tables<gen::Tree2>(interpreted().t2);
}

// One tree on one context: everything observable bitwise equal. False (after recording the
// failure) on the first difference.
template <class Generated>
bool same(const Type4TreeInterpreter& t, const Ctx& start, const t4::Draw& d) {
  Ctx a = start, b = start;
  otg::DofTrajectory<double> ta, tb;
  if (start.sink) {
    a.sink = &ta;
    b.sink = &tb;
  }
  for (int i = 0; i < t.node_count; ++i)
    if (!Generated::nodes[i].is_leaf && bits(Generated::decision_margin(i, a)) != bits(t.decision_margin(i, b))) {
      ADD_FAILURE() << Generated::name << ": decision margin of node " << Generated::nodes[i].id << " differs at "
                    << t4::to_json(d);
      return false;
    }
  RecordingProbe pa, pb;
  const auto la = Generated::evaluate(a, pa);
  const auto lb = t.evaluate(b, pb);
  if (!(la.node == lb.node && la.count == lb.count && state(a) == state(b) && pa.events == pb.events &&
        segments(ta) == segments(tb))) {
    ADD_FAILURE() << Generated::name << ": generated and interpreted differ at " << t4::to_json(d)
                  << " t = " << start.t << " (leaf " << la.node << " / " << lb.node << ", " << pa.events.size()
                  << " / " << pb.events.size() << " probe events)";
    return false;
  }
  for (int k = 0; k < la.count; ++k)
    if (la.profiles[k] != lb.profiles[k]) {
      ADD_FAILURE() << Generated::name << ": profiles differ at " << t4::to_json(d);
      return false;
    }
  if (la.ok())
    for (double tol : {0.0, 1e-12, 1e-9})
      if (Generated::violated_domain(la.node, a, tol) != t.violated_domain(lb.node, b, tol)) {
        ADD_FAILURE() << Generated::name << ": domain check differs at " << t4::to_json(d);
        return false;
      }
  return true;
}

// Trees 1A-1C on the problem in its own units (as step1 runs them), tree 2 at a Step 2 duration.
TEST(Type4Interpreter, SameLeafStateAndProbeCallsAsTheGeneratedCode) {
  const auto& it = interpreted();
  rc::Random random(20261225);
  const int n = 20000;
  int failures = 0;
  for (int i = 0; i < n && failures < 5; ++i) {
    rc::Random r = random.split();
    const t4::Draw d = t4::problems()(r, i % 101).value();
    const double u = otg::verify::unit()(r.split(), 100).value();
    const auto q_caller = t4::problem(d);
    const auto q = otg::normalized(q_caller, otg::units_of(q_caller));
    const Ctx c1 = Ctx::from(q);
    failures += !same<gen::Tree1A>(it.t1a, c1, d);
    failures += !same<gen::Tree1B>(it.t1b, c1, d);
    failures += !same<gen::Tree1C>(it.t1c, c1, d);
    const auto s1 = otg::type4::step1(q);
    const double t = s1.status == otg::Status::ok ? otg::verify::step2_time(s1, i % otg::verify::kStep2Times, u)
                                                  : 3 * u;
    Ctx c2 = Ctx::from(q, t);
    otg::DofTrajectory<double> dummy;
    c2.sink = &dummy;  // replaced by a sink per evaluation
    failures += !same<gen::Tree2>(it.t2, c2, d);
  }
  EXPECT_EQ(failures, 0);
}

// The steps on the interpreted set give bitwise the results of the production path.
TEST(Type4Interpreter, StepsWithEitherTreeSetAgree) {
  const auto& it = interpreted();
  const otg::type4::GeneratedTrees generated;
  rc::Random random(7);
  const otg::NoProbe n;
  for (int i = 0; i < 20000; ++i) {
    rc::Random r = random.split();
    const t4::Draw d = t4::problems()(r, i % 101).value();
    const double u = otg::verify::unit()(r.split(), 100).value();
    const auto q = t4::problem(d);
    const auto a = otg::type4::step1(generated, q, n, n, n);
    const auto b = otg::type4::step1(it, q, n, n, n);
    ASSERT_EQ(a.status, b.status) << t4::to_json(d);
    ASSERT_EQ(bits(a.t_min), bits(b.t_min)) << t4::to_json(d);
    ASSERT_EQ(a.has_interval, b.has_interval) << t4::to_json(d);
    ASSERT_EQ(bits(a.t_begin), bits(b.t_begin)) << t4::to_json(d);
    ASSERT_EQ(bits(a.t_end), bits(b.t_end)) << t4::to_json(d);
    ASSERT_EQ(a.profile_min, b.profile_min) << t4::to_json(d);
    ASSERT_EQ(a.solves, b.solves) << t4::to_json(d);
    if (a.status != otg::Status::ok) continue;
    const double t = otg::verify::step2_time(a, i % otg::verify::kStep2Times, u, otg::time_precision(q));
    otg::DofTrajectory<double> ta, tb;
    gen::Profile pa{}, pb{};
    const auto sa = otg::type4::step2_synced(generated, q, t, a.t_min, a.t_begin, otg::time_precision(q), 0.0,
                                             ta, pa, n);
    const auto sb = otg::type4::step2_synced(it, q, t, a.t_min, a.t_begin, otg::time_precision(q), 0.0, tb, pb, n);
    ASSERT_EQ(sa, sb) << t4::to_json(d) << " t = " << t;
    ASSERT_EQ(pa, pb) << t4::to_json(d) << " t = " << t;
    ASSERT_EQ(segments(ta), segments(tb)) << t4::to_json(d) << " t = " << t;
  }
}

// A check gives the same verdict and the same coverage counts on either tree set.
TEST(Type4Interpreter, ChecksOnEitherTreeSetAgree) {
  const auto& it = interpreted();
  t4::Probes gp;
  otg::verify::Type4DynamicProbes ip(it);
  t4::Step1Stats s1a, s1b;
  t4::Step2Stats s2a, s2b;
  rc::Random random(11);
  for (int i = 0; i < 3000; ++i) {
    rc::Random r = random.split();
    const t4::Draw d = t4::problems()(r, i % 101).value();
    const double u = otg::verify::unit()(r.split(), 100).value();
    bool app_a = true, app_b = true;
    const auto fa = t4::check_step1(otg::type4::GeneratedTrees{}, d, gp, s1a, app_a);
    const auto fb = t4::check_step1(it, d, ip, s1b, app_b);
    ASSERT_EQ(fa.has_value(), fb.has_value()) << t4::to_json(d);
    ASSERT_EQ(app_a, app_b) << t4::to_json(d);
    const auto ga = t4::check_step2_outside(otg::type4::GeneratedTrees{}, d, i % otg::verify::kStep2Times, u, gp,
                                            s2a, app_a);
    const auto gb = t4::check_step2_outside(it, d, i % otg::verify::kStep2Times, u, ip, s2b, app_b);
    ASSERT_EQ(ga.has_value(), gb.has_value()) << t4::to_json(d);
  }
  for (int k = 0; k < gen::Tree1A::edge_count; ++k) EXPECT_EQ(gp.t1a.edges[k], ip.t1a.edges[k]);
  for (int k = 0; k < gen::Tree1B::edge_count; ++k) EXPECT_EQ(gp.t1b.edges[k], ip.t1b.edges[k]);
  for (int k = 0; k < gen::Tree1C::edge_count; ++k) EXPECT_EQ(gp.t1c.edges[k], ip.t1c.edges[k]);
  for (int k = 0; k < gen::Tree2::edge_count; ++k) EXPECT_EQ(gp.t2.edges[k], ip.t2.edges[k]);
  EXPECT_EQ(gp.t1a.domain_checks, ip.t1a.domain_checks);
  EXPECT_EQ(gp.t2.domain_checks, ip.t2.domain_checks);
  EXPECT_EQ(ip.domain_violation_count(), 0u);
  EXPECT_EQ(s2a.solved, s2b.solved);
}

// Where tree 1A fails, trees 1B and 1C do not run: step1 says where it stopped, and the check
// counts those cases as not evaluated for 1B and 1C (their edges are "not hit" by them, not
// "never hit"; verify/RESULT_FORMAT.md). A 1A whose every leaf names a ramp fails on most cases.
TEST(Type4Interpreter, AStep1ThatStopsInTreeACountsTheLaterTreesAsNotEvaluated) {
  otg::codegen::Family f = family();
  for (auto& t : f.trees)
    if (t.name == "1A")
      for (auto& n : t.nodes)
        if (n.is_leaf()) n.leaf = {"PosRampNegTri"};
  otg::codegen::Diagnostics d;
  otg::codegen::validate_family(f, d);
  ASSERT_TRUE(d.empty()) << d[0].to_string();
  const auto broken = Type4InterpretedTrees::from(f);
  otg::verify::Type4DynamicProbes probes(broken);
  t4::Step1Stats stats;
  rc::Random random(3);
  int stopped = 0;
  for (int i = 0; i < 300; ++i) {
    rc::Random r = random.split();
    const t4::Draw dr = t4::problems()(r, i % 101).value();
    const otg::NoProbe n;
    const auto s1 = otg::type4::step1(broken, t4::problem(dr), n, n, n);
    stopped += s1.stopped_at == 0;
    if (s1.stopped_at == 0) {
      EXPECT_NE(s1.status, otg::Status::ok);
    }
    bool applicable = true;
    (void)t4::check_step1(broken, dr, probes, stats, applicable);
  }
  EXPECT_GT(stopped, 100);
  EXPECT_EQ(stats.not_evaluated[0], 0u);
  EXPECT_EQ(stats.not_evaluated[1], static_cast<std::uint64_t>(stopped));
  EXPECT_GE(stats.not_evaluated[2], stats.not_evaluated[1]);
  // the unbroken trees stop nowhere on the same cases
  t4::Step1Stats fine;
  t4::Probes gp;
  rc::Random again(3);
  for (int i = 0; i < 300; ++i) {
    rc::Random r = again.split();
    bool applicable = true;
    (void)t4::check_step1(otg::type4::GeneratedTrees{}, t4::problems()(r, i % 101).value(), gp, fine, applicable);
  }
  EXPECT_EQ(fine.not_evaluated[1] + fine.not_evaluated[2], 0u);
}

// A call of a function the Type IV context does not implement is refused when the tree is loaded.
TEST(Type4Interpreter, RejectsAnUnknownFamilyFunction) {
  otg::codegen::Family f = family();
  otg::codegen::Tree& t = f.trees[0];
  otg::codegen::Node& root = t.nodes[static_cast<std::size_t>(t.root_index)];
  ASSERT_FALSE(root.is_leaf());
  root.predicate.lhs = otg::codegen::parse_expression("launch_dist(v) + 1");
  try {
    Type4TreeInterpreter interpreter(f, t);
    ADD_FAILURE() << "no exception";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("unknown function 'launch_dist'"), std::string::npos) << e.what();
  }
  // and a Type II interpreter refuses the Type IV family
  EXPECT_THROW(otg::verify::TreeInterpreter(family(), family().trees[0]), std::invalid_argument);
}

}  // namespace
