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

// Dash pattern of dashed lines, pt on and off.
constexpr double kDash[] = {6.0, 4.0};

// The plot area on the page and the axis ranges it shows, rounded out to
// whole ticks; maps data to page coordinates.
struct Frame {
  double left = 0, top = 0, pw = 0, ph = 0;  // plot area, pt
  double xs = 1, ys = 1;                     // tick steps (log: decades)
  double x0 = 0, x1 = 1, y0 = 0, y1 = 1;     // axis ranges (log: log10 x)
  bool x_log = false;

  // A log x axis works in log10 x (points at x <= 0 are left out).
  double fx(double x) const {
    return !x_log ? x : x > 0 ? std::log10(x) : -HUGE_VAL;
  }
  double X(double x) const { return left + (fx(x) - x0) / (x1 - x0) * pw; }
  double Y(double y) const { return top + (y1 - y) / (y1 - y0) * ph; }
};

// The ranges of everything drawn, before rounding to ticks.
void data_ranges(const Plot& p, const Frame& f, Range* xr, Range* yr) {
  for (const PlotSeries& s : p.series) {
    for (double v : s.x) xr->add(f.fx(v));
    for (double v : s.y) yr->add(v);
  }
  // Error bars widen the range by at most half the data's span (a 95 %
  // interval from two seeds can be ten times its mean's spread); longer
  // bars are cut at the frame.
  if (!yr->empty()) {
    const double reach =
        0.5 * std::max(yr->hi - yr->lo, 0.1 * std::abs(yr->hi));
    const Range data = *yr;
    for (const PlotSeries& s : p.series) {
      for (double v : s.y_low)
        yr->add(std::max({v, data.lo - reach,
                          p.y_from_zero && data.lo >= 0 ? 0.0 : -HUGE_VAL}));
      for (double v : s.y_high) yr->add(std::min(v, data.hi + reach));
    }
  }
  for (const PlotLevel& l : p.levels) yr->add(l.y);
  for (const PlotMark& m : p.marks) xr->add(f.fx(m.x));
  for (const PlotPoint& q : p.points) {
    xr->add(f.fx(q.x));
    yr->add(q.y);
  }
}

Frame layout(const Plot& p, cairo_t* cr) {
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
  Frame f;
  f.left = 70;
  f.top = 40;
  const double bottom = 55;
  const double right = std::clamp(widest + 16, 30.0, 0.45 * W);
  f.pw = W - f.left - right;
  f.ph = H - f.top - bottom;
  f.x_log = p.x_log;
  Range xr, yr;
  data_ranges(p, f, &xr, &yr);
  if (xr.empty()) xr = {0, 1};
  if (yr.empty()) yr = {0, 1};
  if (p.y_from_zero) yr.lo = std::min(yr.lo, 0.0);
  if (p.x_from_zero && !p.x_log) xr.lo = std::min(xr.lo, 0.0);
  if (xr.hi == xr.lo) xr.hi = xr.lo + 1;
  if (yr.hi == yr.lo) yr.hi = yr.lo + 1;
  f.xs = p.x_log ? 1.0 : nice_step(xr.hi - xr.lo);
  f.ys = nice_step(yr.hi - yr.lo);
  f.x0 = std::floor(xr.lo / f.xs) * f.xs;
  f.x1 = std::ceil(xr.hi / f.xs) * f.xs;
  f.y0 = std::floor(yr.lo / f.ys) * f.ys;
  f.y1 = std::ceil(yr.hi / f.ys) * f.ys;
  return f;
}

// Ticks at x (log: at the decades, and at 2 and 5 times them when the axis
// spans fewer than three decades), with their labels.
std::vector<std::pair<double, std::string>> x_ticks(const Frame& f) {
  std::vector<std::pair<double, std::string>> ticks;
  for (double x = f.x0; x <= f.x1 + 1e-9 * f.xs; x += f.xs) {
    if (!f.x_log) {
      ticks.emplace_back(x, tick_text(x, f.xs));
      continue;
    }
    const double decade = std::pow(10.0, std::round(x));
    for (double m : {1.0, 2.0, 5.0}) {
      if (m > 1.0 && (f.x1 - f.x0 >= 3.0 || x >= f.x1 - 1e-9)) break;
      const double v = m * decade;
      ticks.emplace_back(v, tick_text(v, std::min(1.0, decade)));
    }
  }
  return ticks;
}

// Background, grid, ticks, frame, axis labels and title.
void draw_axes(const Plot& p, const Frame& f, cairo_t* cr) {
  cairo_set_source_rgb(cr, 1, 1, 1);
  cairo_paint(cr);
  cairo_select_font_face(cr, "sans-serif", CAIRO_FONT_SLANT_NORMAL,
                         CAIRO_FONT_WEIGHT_NORMAL);
  cairo_set_font_size(cr, 11);
  cairo_set_line_width(cr, 0.5);
  for (const auto& [x, label] : x_ticks(f)) {
    cairo_set_source_rgb(cr, 0.88, 0.88, 0.88);
    cairo_move_to(cr, f.X(x), f.top);
    cairo_line_to(cr, f.X(x), f.top + f.ph);
    cairo_stroke(cr);
    cairo_set_source_rgb(cr, 0.2, 0.2, 0.2);
    text_at(cr, f.X(x), f.top + f.ph + 6, label, 0.5, 0.0);
  }
  for (double y = f.y0; y <= f.y1 + 1e-9 * f.ys; y += f.ys) {
    cairo_set_source_rgb(cr, 0.88, 0.88, 0.88);
    cairo_move_to(cr, f.left, f.Y(y));
    cairo_line_to(cr, f.left + f.pw, f.Y(y));
    cairo_stroke(cr);
    cairo_set_source_rgb(cr, 0.2, 0.2, 0.2);
    text_at(cr, f.left - 6, f.Y(y), tick_text(y, f.ys), 1.0, 0.5);
  }
  cairo_set_source_rgb(cr, 0, 0, 0);
  cairo_set_line_width(cr, 1.0);
  cairo_rectangle(cr, f.left, f.top, f.pw, f.ph);
  cairo_stroke(cr);
  cairo_set_font_size(cr, 12);
  text_at(cr, f.left + f.pw / 2, p.height - 18, p.x_label, 0.5, 0.5);
  cairo_save(cr);
  cairo_translate(cr, 18, f.top + f.ph / 2);
  cairo_rotate(cr, -M_PI / 2);
  text_at(cr, 0, 0, p.y_label, 0.5, 0.5);
  cairo_restore(cr);
  cairo_set_font_size(cr, 13);
  text_at(cr, f.left + f.pw / 2, 18, p.title, 0.5, 0.5);
}

// The shaded area between y_low and y_high over the finite points.
void draw_band(const PlotSeries& s, const Frame& f, cairo_t* cr) {
  std::vector<std::size_t> at;
  for (std::size_t i = 0;
       i < s.x.size() && i < s.y_low.size() && i < s.y_high.size(); ++i)
    if (std::isfinite(s.x[i]) && std::isfinite(s.y_low[i]) &&
        std::isfinite(s.y_high[i]))
      at.push_back(i);
  if (at.size() < 2) return;
  cairo_set_source_rgba(cr, s.colour.r, s.colour.g, s.colour.b, 0.25);
  cairo_move_to(cr, f.X(s.x[at[0]]), f.Y(s.y_low[at[0]]));
  for (std::size_t i : at) cairo_line_to(cr, f.X(s.x[i]), f.Y(s.y_low[i]));
  for (auto i = at.rbegin(); i != at.rend(); ++i)
    cairo_line_to(cr, f.X(s.x[*i]), f.Y(s.y_high[*i]));
  cairo_close_path(cr);
  cairo_fill(cr);
}

// One series: its error bars (or band), its markers and its line (broken
// at non-finite points).
void draw_series(const PlotSeries& s, const Frame& f, cairo_t* cr) {
  if (s.band) draw_band(s, f, cr);
  set_colour(cr, s.colour);
  cairo_set_line_width(cr, 1.0);
  cairo_set_dash(cr, nullptr, 0, 0);
  for (std::size_t i = 0;
       !s.band && i < s.x.size() && i < s.y_low.size() && i < s.y_high.size();
       ++i) {
    if (!std::isfinite(s.x[i]) || !std::isfinite(s.y_low[i]) ||
        !std::isfinite(s.y_high[i]))
      continue;
    const double x = f.X(s.x[i]);
    cairo_move_to(cr, x, f.Y(s.y_low[i]));
    cairo_line_to(cr, x, f.Y(s.y_high[i]));
    cairo_move_to(cr, x - 3, f.Y(s.y_low[i]));
    cairo_line_to(cr, x + 3, f.Y(s.y_low[i]));
    cairo_move_to(cr, x - 3, f.Y(s.y_high[i]));
    cairo_line_to(cr, x + 3, f.Y(s.y_high[i]));
    cairo_stroke(cr);
  }
  for (std::size_t i = 0; i < s.x.size() && i < s.y.size(); ++i)
    if (std::isfinite(s.x[i]) && std::isfinite(s.y[i]))
      draw_marker(cr, s.marker, f.X(s.x[i]), f.Y(s.y[i]));
  if (!s.line) return;
  cairo_set_line_width(cr, s.width);
  cairo_set_dash(cr, kDash, s.dashed ? 2 : 0, 0);
  bool pen = false;
  for (std::size_t i = 0; i < s.x.size() && i < s.y.size(); ++i) {
    if (!std::isfinite(s.x[i]) || !std::isfinite(s.y[i])) {
      pen = false;
      continue;
    }
    if (pen)
      cairo_line_to(cr, f.X(s.x[i]), f.Y(s.y[i]));
    else
      cairo_move_to(cr, f.X(s.x[i]), f.Y(s.y[i]));
    pen = true;
  }
  cairo_stroke(cr);
}

// Marks, levels, series and points, clipped to the plot area.
void draw_data(const Plot& p, const Frame& f, cairo_t* cr) {
  cairo_save(cr);
  cairo_rectangle(cr, f.left, f.top, f.pw, f.ph);
  cairo_clip(cr);
  for (const PlotMark& m : p.marks) {
    set_colour(cr, m.colour);
    cairo_set_line_width(cr, 1.0);
    cairo_set_dash(cr, kDash, 2, 0);
    cairo_move_to(cr, f.X(m.x), f.top);
    cairo_line_to(cr, f.X(m.x), f.top + f.ph);
    cairo_stroke(cr);
  }
  for (const PlotLevel& l : p.levels) {
    set_colour(cr, l.colour);
    cairo_set_line_width(cr, 1.2);
    cairo_set_dash(cr, kDash, l.dashed ? 2 : 0, 0);
    cairo_move_to(cr, f.left, f.Y(l.y));
    cairo_line_to(cr, f.left + f.pw, f.Y(l.y));
    cairo_stroke(cr);
  }
  for (const PlotSeries& s : p.series) draw_series(s, f, cr);
  cairo_set_dash(cr, nullptr, 0, 0);
  for (const PlotPoint& q : p.points) {
    set_colour(cr, q.colour);
    cairo_arc(cr, f.X(q.x), f.Y(q.y), 4, 0, 2 * M_PI);
    cairo_fill(cr);
  }
  cairo_restore(cr);
}

// Labels of levels, marks and points outside or beside the data.
void draw_labels(const Plot& p, const Frame& f, cairo_t* cr) {
  cairo_set_font_size(cr, 10);
  // Level labels at their line, pushed apart so none overlaps (12 px).
  std::vector<std::pair<double, const PlotLevel*>> labels;
  for (const PlotLevel& l : p.levels) labels.push_back({f.Y(l.y), &l});
  std::sort(labels.begin(), labels.end(),
            [](const auto& a, const auto& b) { return a.first < b.first; });
  for (std::size_t i = 1; i < labels.size(); ++i)
    labels[i].first = std::max(labels[i].first, labels[i - 1].first + 12.0);
  for (const auto& [y, l] : labels) {
    set_colour(cr, l->colour);
    text_at(cr, f.left + f.pw + 6, y, l->label, 0.0, 0.5);
  }
  for (const PlotMark& m : p.marks) {
    set_colour(cr, m.colour);
    text_at(cr, f.X(m.x) + 3, f.top + 4, m.label, 0.0, 0.0);
  }
  for (const PlotPoint& q : p.points) {
    set_colour(cr, q.colour);
    text_at(cr, f.X(q.x) + 6, f.Y(q.y) - 6, q.label, 0.0, 1.0);
  }
}

// Legend of the series, top right (or left) inside the plot.
void draw_legend(const Plot& p, const Frame& f, cairo_t* cr) {
  double ly = f.top + 10;
  double widest_label = 0;
  for (const PlotSeries& s : p.series) {
    cairo_text_extents_t e;
    cairo_text_extents(cr, s.label.c_str(), &e);
    widest_label = std::max(widest_label, e.x_advance);
  }
  const double lx = p.legend_left
                        ? f.left + 10
                        : f.left + f.pw - 35 - std::max(85.0, widest_label);
  int entries = 0;
  for (const PlotSeries& s : p.series) entries += s.label.empty() ? 0 : 1;
  if (entries > 0) {
    cairo_set_source_rgba(cr, 1, 1, 1, 0.85);
    cairo_rectangle(cr, lx - 5, ly - 8, 35 + widest_label, 15.0 * entries + 2);
    cairo_fill(cr);
  }
  for (const PlotSeries& s : p.series) {
    if (s.label.empty()) continue;
    if (s.band) {
      cairo_set_source_rgba(cr, s.colour.r, s.colour.g, s.colour.b, 0.25);
      cairo_rectangle(cr, lx, ly - 5, 20, 10);
      cairo_fill(cr);
    }
    set_colour(cr, s.colour);
    if (s.line) {
      cairo_set_line_width(cr, s.width);
      cairo_set_dash(cr, kDash, s.dashed ? 2 : 0, 0);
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

void draw(const Plot& p, cairo_t* cr) {
  const Frame f = layout(p, cr);
  draw_axes(p, f, cr);
  draw_data(p, f, cr);
  draw_labels(p, f, cr);
  draw_legend(p, f, cr);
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
