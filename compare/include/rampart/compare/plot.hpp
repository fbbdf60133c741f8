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

struct PlotSeries {
  std::string label;  // empty: not in the legend
  std::vector<double> x, y;
  Colour colour;
  double width = 1.5;  // pt
  bool dashed = false;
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
};

// Writes STEM.png, STEM.pdf and STEM.svg; throws OutputError naming the
// file when cairo cannot write it. Each file is written to a temporary
// name and renamed, like every rampart output.
void write_plot(const Plot& plot, const std::filesystem::path& stem);

// The SVG alone, as text (for embedding in a report).
std::string plot_svg(const Plot& plot);

}  // namespace rampart::compare
