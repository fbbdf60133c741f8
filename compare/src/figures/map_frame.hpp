// What every snapshot map shares: the frame from model metres to drawing
// points, robust colour scales, and the particles drawn as discs. Private
// to compare/.
#pragma once

#include <cairo.h>

#include <nlohmann/json.hpp>
#include <string>
#include <vector>

namespace rampart::compare {

// Model x to the right, y up; 1200 pt across the backfill plus a margin
// and a title line below.
struct Frame {
  double x0, y0, x1, y1, scale, margin;
  double X(double x) const { return (x - x0) * scale + margin; }
  double Y(double y) const { return (y1 - y) * scale + margin; }
  double width() const { return (x1 - x0) * scale + 2 * margin; }
  double height() const { return (y1 - y0) * scale + 2 * margin + 24; }
};

// The particles' extent plus one particle size `d`, always including the
// origin (wall toe and base).
Frame frame_of(const nlohmann::json& snapshot, double d);

// The value below which 95 % of `v` lie (0 for an empty list): colour and
// arrow scales, so a few flung particles do not wash out the rest.
double percentile95(std::vector<double> v);

// Every particle as an outlined disc of diameter d, filled white with the
// given opacity (0: outlines only).
void draw_particle_outlines(cairo_t* cr, const nlohmann::json& snapshot,
                            const Frame& f, double d, double fill_alpha);

// The base line y = 0, the title under the drawing and, at the right end
// of the title line, a length scale: a bar of a round length (1, 2 or 5
// times a power of ten metres) near a tenth of the drawing's width.
void draw_base_and_title(cairo_t* cr, const Frame& f, const std::string& title);

// One entry of a map's legend: a line (solid or dashed) or a disc.
struct MapLegendEntry {
  std::string label;
  double r = 0, g = 0, b = 0;
  enum class Mark { kLine, kDashedLine, kDisc } mark = Mark::kLine;
};

// The legend in a white box in the top right corner of the drawing.
void draw_map_legend(cairo_t* cr, const Frame& f,
                     const std::vector<MapLegendEntry>& entries);

}  // namespace rampart::compare
