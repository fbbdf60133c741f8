#include "rampart/compare/figures/plot.hpp"

#include <cairo.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>
#include <string>
#include <utility>
#include <vector>

#include "figures/cairo_render.hpp"

namespace rampart::compare {
namespace {

struct Range {
  double lo = std::numeric_limits<double>::max();
  double hi = -std::numeric_limits<double>::max();
  void add(double v) {
    if (!std::isfinite(v)) return;
    lo = std::min(lo, v);
    hi = std::max(hi, v);
  }
  bool empty() const { return lo > hi; }
};

// Tick spacing of 1, 2 or 5 times a power of ten giving about 6 ticks.
double nice_step(double span) {
  if (!(span > 0)) return 1.0;
  const double raw = span / 6.0;
  const double p = std::pow(10.0, std::floor(std::log10(raw)));
  for (double m : {1.0, 2.0, 5.0})
    if (m * p >= raw) return m * p;
  return 10.0 * p;
}

std::string tick_text(double v, double step) {
  char buf[32];
  const int digits =
      std::max(0, static_cast<int>(-std::floor(std::log10(step))));
  std::snprintf(buf, sizeof buf, "%.*f", digits,
                std::abs(v) < 1e-12 * step ? 0.0 : v);
  return buf;
}

void set_colour(cairo_t* cr, Colour c) {
  cairo_set_source_rgb(cr, c.r, c.g, c.b);
}

void text_at(cairo_t* cr, double x, double y, const std::string& s,
             double align_x = 0.0, double align_y = 0.0) {
  cairo_text_extents_t e;
  cairo_text_extents(cr, s.c_str(), &e);
  cairo_move_to(cr, x - align_x * e.width - e.x_bearing,
                y - align_y * e.height - e.y_bearing);
  cairo_show_text(cr, s.c_str());
}

void draw_marker(cairo_t* cr, Marker m, double x, double y) {
  const double r = 4.0;
  switch (m) {
    case Marker::kNone:
      return;
    case Marker::kDisc:
      cairo_arc(cr, x, y, r, 0, 2 * M_PI);
      cairo_fill(cr);
      return;
    case Marker::kSquare:
      cairo_rectangle(cr, x - r, y - r, 2 * r, 2 * r);
      cairo_fill(cr);
      return;
    case Marker::kRing:
      cairo_new_sub_path(cr);
      cairo_arc(cr, x, y, r, 0, 2 * M_PI);
      cairo_set_line_width(cr, 1.5);
      cairo_stroke(cr);
      return;
    case Marker::kTriangle:
      cairo_move_to(cr, x, y - 1.2 * r);
      cairo_line_to(cr, x + r, y + 0.8 * r);
      cairo_line_to(cr, x - r, y + 0.8 * r);
      cairo_close_path(cr);
      cairo_fill(cr);
      return;
  }
}

void draw(const Plot& p, cairo_t* cr) {
  const double W = p.width, H = p.height;
  // The right margin fits the widest level label.
  cairo_select_font_face(cr, "sans-serif", CAIRO_FONT_SLANT_NORMAL,
                         CAIRO_FONT_WEIGHT_NORMAL);
  cairo_set_font_size(cr, 10);
  double widest = 0;
  for (const PlotLevel& l : p.levels) {
    cairo_text_extents_t e;
    cairo_text_extents(cr, l.label.c_str(), &e);
    widest = std::max(widest, e.x_advance);
  }
  const double left = 70, top = 40, bottom = 55;
  const double right = std::clamp(widest + 16, 30.0, 0.45 * W);
  const double pw = W - left - right, ph = H - top - bottom;
  // A log x axis works in log10 x (points at x <= 0 are left out).
  auto fx = [&](double x) {
    return !p.x_log ? x : x > 0 ? std::log10(x) : -HUGE_VAL;
  };
  Range xr, yr;
  for (const PlotSeries& s : p.series) {
    for (double v : s.x) xr.add(fx(v));
    for (double v : s.y) yr.add(v);
  }
  // Error bars widen the range by at most half the data's span (a 95 %
  // interval from two seeds can be ten times its mean's spread); longer
  // bars are cut at the frame.
  if (!yr.empty()) {
    const double reach = 0.5 * std::max(yr.hi - yr.lo, 0.1 * std::abs(yr.hi));
    const Range data = yr;
    for (const PlotSeries& s : p.series) {
      for (double v : s.y_low)
        yr.add(std::max({v, data.lo - reach,
                         p.y_from_zero && data.lo >= 0 ? 0.0 : -HUGE_VAL}));
      for (double v : s.y_high) yr.add(std::min(v, data.hi + reach));
    }
  }
  for (const PlotLevel& l : p.levels) yr.add(l.y);
  for (const PlotMark& m : p.marks) xr.add(fx(m.x));
  for (const PlotPoint& q : p.points) {
    xr.add(fx(q.x));
    yr.add(q.y);
  }
  if (xr.empty()) xr = {0, 1};
  if (yr.empty()) yr = {0, 1};
  if (p.y_from_zero) yr.lo = std::min(yr.lo, 0.0);
  if (p.x_from_zero && !p.x_log) xr.lo = std::min(xr.lo, 0.0);
  if (xr.hi == xr.lo) xr.hi = xr.lo + 1;
  if (yr.hi == yr.lo) yr.hi = yr.lo + 1;
  const double xs = p.x_log ? 1.0 : nice_step(xr.hi - xr.lo),
               ys = nice_step(yr.hi - yr.lo);
  const double x0 = std::floor(xr.lo / xs) * xs,
               x1 = std::ceil(xr.hi / xs) * xs;
  const double y0 = std::floor(yr.lo / ys) * ys,
               y1 = std::ceil(yr.hi / ys) * ys;
  auto X = [&](double x) { return left + (fx(x) - x0) / (x1 - x0) * pw; };
  auto Y = [&](double y) { return top + (y1 - y) / (y1 - y0) * ph; };

  cairo_set_source_rgb(cr, 1, 1, 1);
  cairo_paint(cr);
  cairo_select_font_face(cr, "sans-serif", CAIRO_FONT_SLANT_NORMAL,
                         CAIRO_FONT_WEIGHT_NORMAL);
  cairo_set_font_size(cr, 11);
  // Grid and ticks.
  cairo_set_line_width(cr, 0.5);
  // Ticks at x (log: at the decades, and at 2 and 5 times them when the
  // axis spans fewer than three decades).
  std::vector<std::pair<double, std::string>> x_ticks;
  for (double x = x0; x <= x1 + 1e-9 * xs; x += xs) {
    if (!p.x_log) {
      x_ticks.emplace_back(x, tick_text(x, xs));
      continue;
    }
    const double decade = std::pow(10.0, std::round(x));
    for (double m : {1.0, 2.0, 5.0}) {
      if (m > 1.0 && (x1 - x0 >= 3.0 || x >= x1 - 1e-9)) break;
      const double v = m * decade;
      x_ticks.emplace_back(v, tick_text(v, std::min(1.0, decade)));
    }
  }
  for (const auto& [x, label] : x_ticks) {
    cairo_set_source_rgb(cr, 0.88, 0.88, 0.88);
    cairo_move_to(cr, X(x), top);
    cairo_line_to(cr, X(x), top + ph);
    cairo_stroke(cr);
    cairo_set_source_rgb(cr, 0.2, 0.2, 0.2);
    text_at(cr, X(x), top + ph + 6, label, 0.5, 0.0);
  }
  for (double y = y0; y <= y1 + 1e-9 * ys; y += ys) {
    cairo_set_source_rgb(cr, 0.88, 0.88, 0.88);
    cairo_move_to(cr, left, Y(y));
    cairo_line_to(cr, left + pw, Y(y));
    cairo_stroke(cr);
    cairo_set_source_rgb(cr, 0.2, 0.2, 0.2);
    text_at(cr, left - 6, Y(y), tick_text(y, ys), 1.0, 0.5);
  }
  cairo_set_source_rgb(cr, 0, 0, 0);
  cairo_set_line_width(cr, 1.0);
  cairo_rectangle(cr, left, top, pw, ph);
  cairo_stroke(cr);
  cairo_set_font_size(cr, 12);
  text_at(cr, left + pw / 2, H - 18, p.x_label, 0.5, 0.5);
  cairo_save(cr);
  cairo_translate(cr, 18, top + ph / 2);
  cairo_rotate(cr, -M_PI / 2);
  text_at(cr, 0, 0, p.y_label, 0.5, 0.5);
  cairo_restore(cr);
  cairo_set_font_size(cr, 13);
  text_at(cr, left + pw / 2, 18, p.title, 0.5, 0.5);

  // Data, clipped to the plot area.
  cairo_save(cr);
  cairo_rectangle(cr, left, top, pw, ph);
  cairo_clip(cr);
  const double dash[] = {6.0, 4.0};
  for (const PlotMark& m : p.marks) {
    set_colour(cr, m.colour);
    cairo_set_line_width(cr, 1.0);
    cairo_set_dash(cr, dash, 2, 0);
    cairo_move_to(cr, X(m.x), top);
    cairo_line_to(cr, X(m.x), top + ph);
    cairo_stroke(cr);
  }
  for (const PlotLevel& l : p.levels) {
    set_colour(cr, l.colour);
    cairo_set_line_width(cr, 1.2);
    cairo_set_dash(cr, dash, l.dashed ? 2 : 0, 0);
    cairo_move_to(cr, left, Y(l.y));
    cairo_line_to(cr, left + pw, Y(l.y));
    cairo_stroke(cr);
  }
  for (const PlotSeries& s : p.series) {
    set_colour(cr, s.colour);
    cairo_set_line_width(cr, 1.0);
    cairo_set_dash(cr, nullptr, 0, 0);
    for (std::size_t i = 0;
         i < s.x.size() && i < s.y_low.size() && i < s.y_high.size(); ++i) {
      if (!std::isfinite(s.x[i]) || !std::isfinite(s.y_low[i]) ||
          !std::isfinite(s.y_high[i]))
        continue;
      const double x = X(s.x[i]);
      cairo_move_to(cr, x, Y(s.y_low[i]));
      cairo_line_to(cr, x, Y(s.y_high[i]));
      cairo_move_to(cr, x - 3, Y(s.y_low[i]));
      cairo_line_to(cr, x + 3, Y(s.y_low[i]));
      cairo_move_to(cr, x - 3, Y(s.y_high[i]));
      cairo_line_to(cr, x + 3, Y(s.y_high[i]));
      cairo_stroke(cr);
    }
    for (std::size_t i = 0; i < s.x.size() && i < s.y.size(); ++i)
      if (std::isfinite(s.x[i]) && std::isfinite(s.y[i]))
        draw_marker(cr, s.marker, X(s.x[i]), Y(s.y[i]));
    if (!s.line) continue;
    cairo_set_line_width(cr, s.width);
    cairo_set_dash(cr, dash, s.dashed ? 2 : 0, 0);
    bool pen = false;
    for (std::size_t i = 0; i < s.x.size() && i < s.y.size(); ++i) {
      if (!std::isfinite(s.x[i]) || !std::isfinite(s.y[i])) {
        pen = false;
        continue;
      }
      if (pen)
        cairo_line_to(cr, X(s.x[i]), Y(s.y[i]));
      else
        cairo_move_to(cr, X(s.x[i]), Y(s.y[i]));
      pen = true;
    }
    cairo_stroke(cr);
  }
  cairo_set_dash(cr, nullptr, 0, 0);
  for (const PlotPoint& q : p.points) {
    set_colour(cr, q.colour);
    cairo_arc(cr, X(q.x), Y(q.y), 4, 0, 2 * M_PI);
    cairo_fill(cr);
  }
  cairo_restore(cr);

  // Labels of levels, marks and points outside or beside the data.
  cairo_set_font_size(cr, 10);
  // Level labels at their line, pushed apart so none overlaps (12 px).
  std::vector<std::pair<double, const PlotLevel*>> labels;
  for (const PlotLevel& l : p.levels) labels.push_back({Y(l.y), &l});
  std::sort(labels.begin(), labels.end(),
            [](const auto& a, const auto& b) { return a.first < b.first; });
  for (std::size_t i = 1; i < labels.size(); ++i)
    labels[i].first = std::max(labels[i].first, labels[i - 1].first + 12.0);
  for (const auto& [y, l] : labels) {
    set_colour(cr, l->colour);
    text_at(cr, left + pw + 6, y, l->label, 0.0, 0.5);
  }
  for (const PlotMark& m : p.marks) {
    set_colour(cr, m.colour);
    text_at(cr, X(m.x) + 3, top + 4, m.label, 0.0, 0.0);
  }
  for (const PlotPoint& q : p.points) {
    set_colour(cr, q.colour);
    text_at(cr, X(q.x) + 6, Y(q.y) - 6, q.label, 0.0, 1.0);
  }
  // Legend of the series, top right inside the plot.
  double ly = top + 10;
  double widest_label = 0;
  for (const PlotSeries& s : p.series) {
    cairo_text_extents_t e;
    cairo_text_extents(cr, s.label.c_str(), &e);
    widest_label = std::max(widest_label, e.x_advance);
  }
  const double lx =
      p.legend_left ? left + 10 : left + pw - 35 - std::max(85.0, widest_label);
  int entries = 0;
  for (const PlotSeries& s : p.series) entries += s.label.empty() ? 0 : 1;
  if (entries > 0) {
    cairo_set_source_rgba(cr, 1, 1, 1, 0.85);
    cairo_rectangle(cr, lx - 5, ly - 8, 35 + widest_label, 15.0 * entries + 2);
    cairo_fill(cr);
  }
  for (const PlotSeries& s : p.series) {
    if (s.label.empty()) continue;
    set_colour(cr, s.colour);
    if (s.line) {
      cairo_set_line_width(cr, s.width);
      cairo_set_dash(cr, dash, s.dashed ? 2 : 0, 0);
      cairo_move_to(cr, lx, ly);
      cairo_line_to(cr, lx + 20, ly);
      cairo_stroke(cr);
      cairo_set_dash(cr, nullptr, 0, 0);
    }
    draw_marker(cr, s.marker, lx + 10, ly);
    cairo_set_source_rgb(cr, 0, 0, 0);
    text_at(cr, lx + 25, ly, s.label, 0.0, 0.5);
    ly += 15;
  }
}

}  // namespace

std::string plot_svg(const Plot& plot) {
  return render_cairo("svg", plot.width, plot.height,
                      [&](cairo_t* cr) { draw(plot, cr); });
}

void write_plot(const Plot& plot, const std::filesystem::path& stem) {
  write_cairo_figure(stem, plot.width, plot.height,
                     [&](cairo_t* cr) { draw(plot, cr); });
}

}  // namespace rampart::compare
