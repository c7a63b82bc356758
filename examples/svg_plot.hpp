// A minimal SVG line-chart writer for the examples: stacked panels sharing the time axis.
#pragma once

#include <algorithm>
#include <cstdio>
#include <string>
#include <vector>

namespace otg::examples {

struct Series {
  std::string label;
  std::vector<double> y;
};

struct Panel {
  std::string title;
  std::vector<Series> series;
};

inline bool write_svg(const std::string& path, const std::vector<double>& t,
                      const std::vector<Panel>& panels) {
  std::FILE* f = std::fopen(path.c_str(), "w");
  if (!f) return false;
  const double W = 760, H = 200, L = 60, R = 20, T = 28, B = 28;
  const char* colors[] = {"#1f77b4", "#d62728", "#2ca02c", "#9467bd", "#ff7f0e", "#8c564b"};
  std::fprintf(f, "<svg xmlns='http://www.w3.org/2000/svg' width='%g' height='%g' "
               "font-family='sans-serif' font-size='11'>\n", W, H * static_cast<double>(panels.size()));
  const double t0 = t.empty() ? 0 : t.front(), t1 = t.empty() ? 1 : std::max(t.back(), t0 + 1e-9);
  for (std::size_t i = 0; i < panels.size(); ++i) {
    const double y0 = H * static_cast<double>(i);
    double lo = 0, hi = 0;
    for (const auto& s : panels[i].series)
      for (double v : s.y) { lo = std::min(lo, v); hi = std::max(hi, v); }
    if (hi - lo < 1e-12) { hi += 1; lo -= 1; }
    auto X = [&](double x) { return L + (x - t0) / (t1 - t0) * (W - L - R); };
    auto Y = [&](double y) { return y0 + T + (hi - y) / (hi - lo) * (H - T - B); };
    std::fprintf(f, "<text x='%g' y='%g' font-weight='bold'>%s</text>\n", L, y0 + 16,
                 panels[i].title.c_str());
    std::fprintf(f, "<rect x='%g' y='%g' width='%g' height='%g' fill='none' stroke='#999'/>\n", L,
                 y0 + T, W - L - R, H - T - B);
    std::fprintf(f, "<line x1='%g' y1='%g' x2='%g' y2='%g' stroke='#ccc'/>\n", L, Y(0), W - R, Y(0));
    std::fprintf(f, "<text x='4' y='%g'>%.4g</text><text x='4' y='%g'>%.4g</text>\n", y0 + T + 10,
                 hi, y0 + H - B, lo);
    std::fprintf(f, "<text x='%g' y='%g'>%.4g s</text>\n", W - R - 40, y0 + H - 8, t1);
    for (std::size_t k = 0; k < panels[i].series.size(); ++k) {
      const auto& s = panels[i].series[k];
      std::fprintf(f, "<polyline fill='none' stroke='%s' stroke-width='1.5' points='", colors[k % 6]);
      const std::size_t step = std::max<std::size_t>(1, s.y.size() / 1500);
      for (std::size_t j = 0; j < s.y.size() && j < t.size(); j += step)
        std::fprintf(f, "%.2f,%.2f ", X(t[j]), Y(s.y[j]));
      std::fprintf(f, "'/>\n<text x='%g' y='%g' fill='%s'>%s</text>\n", L + 120 + 90 * static_cast<double>(k),
                   y0 + 16, colors[k % 6], s.label.c_str());
    }
  }
  std::fprintf(f, "</svg>\n");
  return std::fclose(f) == 0;
}

}  // namespace otg::examples
