// Differential test of the tree interpreter (verify/include/otg/verify/interpreter.hpp) against
// the generated code (runtime/include/otg/generated/type2): on 100000 random problems of the
// verifier's generator, for each of the four trees (tree 2 with a random t and a segment sink),
// both reach the same leaf (or the same action failure) with bitwise equal contexts, emit bitwise
// equal segments, make the same probe calls (node index with a bitwise snapshot of the context,
// edge index, leaf index) and agree on the leaf's domain check and on every decision margin.
// This checks codegen and interpreter against each other. Also: the interpreter's tables equal
// the generated ones, and the steps run with either tree set give bitwise equal results.
#include <bit>
#include <cstdint>
#include <cstring>
#include <stdexcept>
#include <string>
#include <vector>

#include "interpreter_compare.hpp"
#include "families.hpp"
#include <gtest/gtest.h>
#include <rapidcheck.h>

#include <otg/codegen/model.hpp>
#include <otg/verify/interpreter.hpp>
#include <otg/verify/type2_checks.hpp>

namespace {

using otg::verify::test::bits;
using otg::verify::test::expect_same_tables;
using otg::verify::test::segments;

namespace t2 = otg::verify::type2;
namespace gen = otg::gen::type2;
using otg::verify::InterpretedTrees;
using otg::verify::TreeInterpreter;
using Ctx = otg::type2::Context<double>;

const otg::codegen::Family& family() { return otg::verify::test::type2_family(); }

const InterpretedTrees& interpreted() {
  static const InterpretedTrees t = InterpretedTrees::from(family());
  return t;
}


// Every probe call, with the context's state at node calls.
struct RecordingProbe {
  std::vector<std::uint64_t> events;
  void node(int i, const Ctx& c) {
    events.push_back(0x100000000ull | static_cast<std::uint32_t>(i));
    for (double x : {c.p, c.v, c.pt, c.vt, c.vmax, c.amax, c.t, c.eps_p, c.elapsed, c.sign}) events.push_back(bits(x));
  }
  void edge(int k) { events.push_back(0x200000000ull | static_cast<std::uint32_t>(k)); }
  void leaf(int i) { events.push_back(0x300000000ull | static_cast<std::uint32_t>(i)); }
};

std::vector<std::uint64_t> state(const Ctx& c) {
  return {bits(c.p), bits(c.v), bits(c.pt), bits(c.vt), bits(c.vmax), bits(c.amax),
          bits(c.t), bits(c.eps_p), bits(c.elapsed), bits(c.sign)};
}

TEST(Interpreter, TablesEqualTheGeneratedOnes) {
  expect_same_tables<gen::Tree1A>(interpreted().t1a);
  expect_same_tables<gen::Tree1B>(interpreted().t1b);
  expect_same_tables<gen::Tree1C>(interpreted().t1c);
  expect_same_tables<gen::Tree2>(interpreted().t2);
}

// One tree on one context: everything observable must be bitwise equal. Returns false (after
// recording the failure) on the first difference.
template <class Generated>
bool same(const TreeInterpreter& t, const Ctx& start, const t2::Draw& d) {
  Ctx a = start, b = start;
  otg::DofTrajectory<double> ta, tb;
  if (start.sink) {
    a.sink = &ta;
    b.sink = &tb;
  }
  RecordingProbe pa, pb;
  for (int i = 0; i < t.node_count; ++i)
    if (!Generated::nodes[i].is_leaf && bits(Generated::decision_margin(i, a)) != bits(t.decision_margin(i, b))) {
      ADD_FAILURE() << Generated::name << ": decision margin of node " << i << " differs at " << t2::to_json(d);
      return false;
    }
  const auto la = Generated::evaluate(a, pa);
  const auto lb = t.evaluate(b, pb);
  const bool ok = la.node == lb.node && la.count == lb.count && state(a) == state(b) && pa.events == pb.events &&
                  segments(ta) == segments(tb);
  if (!ok) {
    ADD_FAILURE() << Generated::name << ": generated and interpreted differ at " << t2::to_json(d) << " t = " << start.t
                  << " (leaf " << la.node << " / " << lb.node << ", " << pa.events.size() << " / "
                  << pb.events.size() << " probe events)";
    return false;
  }
  for (int k = 0; k < la.count; ++k)
    if (la.profiles[k] != lb.profiles[k]) {
      ADD_FAILURE() << Generated::name << ": profiles differ at " << t2::to_json(d);
      return false;
    }
  if (la.ok()) {
    for (double tol : {0.0, 1e-12, 1e-9})
      if (Generated::violated_domain(la.node, a, tol) != t.violated_domain(lb.node, b, tol)) {
        ADD_FAILURE() << Generated::name << ": domain check differs at " << t2::to_json(d);
        return false;
      }
  }
  return true;
}

TEST(Interpreter, SameLeafStateAndProbeCallsAsTheGeneratedCode) {
  const auto& it = interpreted();
  rc::Random random(20261212);
  const int n = 100000;
  int failures = 0, action_failed = 0;
  for (int i = 0; i < n && failures < 5; ++i) {
    rc::Random r = random.split();
    const t2::Draw d = t2::problems()(r, i % 101).value();
    const double u = t2::unit()(r.split(), 100).value();
    const int kind = t2::unit()(r.split(), 100).value() < 0.5 ? 0 : 1;
    const auto q = t2::problem(d);
    const Ctx c1 = Ctx::from(q);
    failures += !same<gen::Tree1A>(it.t1a, c1, d);
    failures += !same<gen::Tree1B>(it.t1b, c1, d);
    failures += !same<gen::Tree1C>(it.t1c, c1, d);
    // tree 2: t around t_min (or random when Step 1 fails), with a segment sink
    const auto s1 = otg::type2::step1(q);
    const double t = kind == 0 ? 3 * u * (1 + s1.t_min) : s1.t_min * (1 + u * 1e-9);
    Ctx c2 = Ctx::from(q, t);
    otg::DofTrajectory<double> dummy;
    c2.sink = &dummy;  // replaced by a sink per evaluation
    failures += !same<gen::Tree2>(it.t2, c2, d);
    Ctx probe_fail = c2;
    probe_fail.sink = nullptr;
    action_failed += gen::Tree2::evaluate(probe_fail).node < 0;
  }
  EXPECT_EQ(failures, 0);
  std::printf("tree 2 action failures among the cases: %d\n", action_failed);
}

// The steps run on the interpreted set give bitwise the results of the production path.
TEST(Interpreter, StepsWithEitherTreeSetAgree) {
  const auto& it = interpreted();
  rc::Random random(7);
  otg::NoProbe n;
  for (int i = 0; i < 20000; ++i) {
    rc::Random r = random.split();
    const t2::Draw d = t2::problems()(r, i % 101).value();
    const auto q = t2::problem(d);
    const auto a = otg::type2::step1(q);
    const auto b = otg::type2::step1(it, q, n, n, n);
    ASSERT_EQ(a.status, b.status) << t2::to_json(d);
    ASSERT_EQ(bits(a.t_min), bits(b.t_min)) << t2::to_json(d);
    ASSERT_EQ(a.has_interval, b.has_interval) << t2::to_json(d);
    ASSERT_EQ(bits(a.t_begin), bits(b.t_begin)) << t2::to_json(d);
    ASSERT_EQ(bits(a.t_end), bits(b.t_end)) << t2::to_json(d);
    ASSERT_EQ(a.profile_min, b.profile_min) << t2::to_json(d);
    if (a.status != otg::Status::ok) continue;
    const double t = otg::verify::step2_time(a, i % 6, 0.37);
    otg::DofTrajectory<double> ta, tb;
    gen::Profile pa{}, pb{};
    const auto sa = otg::type2::step2(q, t, ta, pa);
    const auto sb = otg::type2::step2(it, q, t, tb, pb, n);
    ASSERT_EQ(sa, sb) << t2::to_json(d);
    ASSERT_EQ(pa, pb) << t2::to_json(d);
    ASSERT_EQ(segments(ta), segments(tb)) << t2::to_json(d);
  }
}

// The same check on both tree sets: identical verdicts and identical coverage counts.
TEST(Interpreter, ChecksOnEitherTreeSetAgree) {
  const auto& it = interpreted();
  t2::Probes gp;
  otg::verify::DynamicProbes ip(it);
  rc::Random random(11);
  for (int i = 0; i < 3000; ++i) {
    rc::Random r = random.split();
    const t2::Draw d = t2::problems()(r, i % 101).value();
    const double u = t2::unit()(r.split(), 100).value();
    const auto fa = t2::check_step1(d, gp);
    const auto fb = t2::check_step1(it, d, ip);
    ASSERT_EQ(fa.has_value(), fb.has_value());
    const auto ga = t2::check_step2_outside(d, i % 6, u, gp);
    const auto gb = t2::check_step2_outside(it, d, i % 6, u, ip);
    ASSERT_EQ(ga.has_value(), gb.has_value());
  }
  for (int k = 0; k < gen::Tree1A::edge_count; ++k) EXPECT_EQ(gp.t1a.edges[k], ip.t1a.edges[k]);
  for (int k = 0; k < gen::Tree1B::edge_count; ++k) EXPECT_EQ(gp.t1b.edges[k], ip.t1b.edges[k]);
  for (int k = 0; k < gen::Tree1C::edge_count; ++k) EXPECT_EQ(gp.t1c.edges[k], ip.t1c.edges[k]);
  for (int k = 0; k < gen::Tree2::edge_count; ++k) EXPECT_EQ(gp.t2.edges[k], ip.t2.edges[k]);
  EXPECT_EQ(gp.t1a.domain_checks, ip.t1a.domain_checks);
  EXPECT_EQ(gp.t2.domain_checks, ip.t2.domain_checks);
  EXPECT_EQ(ip.domain_violation_count(), 0u);
}

// The Type II context implements no family functions (family.json "functions"): a tree calling
// one is rejected when it is loaded, naming the place of the call, wherever the call is.
TEST(Interpreter, RejectsCallsOfFamilyFunctions) {
  auto message = [](const otg::codegen::Family& f, const otg::codegen::Tree& t) -> std::string {
    try {
      TreeInterpreter interpreter(f, t);
    } catch (const std::invalid_argument& e) {
      return e.what();
    }
    return "(no exception)";
  };
  otg::codegen::Family f = family();
  f.functions.push_back({"reach_dist", {"vc"}, "position change while v goes to vc"});
  otg::codegen::Tree& t = f.trees[0];
  EXPECT_NO_THROW(TreeInterpreter(f, t));  // declared but not called: fine
  const otg::codegen::Tree original = t;

  otg::codegen::Node& root = t.nodes[static_cast<std::size_t>(t.root_index)];
  ASSERT_FALSE(root.is_leaf());
  root.predicate.lhs = otg::codegen::parse_expression("reach_dist(v) + 1");
  EXPECT_EQ(message(f, t), t.file + ": node " + root.id +
                               ": if calls the family function 'reach_dist'; the interpreter evaluates only Type II "
                               "trees on otg::type2::Context<double>, which implements no family functions");

  t = original;
  ASSERT_FALSE(t.derived.empty());
  t.derived.back().expr = otg::codegen::parse_expression("max(0, change_dist(v, vt))");
  EXPECT_NE(message(f, t).find(t.file + ": field derived." + t.derived.back().name +
                               ": expr calls the family function 'change_dist' (not declared)"),
            std::string::npos)
      << message(f, t);

  t = original;
  bool domain_tested = false;
  for (otg::codegen::Node& n : t.nodes)
    if (n.is_leaf() && !n.domain.empty()) {
      domain_tested = true;
      n.domain[0].rhs = otg::codegen::parse_expression("reach_dist(vt)");
      EXPECT_NE(message(f, t).find(": node " + n.id + ": domain[0] calls the family function 'reach_dist'"),
                std::string::npos)
          << message(f, t);
      break;
    }
  EXPECT_TRUE(domain_tested);
}

}  // namespace
