// A small header-only SVG chart writer, shared by the examples and `otg simulate`: a grid of
// line-chart panels sharing the time axis (with optional vertical markers at given times) and,
// below them, optional x-y panels with equal axis scales (a path in the plane).
// Every panel is one <g class="panel ..."> element, so tools and tests can count them.
#pragma once

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <cstdio>
#include <fstream>
#include <string>
#include <string_view>
#include <vector>

namespace otg::svg {

// One curve of a time panel: y[j] at the figure's t[j]. A limit (e.g. +-vmax, as the input
// had it in each cycle) is drawn dashed in grey, labelled at its right end, and counts for the
// panel's range, so that a curve running along its limit is seen on it.
struct Series {
  std::string label;
  std::vector<double> y;
  bool limit = false;
};

struct Panel {
  std::string title;
  std::vector<Series> series;
  bool include_zero = true;  // the y range always contains 0
};

// A vertical line at time t in every time panel, labelled in the panels of the top row.
struct Marker {
  double t = 0;
  std::string label;
  std::string color = "#888";
  bool label_at_bottom = false;  // label at the bottom of the panel (two kinds of markers)
};

// One curve of an x-y panel.
struct Path {
  std::string label;
  std::vector<double> x, y;
};

// A labelled point of an x-y panel (a start or a target).
struct Point {
  double x = 0, y = 0;
  std::string label;
  std::string color = "#000";
};

struct XYPanel {
  std::string title;
  std::string x_label, y_label;
  std::vector<Path> paths;
  std::vector<Point> points;
};

struct Figure {
  std::string title;            // drawn above everything when not empty
  std::vector<double> t;        // the time axis of every time panel
  std::vector<Panel> panels;    // filled row by row into `columns` columns
  std::size_t columns = 1;
  std::vector<Marker> markers;
  std::vector<XYPanel> xy;      // one per row below the time panels
};

namespace detail {

inline constexpr const char* kColors[] = {"#1f77b4", "#d62728", "#2ca02c",
                                          "#9467bd", "#ff7f0e", "#8c564b"};

inline std::string escape(std::string_view s) {
  std::string r;
  for (char c : s) {
    switch (c) {
      case '&': r += "&amp;"; break;
      case '<': r += "&lt;"; break;
      case '>': r += "&gt;"; break;
      case '\'': r += "&apos;"; break;
      case '"': r += "&quot;"; break;
      default: r += c;
    }
  }
  return r;
}

inline std::string fmt(const char* format, double a) {
  char buf[64];
  std::snprintf(buf, sizeof buf, format, a);
  return buf;
}

inline std::string num(double x) { return fmt("%.2f", x); }

// Tick values for [lo, hi]: multiples of 1, 2 or 5 times a power of ten, about `count` of them.
inline std::vector<double> ticks(double lo, double hi, int count = 5) {
  std::vector<double> r;
  if (!(hi > lo) || !std::isfinite(lo) || !std::isfinite(hi)) return r;
  const double raw = (hi - lo) / count;
  const double p10 = std::pow(10.0, std::floor(std::log10(raw)));
  double step = p10;
  for (double m : {1.0, 2.0, 5.0, 10.0})
    if (m * p10 >= raw) { step = m * p10; break; }
  for (double x = std::ceil(lo / step) * step; x <= hi + 1e-9 * step; x += step)
    r.push_back(std::abs(x) < 1e-9 * step ? 0.0 : x);
  return r;
}

// The indices drawn of a curve of n points: about 2000, always the first and the last.
inline std::vector<std::size_t> sample(std::size_t n) {
  std::vector<std::size_t> idx;
  const std::size_t step = std::max<std::size_t>(1, n / 2000);
  for (std::size_t j = 0; j < n; j += step) idx.push_back(j);
  if (n > 0 && idx.back() != n - 1) idx.push_back(n - 1);
  return idx;
}

// Lower and upper bound of every finite value, widened when (nearly) empty.
inline void range(const std::vector<const std::vector<double>*>& values, double& lo,
                  double& hi, bool include_zero) {
  lo = include_zero ? 0 : INFINITY;
  hi = include_zero ? 0 : -INFINITY;
  for (const auto* v : values)
    for (double x : *v)
      if (std::isfinite(x)) { lo = std::min(lo, x); hi = std::max(hi, x); }
  if (!(lo <= hi)) { lo = 0; hi = 0; }
  const double pad = (hi - lo) < 1e-12 ? std::max(1.0, std::abs(hi)) * 0.5 : (hi - lo) * 0.04;
  lo -= pad;
  hi += pad;
}

}  // namespace detail

// The SVG document of `fig`.
inline std::string render(const Figure& fig) {
  using detail::escape;
  using detail::num;
  const std::size_t cols = std::max<std::size_t>(1, fig.columns);
  const double W = cols == 1 ? 760 : 520, H = 170, L = 62, R = 16, T = 26, B = 26;  // time panel
  const double XY = 560;                                                             // x-y panel
  const std::size_t rows = (fig.panels.size() + cols - 1) / cols;
  const double top = fig.title.empty() ? 0 : 30;
  const double width = std::max(W * static_cast<double>(cols), XY);
  const double height = top + H * static_cast<double>(rows) + XY * static_cast<double>(fig.xy.size());
  std::string s;
  s += "<svg xmlns='http://www.w3.org/2000/svg' width='" + num(width) + "' height='" +
       num(height) + "' font-family='sans-serif' font-size='11'>\n";
  s += "<rect width='100%' height='100%' fill='white'/>\n";
  if (!fig.title.empty())
    s += "<text x='8' y='20' font-size='15' font-weight='bold'>" + escape(fig.title) + "</text>\n";

  const double t0 = fig.t.empty() ? 0 : fig.t.front();
  const double t1 = fig.t.empty() ? 1 : std::max(fig.t.back(), t0 + 1e-9);
  const auto time_idx = detail::sample(fig.t.size());
  for (std::size_t i = 0; i < fig.panels.size(); ++i) {
    const Panel& p = fig.panels[i];
    const double x0 = W * static_cast<double>(i % cols);
    const double y0 = top + H * static_cast<double>(i / cols);
    std::vector<const std::vector<double>*> values;
    for (const auto& ser : p.series) values.push_back(&ser.y);
    double lo, hi;
    detail::range(values, lo, hi, p.include_zero);
    auto X = [&](double x) { return x0 + L + (x - t0) / (t1 - t0) * (W - L - R); };
    auto Y = [&](double y) { return y0 + T + (hi - y) / (hi - lo) * (H - T - B); };
    s += "<g class='panel time-panel' data-title='" + escape(p.title) + "'>\n";
    s += "<text x='" + num(x0 + L) + "' y='" + num(y0 + 16) + "' font-weight='bold'>" +
         escape(p.title) + "</text>\n";
    s += "<rect x='" + num(x0 + L) + "' y='" + num(y0 + T) + "' width='" + num(W - L - R) +
         "' height='" + num(H - T - B) + "' fill='none' stroke='#999'/>\n";
    // gridlines with their values: the value axis, and time (in s) below the panel
    for (double v : detail::ticks(lo, hi)) {
      s += "<line class='grid' x1='" + num(x0 + L) + "' y1='" + num(Y(v)) + "' x2='" + num(x0 + W - R) +
           "' y2='" + num(Y(v)) + "' stroke='" + (v == 0 ? "#bbb" : "#eee") + "'/>";
      s += "<text class='tick' x='" + num(x0 + L - 4) + "' y='" + num(Y(v) + 3.5) +
           "' text-anchor='end' font-size='9'>" + detail::fmt("%.4g", v) + "</text>\n";
    }
    for (double v : detail::ticks(t0, t1, 8)) {
      s += "<line class='grid' x1='" + num(X(v)) + "' y1='" + num(y0 + T) + "' x2='" + num(X(v)) +
           "' y2='" + num(y0 + H - B) + "' stroke='#eee'/>";
      s += "<text class='tick' x='" + num(X(v)) + "' y='" + num(y0 + H - 14) +
           "' text-anchor='middle' font-size='9'>" + detail::fmt("%.4g", v) + "</text>\n";
    }
    s += "<text x='" + num(x0 + W - R) + "' y='" + num(y0 + H - 3) + "' text-anchor='end' font-size='9'>t [s]</text>\n";
    for (const Marker& m : fig.markers) {
      if (!(m.t >= t0 && m.t <= t1)) continue;
      s += "<line class='marker' x1='" + num(X(m.t)) + "' y1='" + num(y0 + T) + "' x2='" +
           num(X(m.t)) + "' y2='" + num(y0 + H - B) + "' stroke='" + m.color +
           "' stroke-dasharray='4 3'/>\n";
      const bool near_right = X(m.t) > x0 + W - R - 50;
      if (i < cols && !m.label.empty())
        s += "<text x='" + num(X(m.t) + (near_right ? -3 : 3)) + "' text-anchor='" +
             (near_right ? "end" : "start") + "' y='" +
             num(m.label_at_bottom ? y0 + H - B - 4 : y0 + T + 10) + "' fill='" + m.color +
             "' font-size='9'>" + escape(m.label) + "</text>\n";
    }
    double legend_x = x0 + L + 8 + 7.0 * static_cast<double>(p.title.size());
    for (std::size_t k = 0, curve = 0; k < p.series.size(); ++k) {
      const Series& ser = p.series[k];
      if (ser.limit) {
        s += "<polyline class='limit' fill='none' stroke='#999' stroke-width='1' stroke-dasharray='6 3' points='";
        for (std::size_t j : time_idx)
          if (j < ser.y.size() && std::isfinite(ser.y[j]))
            s += num(X(fig.t[j])) + "," + num(Y(ser.y[j])) + " ";
        s += "'/>\n";
        if (!ser.label.empty() && !ser.y.empty() && std::isfinite(ser.y.back()))
          s += "<text class='limit-label' x='" + num(x0 + W - R - 3) + "' y='" +
               num(Y(ser.y.back()) + (ser.y.back() >= 0 ? -3 : 10)) +
               "' text-anchor='end' fill='#777' font-size='9'>" + escape(ser.label) + "</text>\n";
        continue;
      }
      const char* color = detail::kColors[curve++ % 6];
      s += "<polyline fill='none' stroke='" + std::string(color) +
           "' stroke-width='1.5' points='";
      for (std::size_t j : time_idx)
        if (j < ser.y.size() && std::isfinite(ser.y[j]))
          s += num(X(fig.t[j])) + "," + num(Y(ser.y[j])) + " ";
      s += "'/>\n";
      if (!ser.label.empty()) {
        s += "<text x='" + num(legend_x) + "' y='" + num(y0 + 16) + "' fill='" + color + "'>" +
             escape(ser.label) + "</text>\n";
        legend_x += 12 + 6.5 * static_cast<double>(ser.label.size());
      }
    }
    s += "</g>\n";
  }

  for (std::size_t i = 0; i < fig.xy.size(); ++i) {
    const XYPanel& p = fig.xy[i];
    const double x0 = (width - XY) / 2;
    const double y0 = top + H * static_cast<double>(rows) + XY * static_cast<double>(i);
    std::vector<const std::vector<double>*> xs, ys;
    std::vector<double> px, py;
    for (const auto& q : p.points) { px.push_back(q.x); py.push_back(q.y); }
    xs.push_back(&px);
    ys.push_back(&py);
    for (const auto& path : p.paths) { xs.push_back(&path.x); ys.push_back(&path.y); }
    double xlo, xhi, ylo, yhi;
    detail::range(xs, xlo, xhi, false);
    detail::range(ys, ylo, yhi, false);
    // equal scales: widen the narrower range
    const double side = XY - L - R - 10;
    const double scale = std::min(side / (xhi - xlo), side / (yhi - ylo));
    const double xc = (xlo + xhi) / 2, yc = (ylo + yhi) / 2;
    const double cx = x0 + L + side / 2, cy = y0 + T + side / 2;
    auto X = [&](double x) { return cx + (x - xc) * scale; };
    auto Y = [&](double y) { return cy - (y - yc) * scale; };
    const double half = side / 2 / scale;
    s += "<g class='panel xy-panel' data-title='" + escape(p.title) + "'>\n";
    s += "<text x='" + num(x0 + L) + "' y='" + num(y0 + 16) + "' font-weight='bold'>" +
         escape(p.title) + "</text>\n";
    s += "<rect x='" + num(x0 + L) + "' y='" + num(y0 + T) + "' width='" + num(side) +
         "' height='" + num(side) + "' fill='none' stroke='#999'/>\n";
    s += "<text x='" + num(x0 + L) + "' y='" + num(y0 + T + side + 14) + "'>" +
         detail::fmt("%.4g", xc - half) + "</text><text x='" + num(x0 + L + side) + "' y='" +
         num(y0 + T + side + 14) + "' text-anchor='end'>" + detail::fmt("%.4g", xc + half) +
         "</text><text x='" + num(x0 + L + side / 2) + "' y='" + num(y0 + T + side + 14) +
         "' text-anchor='middle'>" + escape(p.x_label) + "</text>\n";
    s += "<text x='" + num(x0 + L - 4) + "' y='" + num(y0 + T + 9) + "' text-anchor='end'>" +
         detail::fmt("%.4g", yc + half) + "</text><text x='" + num(x0 + L - 4) + "' y='" +
         num(y0 + T + side) + "' text-anchor='end'>" + detail::fmt("%.4g", yc - half) +
         "</text><text x='" + num(x0 + L - 4) + "' y='" + num(y0 + T + side / 2) +
         "' text-anchor='end'>" + escape(p.y_label) + "</text>\n";
    double legend_x = x0 + L + 8 + 7.0 * static_cast<double>(p.title.size());
    for (std::size_t k = 0; k < p.paths.size(); ++k) {
      const Path& path = p.paths[k];
      const char* color = detail::kColors[k % 6];
      s += "<polyline fill='none' stroke='" + std::string(color) +
           "' stroke-width='1.5' points='";
      for (std::size_t j : detail::sample(std::min(path.x.size(), path.y.size())))
        if (std::isfinite(path.x[j]) && std::isfinite(path.y[j]))
          s += num(X(path.x[j])) + "," + num(Y(path.y[j])) + " ";
      s += "'/>\n";
      if (!path.label.empty()) {
        s += "<text x='" + num(legend_x) + "' y='" + num(y0 + 16) + "' fill='" + color + "'>" +
             escape(path.label) + "</text>\n";
        legend_x += 12 + 6.5 * static_cast<double>(path.label.size());
      }
    }
    for (const Point& q : p.points) {
      s += "<circle class='point' cx='" + num(X(q.x)) + "' cy='" + num(Y(q.y)) +
           "' r='3.5' fill='none' stroke='" + q.color + "'/>";
      if (!q.label.empty())
        s += "<text x='" + num(X(q.x) + 6) + "' y='" + num(Y(q.y) - 6) + "' fill='" + q.color +
             "' font-size='10'>" + escape(q.label) + "</text>";
      s += "\n";
    }
    s += "</g>\n";
  }
  s += "</svg>\n";
  return s;
}

// Write render(fig) to `path`; false when the file cannot be written.
inline bool write_svg(const std::string& path, const Figure& fig) {
  std::ofstream f(path, std::ios::binary | std::ios::trunc);
  if (!f) return false;
  f << render(fig);
  f.close();
  return static_cast<bool>(f);
}

// Stacked time panels, one column.
inline bool write_svg(const std::string& path, const std::vector<double>& t,
                      const std::vector<Panel>& panels) {
  Figure fig;
  fig.t = t;
  fig.panels = panels;
  return write_svg(path, fig);
}

}  // namespace otg::svg
