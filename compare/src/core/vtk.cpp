#include "rampart/compare/core/vtk.hpp"

#include <bit>
#include <cstdint>
#include <limits>
#include <stdexcept>
#include <utility>

#include "rampart/base/text.hpp"
#include "rampart/compare/core/output.hpp"

namespace rampart::compare::vtk {
namespace {

// Little-endian whatever the host: each value's bytes, lowest first.
template <typename Word>
void put_le(std::string* out, Word word) {
  for (std::size_t i = 0; i < sizeof(Word); ++i)
    out->push_back(static_cast<char>((word >> (8 * i)) & 0xffu));
}
void put(std::string* out, float v) {
  put_le(out, std::bit_cast<std::uint32_t>(v));
}
void put(std::string* out, double v) {
  put_le(out, std::bit_cast<std::uint64_t>(v));
}
void put(std::string* out, std::int32_t v) {
  put_le(out, static_cast<std::uint32_t>(v));
}

// The appended block and the XML that points into it.
class Appended {
 public:
  // Appends one array (its UInt64 byte count, then its values) and
  // returns the DataArray element that describes it.
  template <typename T>
  std::string array(std::string_view type, std::string_view name,
                    int components, std::span<const T> values) {
    const std::size_t offset = bytes_.size();
    put_le(&bytes_, static_cast<std::uint64_t>(values.size() * sizeof(T)));
    for (const T& v : values) put(&bytes_, v);
    std::string xml = "<DataArray type=\"" + std::string(type) + "\" Name=\"" +
                      rampart::escape_markup(name) + "\"";
    if (components != 1)
      xml += " NumberOfComponents=\"" + std::to_string(components) + "\"";
    return xml + " format=\"appended\" offset=\"" + std::to_string(offset) +
           "\"/>\n";
  }
  const std::string& bytes() const { return bytes_; }

 private:
  std::string bytes_;
};

// Cell i of a list in the order added, to its place in VTK's order:
// lines first, then polygons, each in the order added.
std::vector<std::size_t> vtk_order(const std::vector<bool>& is_line,
                                   std::size_t lines) {
  std::vector<std::size_t> place(is_line.size());
  std::size_t next_line = 0, next_polygon = lines;
  for (std::size_t i = 0; i < is_line.size(); ++i)
    place[i] = is_line[i] ? next_line++ : next_polygon++;
  return place;
}

}  // namespace

std::int32_t PolyData::add_point(double x, double y, double z) {
  if (points() >=
      static_cast<std::size_t>(std::numeric_limits<std::int32_t>::max()))
    throw std::logic_error("vtk::PolyData: too many points for Int32 indices");
  for (const double v : {x, y, z}) xyz_.push_back(static_cast<float>(v));
  return static_cast<std::int32_t>(points() - 1);
}

void PolyData::add_polygon(std::span<const std::int32_t> ids) {
  polygon_points_.insert(polygon_points_.end(), ids.begin(), ids.end());
  polygon_ends_.push_back(static_cast<std::int32_t>(polygon_points_.size()));
  cell_is_line_.push_back(false);
}

void PolyData::add_line(std::int32_t a, std::int32_t b) {
  line_points_.push_back(a);
  line_points_.push_back(b);
  line_ends_.push_back(static_cast<std::int32_t>(line_points_.size()));
  cell_is_line_.push_back(true);
  ++line_count_;
}

void PolyData::add_cell_data(std::string name, int components,
                             std::vector<double> values) {
  CellArray a;
  a.name = std::move(name);
  a.components = components;
  a.reals = std::move(values);
  cell_arrays_.push_back(std::move(a));
}

void PolyData::add_cell_data(std::string name,
                             std::vector<std::int32_t> values) {
  CellArray a;
  a.name = std::move(name);
  a.integer = true;
  a.integers = std::move(values);
  cell_arrays_.push_back(std::move(a));
}

void PolyData::add_field_data(std::string name, double value) {
  field_data_.emplace_back(std::move(name), value);
}

std::string PolyData::serialise() const {
  const std::vector<std::size_t> place = vtk_order(cell_is_line_, line_count_);
  Appended data;
  std::string xml =
      "<?xml version=\"1.0\"?>\n"
      "<VTKFile type=\"PolyData\" version=\"1.0\" byte_order=\"LittleEndian\" "
      "header_type=\"UInt64\">\n"
      "<PolyData>\n";
  if (!field_data_.empty()) {
    xml += "<FieldData>\n";
    for (const auto& [name, value] : field_data_)
      xml += "<DataArray type=\"Float64\" Name=\"" +
             rampart::escape_markup(name) +
             "\" NumberOfTuples=\"1\" format=\"ascii\">" +
             format_number(value) + "</DataArray>\n";
    xml += "</FieldData>\n";
  }
  xml += "<Piece NumberOfPoints=\"" + std::to_string(points()) +
         "\" NumberOfVerts=\"0\" NumberOfLines=\"" + std::to_string(lines()) +
         "\" NumberOfStrips=\"0\" NumberOfPolys=\"" +
         std::to_string(polygons()) + "\">\n";
  xml += "<Points>\n" + data.array<float>("Float32", "Points", 3, xyz_) +
         "</Points>\n";
  const auto cells_of = [&](const char* tag,
                            const std::vector<std::int32_t>& ids,
                            const std::vector<std::int32_t>& ends) {
    if (ends.empty()) return;
    xml += std::string("<") + tag + ">\n" +
           data.array<std::int32_t>("Int32", "connectivity", 1, ids) +
           data.array<std::int32_t>("Int32", "offsets", 1, ends) + "</" + tag +
           ">\n";
  };
  cells_of("Lines", line_points_, line_ends_);
  cells_of("Polys", polygon_points_, polygon_ends_);
  if (!cell_arrays_.empty()) {
    xml += "<CellData>\n";
    for (const CellArray& a : cell_arrays_) {
      const std::size_t n = a.integer ? a.integers.size() : a.reals.size();
      const auto k = static_cast<std::size_t>(a.components);
      if (a.components < 1 || n != k * cells())
        throw std::logic_error("vtk::PolyData: cell array '" + a.name +
                               "' has " + std::to_string(n) + " values for " +
                               std::to_string(cells()) + " cells of " +
                               std::to_string(a.components) + " components");
      if (a.integer) {
        std::vector<std::int32_t> v(n);
        for (std::size_t i = 0; i < cells(); ++i) v[place[i]] = a.integers[i];
        xml += data.array<std::int32_t>("Int32", a.name, 1, v);
      } else {
        std::vector<double> v(n);
        for (std::size_t i = 0; i < cells(); ++i)
          for (std::size_t c = 0; c < k; ++c)
            v[place[i] * k + c] = a.reals[i * k + c];
        xml += data.array<double>("Float64", a.name, a.components, v);
      }
    }
    xml += "</CellData>\n";
  }
  xml += "</Piece>\n</PolyData>\n<AppendedData encoding=\"raw\">\n_";
  xml += data.bytes();
  xml += "\n</AppendedData>\n</VTKFile>\n";
  return xml;
}

std::string collection_xml(std::span<const CollectionEntry> entries,
                           std::string_view comment) {
  std::string xml =
      "<?xml version=\"1.0\"?>\n"
      "<VTKFile type=\"Collection\" version=\"1.0\" "
      "byte_order=\"LittleEndian\" header_type=\"UInt64\">\n";
  if (!comment.empty()) {
    std::string text(comment);
    // "--" may not appear inside an XML comment.
    for (std::size_t at; (at = text.find("--")) != std::string::npos;)
      text.replace(at, 2, "- -");
    xml += "<!-- " + text + " -->\n";
  }
  xml += "<Collection>\n";
  for (const CollectionEntry& e : entries)
    xml += "<DataSet timestep=\"" + format_number(e.timestep) +
           "\" group=\"\" part=\"" + std::to_string(e.part) + "\" name=\"" +
           rampart::escape_markup(e.name) + "\" file=\"" +
           rampart::escape_markup(e.file) + "\"/>\n";
  xml += "</Collection>\n</VTKFile>\n";
  return xml;
}

void write_polydata(const std::filesystem::path& path, const PolyData& data) {
  write_file_atomic(path, data.serialise());
}

void write_collection(const std::filesystem::path& path,
                      std::span<const CollectionEntry> entries,
                      std::string_view comment) {
  write_file_atomic(path, collection_xml(entries, comment));
}

}  // namespace rampart::compare::vtk
