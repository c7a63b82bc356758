// Paper Fig. 17 (Sec. VIII-A, Type IV): 4 DOFs from an arbitrary state of motion (some of it
// beyond the limits: DOF 3 starts with a0 = 350 > amax = 300) to a moving target.
// Prints t_sync, each DOF's t_min, inoperative interval and profiles (Step 1 and Step 2), and
// writes fig17_type4.svg: position, velocity and acceleration of the 4 DOFs over time, with
// t_sync and each DOF's t_min marked.
#include <cstdio>
#include <string>
#include <vector>

#include <otg/otg.hpp>

#include <otg/svg_plot.hpp>

#include "paper_inputs.hpp"

int main(int argc, char** argv) {
  const std::string out = argc > 1 ? argv[1] : "fig17_type4.svg";
  const otg::Input<4> in = otg::examples::fig17_input();
  otg::Trajectory<4> tr;
  otg::Diagnostic diag;
  if (otg::calculate(in, tr, diag) != otg::Result::finished) {
    std::fprintf(stderr, "fig17: %s (DOF %d, %s)\n", otg::error_code_name(diag.code), diag.dof, diag.field);
    return 1;
  }
  std::printf("Fig. 17 (Type IV, 4 DOFs)\n");
  std::printf("  t_sync = %.4f s   (paper: 5340 ms, determined by DOF 3, 1-based)\n", tr.duration);
  const char* paper[] = {"NegTrapZeroPosTri", "PosTriZeroNegTri", "NegTrapZeroPosTri", "NegTriZeroNegTrap"};
  otg::svg::Figure fig;
  fig.title = "Paper Fig. 17: Type IV, 4 DOFs, t_sync = " + otg::svg::detail::fmt("%.4f s", tr.duration);
  for (std::size_t k = 0; k < 4; ++k) {
    const auto& t = tr.timing[k];
    std::printf("  DOF %zu: t_min %.4f s (%s)", k, t.t_min, tr.profile_min[k]);
    if (t.has_interval) std::printf(", inoperative (%.4f, %.4f) s", t.t_begin, t.t_end);
    std::printf("; Step 2: %s (paper: %s)%s\n", tr.profile[k], paper[k],
                t.t_min == tr.duration ? "  <- determines t_sync" : "");
    if (t.t_min != tr.duration)  // labels alternate between the bottom and the top
      fig.markers.push_back({t.t_min, "t_min " + std::to_string(k), "#bbb", k % 2 == 0});
  }
  fig.markers.push_back({tr.duration, "t_sync", "#2ca02c"});
  for (int i = 0; i <= 600; ++i) fig.t.push_back(i * 0.01);
  fig.panels = {{"position", {}, false}, {"velocity", {}}, {"acceleration", {}}};
  for (std::size_t k = 0; k < 4; ++k) {
    const std::string label = "DOF " + std::to_string(k);
    otg::svg::Series sp{label, {}}, sv{label, {}}, sa{label, {}};
    for (const double x : fig.t) {
      const auto s = tr.at(k, x);
      sp.y.push_back(s.p);
      sv.y.push_back(s.v);
      sa.y.push_back(s.a);
    }
    fig.panels[0].series.push_back(sp);
    fig.panels[1].series.push_back(sv);
    fig.panels[2].series.push_back(sa);
  }
  if (!otg::svg::write_svg(out, fig)) {
    std::fprintf(stderr, "fig17: cannot write %s\n", out.c_str());
    return 1;
  }
  std::printf("  plot: %s\n", out.c_str());
  return 0;
}
