// VTK XML output for ParaView (docs/user-guide.md, "ParaView files"):
// PolyData files (.vtp) of points, polygons and lines with per-cell arrays
// and field data, and the collection (.pvd) that indexes such files by
// time. Written by hand, so the build needs no VTK library.
//
// A .vtp file is format version 1.0 with header_type UInt64, little-endian,
// every bulk array in one raw appended block (each array its 8-byte byte
// count, then its bytes): points as Float32 (three components, z = 0 for
// the plane), connectivity and offsets as Int32, cell arrays as Float64 or
// Int32, field data as ASCII Float64. Raw appended data is what VTK's own
// writers produce by default; it costs no encoding and reads back exactly.
#pragma once

#include <cstdint>
#include <filesystem>
#include <span>
#include <string>
#include <string_view>
#include <vector>

namespace rampart::compare::vtk {

class PolyData {
 public:
  // Appends a point (m) and returns its index.
  std::int32_t add_point(double x, double y, double z = 0.0);
  // A polygon over points already added, counter-clockwise seen from +z.
  void add_polygon(std::span<const std::int32_t> points);
  // A line cell from point a to point b.
  void add_line(std::int32_t a, std::int32_t b);

  std::size_t points() const { return xyz_.size() / 3; }
  std::size_t cells() const { return cell_is_line_.size(); }
  std::size_t lines() const { return line_count_; }
  std::size_t polygons() const { return cells() - line_count_; }

  // A per-cell array: `components` values per cell (1 a scalar, 3 a
  // vector, 9 a 3 x 3 tensor row by row), in the order the cells were
  // added; serialise() puts them in VTK's order (lines, then polygons).
  void add_cell_data(std::string name, int components,
                     std::vector<double> values);
  void add_cell_data(std::string name, std::vector<std::int32_t> values);
  // A one-value array describing the whole file (the d/H, the time).
  void add_field_data(std::string name, double value);

  // The whole file. Throws std::logic_error when an array's length is not
  // its components times the cell count.
  std::string serialise() const;

 private:
  struct CellArray {
    std::string name;
    int components = 1;
    bool integer = false;
    std::vector<double> reals;
    std::vector<std::int32_t> integers;
  };
  std::vector<float> xyz_;
  std::vector<std::int32_t> line_points_, polygon_points_;
  std::vector<std::int32_t> line_ends_, polygon_ends_;
  std::vector<bool> cell_is_line_;  // per cell, in the order added
  std::size_t line_count_ = 0;
  std::vector<CellArray> cell_arrays_;
  std::vector<std::pair<std::string, double>> field_data_;
};

// One file of a collection. ParaView's PVD reader shows every entry of the
// same timestep together, one block per `part`, named `name`.
struct CollectionEntry {
  double timestep = 0.0;
  int part = 0;
  std::string name;  // the block's name (e.g. "particles")
  std::string file;  // relative to the .pvd file
};

// The .pvd file; `comment` (plain text, no "--") says what the timestep is.
std::string collection_xml(std::span<const CollectionEntry> entries,
                           std::string_view comment);

// Both written atomically (write_file_atomic: core/output.hpp).
void write_polydata(const std::filesystem::path& path, const PolyData& data);
void write_collection(const std::filesystem::path& path,
                      std::span<const CollectionEntry> entries,
                      std::string_view comment);

}  // namespace rampart::compare::vtk
