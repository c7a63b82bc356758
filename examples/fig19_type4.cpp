// Paper Figs. 18 and 19 (Sec. VIII-B, Type IV-A): a 2-DOF Cartesian robot from P0 = (100, 200)
// to (800, 850), Vmax = (300, 200), Amax = (200, 300), Jmax = (400, 500), at 1 kHz. Without the
// obstacle the motion is point to point; with it, a sensor event at t = 1674 ms sets the target
// (800, 600) with V = (100, 100), and in the cycle after that is reached the original target
// again (the same run as examples/scenarios/fig19.json through `otg simulate`).
// Prints the event and the times the targets are reached, and writes
//   fig19_type4.svg: position, velocity and acceleration over time, with and without the event;
//   fig18_type4.svg: the path in the XY plane, with and without the event.
#include <cstdio>
#include <string>
#include <vector>

#include <otg/otg.hpp>

#include <otg/svg_plot.hpp>

#include "paper_inputs.hpp"

namespace {

constexpr double kCycle = 0.001;

struct Run {
  std::vector<double> p[2], v[2], a[2];  // the current state of every cycle
  double reached[2] = {-1, -1};          // when the intermediate and the final target are reached
  int event_cycle = -1, back_cycle = -1;
  bool ok = false;
};

Run run(bool with_event) {
  otg::Input<2> in = otg::examples::fig19_input();
  otg::Generator<2> gen(kCycle);
  otg::Output<2> out;
  Run r;
  int stage = with_event ? 0 : 2;  // 0: before the event, 1: to the intermediate target, 2: to the final
  for (int cycle = 0; cycle < 20000; ++cycle) {
    if (stage == 0 && cycle == 1674) {  // the sensor event
      in.target_position = {800, 600};
      in.target_velocity = {100, 100};
      stage = 1;
      r.event_cycle = cycle;
    } else if (stage == 1 && r.reached[0] >= 0) {  // the cycle after the intermediate target
      in.target_position = {800, 850};
      in.target_velocity = {0, 0};
      stage = 2;
      r.back_cycle = cycle;
    }
    for (std::size_t k = 0; k < 2; ++k) {
      r.p[k].push_back(in.current_position[k]);
      r.v[k].push_back(in.current_velocity[k]);
      r.a[k].push_back(in.current_acceleration[k]);
    }
    const otg::Result res = gen.update(in, out);
    if (res != otg::Result::working && res != otg::Result::finished) {
      std::fprintf(stderr, "fig19: cycle %d: %s (DOF %d)\n", cycle,
                   otg::error_code_name(gen.diagnostic().code), gen.diagnostic().dof);
      return r;
    }
    if (res == otg::Result::finished && stage >= 1 && r.reached[stage - 1] < 0) {
      r.reached[stage - 1] = cycle * kCycle + out.duration;
      if (stage == 2) {  // the row with the final state, then stop
        out.pass_to_input(in);
        for (std::size_t k = 0; k < 2; ++k) {
          r.p[k].push_back(in.current_position[k]);
          r.v[k].push_back(in.current_velocity[k]);
          r.a[k].push_back(in.current_acceleration[k]);
        }
        r.ok = true;
        return r;
      }
    }
    out.pass_to_input(in);
  }
  return r;
}

}  // namespace

int main(int argc, char** argv) {
  const std::string out19 = argc > 1 ? argv[1] : "fig19_type4.svg";
  const std::string out18 = argc > 2 ? argv[2] : "fig18_type4.svg";
  const Run plain = run(false), sensor = run(true);
  if (!plain.ok || !sensor.ok) return 1;
  std::printf("Figs. 18/19 (Type IV, 2 DOFs)\n");
  std::printf("  without the event: target (800, 850) reached at %.4f s   (paper: 4518 ms)\n", plain.reached[1]);
  std::printf("  sensor event in cycle %d (t = %.3f s), x = %.2f   (paper: 1674 ms, 1P = 300 mm)\n",
              sensor.event_cycle, sensor.event_cycle * kCycle, sensor.p[0][static_cast<std::size_t>(sensor.event_cycle)]);
  std::printf("  intermediate target (800, 600), V = (100, 100), reached at %.4f s; switched back in cycle %d"
              "   (paper: 3879 ms)\n", sensor.reached[0], sensor.back_cycle);
  std::printf("  final target (800, 850) reached at %.4f s   (paper: 6 s; the figure 5998-5999 ms)\n", sensor.reached[1]);

  otg::svg::Figure f19;
  f19.title = "Paper Fig. 19: Type IV-A, with and without the sensor event";
  for (std::size_t i = 0; i < sensor.p[0].size(); ++i) f19.t.push_back(static_cast<double>(i) * kCycle);
  const char* quantity[] = {"position", "velocity", "acceleration"};
  for (int q = 0; q < 3; ++q) {
    otg::svg::Panel panel{quantity[q], {}, q != 0};
    for (const Run* r : {&sensor, &plain})
      for (std::size_t k = 0; k < 2; ++k) {
        const auto& y = q == 0 ? r->p[k] : q == 1 ? r->v[k] : r->a[k];
        panel.series.push_back({std::string(k == 0 ? "x" : "y") + (r == &plain ? " without event" : ""), y});
      }
    f19.panels.push_back(panel);
  }
  f19.markers = {{sensor.event_cycle * kCycle, "event", "#888"},
                 {sensor.reached[0], "(800, 600) reached", "#2ca02c", true},
                 {sensor.reached[1], "final", "#2ca02c"},
                 {plain.reached[1], "final without event", "#bbb"}};
  otg::svg::Figure f18;
  f18.title = "Paper Fig. 18: the path in the XY plane";
  f18.xy.push_back({"path", "x", "y",
                    {{"with the sensor event", sensor.p[0], sensor.p[1]},
                     {"without", plain.p[0], plain.p[1]}},
                    {{100, 200, "P0"},
                     {800, 850, "target"},
                     {800, 600, "intermediate target", "#d62728"},
                     {sensor.p[0][static_cast<std::size_t>(sensor.event_cycle)],
                      sensor.p[1][static_cast<std::size_t>(sensor.event_cycle)], "event", "#888"}}});
  for (const auto& [path, fig] : {std::pair{out19, &f19}, std::pair{out18, &f18}}) {
    if (!otg::svg::write_svg(path, *fig)) {
      std::fprintf(stderr, "fig19: cannot write %s\n", path.c_str());
      return 1;
    }
    std::printf("  plot: %s\n", path.c_str());
  }
  return 0;
}
