// Paper Fig. 6 (Type II): one DOF with an inoperative time interval.
// Prints t_min and the interval, and writes fig06.svg with the time-optimal trajectory and the
// trajectories at t_begin and t_end (the slowest without and the fastest with turning back).
#include <cstdio>
#include <string>

#include <otg/otg.hpp>

#include <otg/svg_plot.hpp>

int main(int argc, char** argv) {
  const std::string out = argc > 1 ? argv[1] : "fig06.svg";
  otg::DofProblem<double> q{50, 80, 0, 300, 70, 1000, 20, std::numeric_limits<double>::infinity()};
  const auto s1 = otg::type2::step1(q);
  if (s1.status != otg::Status::ok || !s1.has_interval) {
    std::fprintf(stderr, "fig06: unexpected Step 1 result (%s)\n", otg::status_name(s1.status));
    return 1;
  }
  std::printf("Fig. 6 (Type II): amax = 20, P0 = 50, V0 = 80, Ptrgt = 300, Vtrgt = 70\n");
  std::printf("  t_min   = %.4f s   (paper: 2820 ms)\n", s1.t_min);
  std::printf("  t_begin = %.4f s   (paper: 4950 ms)\n", s1.t_begin);
  std::printf("  t_end   = %.4f s   (paper: 10050 ms)\n", s1.t_end);
  std::vector<otg::svg::Panel> panels{{"position", {}}, {"velocity", {}}, {"acceleration", {}}};
  std::vector<double> t;
  for (int i = 0; i <= 1100; ++i) t.push_back(i * 0.01);
  for (const double ts : {s1.t_min, s1.t_begin, s1.t_end}) {
    otg::DofTrajectory<double> tr;
    otg::gen::type2::Profile prof{};
    if (otg::type2::step2(q, ts, tr, prof) != otg::Status::ok) return 1;
    char label[64];
    std::snprintf(label, sizeof label, "%s %.3f s", otg::gen::type2::profile_name(prof), ts);
    std::printf("  Step 2 at %.4f s: %s\n", ts, otg::gen::type2::profile_name(prof));
    otg::svg::Series sp{label, {}}, sv{label, {}}, sa{label, {}};
    for (double x : t) {
      const auto s = tr.at(x);
      sp.y.push_back(s.p); sv.y.push_back(s.v); sa.y.push_back(s.a);
    }
    panels[0].series.push_back(sp); panels[1].series.push_back(sv); panels[2].series.push_back(sa);
  }
  if (!otg::svg::write_svg(out, t, panels)) {
    std::fprintf(stderr, "fig06: cannot write %s\n", out.c_str());
    return 1;
  }
  std::printf("  plot: %s\n", out.c_str());
  return 0;
}
