// Line charts drawn with cairo and written as PNG, PDF and SVG: series of
// points, horizontal reference lines, markers, axis labels and a legend.
// Enough for the comparison figures; not a general plotting library.
#pragma once

#include <filesystem>
#include <string>
#include <vector>

namespace rampart::compare {

struct Colour {
  double r = 0, g = 0, b = 0;
};

enum class Marker { kNone, kDisc, kSquare, kRing, kTriangle };

struct PlotSeries {
  std::string label;  // empty: not in the legend
  std::vector<double> x, y;
  // Optional vertical error bars (e.g. a 95 % confidence interval): the
  // bar of point i runs from y_low[i] to y_high[i]; empty: none. With
  // `band` they are drawn as one shaded area between the two curves.
  std::vector<double> y_low, y_high;
  bool band = false;
  Colour colour;
  double width = 1.5;  // pt
  bool dashed = false;
  bool line = true;  // false: markers only
  Marker marker = Marker::kNone;
};

// A horizontal line across the whole x range, labelled at its right end.
struct PlotLevel {
  std::string label;
  double y = 0;
  Colour colour;
  bool dashed = true;
};

// A vertical line (e.g. the serviceability limit d/H = 0.5 %).
struct PlotMark {
  std::string label;
  double x = 0;
  Colour colour;
};

// A labelled point (e.g. the peak).
struct PlotPoint {
  std::string label;
  double x = 0, y = 0;
  Colour colour;
};

struct Plot {
  std::string title, x_label, y_label;
  std::vector<PlotSeries> series;
  std::vector<PlotLevel> levels;
  std::vector<PlotMark> marks;
  std::vector<PlotPoint> points;
  double width = 720, height = 450;  // pt (PDF, SVG) or px (PNG)
  bool y_from_zero = true;
  bool x_from_zero = false;
  bool x_log = false;        // logarithmic x axis (x > 0; x_from_zero ignored)
  bool legend_left = false;  // legend in the top left corner
};

// Writes STEM.png, STEM.pdf and STEM.svg; throws OutputError naming the
// file when cairo cannot write it. Each file is written to a temporary
// name and renamed, like every rampart output.
void write_plot(const Plot& plot, const std::filesystem::path& stem);

// The SVG alone, as text (for embedding in a report).
std::string plot_svg(const Plot& plot);

}  // namespace rampart::compare
