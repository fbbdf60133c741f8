// The VTK XML writer (core/vtk.hpp): a tiny PolyData read back byte by
// byte from its appended block, the cell data in VTK's order, and the
// collection file. tests/vtk/check_vtk_output.py reads real runs' files
// with VTK itself.
#include <gtest/gtest.h>

#include <cstdint>
#include <cstring>
#include <stdexcept>
#include <string>
#include <vector>

#include "rampart/compare/case/case_file.hpp"
#include "rampart/compare/core/vtk.hpp"

namespace rampart::compare {
namespace {

// The value of attribute `name` in the DataArray element named `array`.
std::string attribute_of(const std::string& xml, const std::string& array,
                         const std::string& name) {
  const std::size_t at = xml.find("Name=\"" + array + "\"");
  EXPECT_NE(at, std::string::npos) << array;
  const std::size_t begin = xml.rfind("<DataArray", at);
  const std::size_t end = xml.find("/>", at);
  const std::size_t key = xml.find(" " + name + "=\"", begin);
  EXPECT_LT(key, end) << array << " " << name;
  const std::size_t from = key + name.size() + 3;
  return xml.substr(from, xml.find('"', from) - from);
}

std::uint64_t le64(const std::string& bytes, std::size_t at) {
  std::uint64_t v = 0;
  for (int i = 7; i >= 0; --i)
    v = (v << 8) | static_cast<unsigned char>(bytes[at + i]);
  return v;
}

// The bytes of an appended array: its UInt64 byte count, then the data.
template <typename T>
std::vector<T> appended(const std::string& xml, const std::string& array) {
  const std::size_t start = xml.find("<AppendedData encoding=\"raw\">\n_");
  EXPECT_NE(start, std::string::npos);
  const std::string raw =
      xml.substr(start + std::strlen("<AppendedData encoding=\"raw\">\n_"));
  const std::size_t offset = std::stoul(attribute_of(xml, array, "offset"));
  const std::uint64_t bytes = le64(raw, offset);
  EXPECT_EQ(bytes % sizeof(T), 0u);
  std::vector<T> out(bytes / sizeof(T));
  std::memcpy(out.data(), raw.data() + offset + 8, bytes);  // a LE host
  return out;
}

// A triangle, then a line: VTK stores the line first, and so its data.
vtk::PolyData tiny() {
  vtk::PolyData d;
  const std::int32_t a = d.add_point(0, 0), b = d.add_point(1, 0),
                     c = d.add_point(0, 2), e = d.add_point(3, 3);
  const std::vector<std::int32_t> triangle = {a, b, c};
  d.add_polygon(triangle);
  d.add_line(c, e);
  d.add_cell_data("id", std::vector<std::int32_t>{7, 9});
  d.add_cell_data("velocity", 3, {1, 2, 0, 4, 5, 0});
  d.add_field_data("d_over_H", 0.005);
  return d;
}

TEST(Vtk, PolyDataHeaderSaysWhatTheBytesAre) {
  const std::string xml = tiny().serialise();
  EXPECT_EQ(xml.rfind("<?xml version=\"1.0\"?>\n<VTKFile type=\"PolyData\" "
                      "version=\"1.0\" byte_order=\"LittleEndian\" "
                      "header_type=\"UInt64\">",
                      0),
            0u);
  EXPECT_NE(xml.find("<Piece NumberOfPoints=\"4\" NumberOfVerts=\"0\" "
                     "NumberOfLines=\"1\" NumberOfStrips=\"0\" "
                     "NumberOfPolys=\"1\">"),
            std::string::npos);
  EXPECT_NE(xml.find("<DataArray type=\"Float64\" Name=\"d_over_H\" "
                     "NumberOfTuples=\"1\" format=\"ascii\">0.005</DataArray>"),
            std::string::npos);
  EXPECT_EQ(attribute_of(xml, "Points", "type"), "Float32");
  EXPECT_EQ(attribute_of(xml, "Points", "NumberOfComponents"), "3");
  EXPECT_EQ(attribute_of(xml, "velocity", "NumberOfComponents"), "3");
  // The first array sits at offset 0; each next one after the previous
  // one's 8-byte count and data.
  EXPECT_EQ(attribute_of(xml, "Points", "offset"), "0");
  EXPECT_NE(xml.find("offset=\"56\""), std::string::npos);  // 8 + 12 x 4
  const std::string tail = "\n</AppendedData>\n</VTKFile>\n";
  EXPECT_EQ(xml.substr(xml.size() - tail.size()), tail);
}

TEST(Vtk, AppendedArraysReadBackInVtkOrder) {
  const std::string xml = tiny().serialise();
  EXPECT_EQ(appended<float>(xml, "Points"),
            (std::vector<float>{0, 0, 0, 1, 0, 0, 0, 2, 0, 3, 3, 0}));
  // Lines and polygons each have their own connectivity and offsets
  // (cumulative ends); the Lines section comes first in the file.
  const std::size_t lines = xml.find("<Lines>"), polys = xml.find("<Polys>");
  ASSERT_LT(lines, polys);
  EXPECT_EQ(appended<std::int32_t>(xml, "connectivity"),
            (std::vector<std::int32_t>{2, 3}));
  EXPECT_EQ(appended<std::int32_t>(xml, "offsets"),
            (std::vector<std::int32_t>{2}));
  const std::string poly_part = xml.substr(polys);
  EXPECT_EQ(appended<std::int32_t>(poly_part, "connectivity"),
            (std::vector<std::int32_t>{0, 1, 2}));
  EXPECT_EQ(appended<std::int32_t>(poly_part, "offsets"),
            (std::vector<std::int32_t>{3}));
  // Cell 0 was the triangle, cell 1 the line: stored line first.
  EXPECT_EQ(appended<std::int32_t>(xml, "id"),
            (std::vector<std::int32_t>{9, 7}));
  EXPECT_EQ(appended<double>(xml, "velocity"),
            (std::vector<double>{4, 5, 0, 1, 2, 0}));
}

TEST(Vtk, AnArrayOfTheWrongLengthIsRefused) {
  vtk::PolyData d = tiny();
  d.add_cell_data("short", 3, {1, 2, 3});
  EXPECT_THROW((void)d.serialise(), std::logic_error);
  vtk::PolyData empty;
  EXPECT_NE(empty.serialise().find("NumberOfPoints=\"0\""), std::string::npos);
}

TEST(Vtk, CollectionIndexesFilesByTimestepAndPart) {
  const std::vector<vtk::CollectionEntry> entries = {
      {0.005, 0, "particles", "particles_000.vtp"},
      {0.005, 1, "contacts", "contacts_000.vtp"}};
  const std::string xml =
      vtk::collection_xml(entries, "timestep = d/H -- of each frame");
  EXPECT_NE(xml.find("<VTKFile type=\"Collection\""), std::string::npos);
  EXPECT_NE(xml.find("<!-- timestep = d/H - - of each frame -->"),
            std::string::npos);
  EXPECT_NE(xml.find("<DataSet timestep=\"0.005\" group=\"\" part=\"1\" "
                     "name=\"contacts\" file=\"contacts_000.vtp\"/>"),
            std::string::npos);
}

// output.vtk: false, true or a list, each written back as it was given.
TEST(Vtk, OutputVtkTakesABooleanOrAList) {
  EXPECT_FALSE(load_case_string("").get_selection("output.vtk").any());
  const Case on = load_case_string("[output]\nvtk = true\n");
  EXPECT_TRUE(on.get_selection("output.vtk").all);
  EXPECT_EQ(load_case_string(on.to_toml()), on);
  const Case at = load_case_string("", {"output.vtk=[0.01, 0.03]"});
  EXPECT_EQ(at.get_selection("output.vtk").at,
            (std::vector<double>{0.01, 0.03}));
  EXPECT_EQ(load_case_string(at.to_toml()), at);
  EXPECT_EQ(at.to_json()["output"]["vtk"], nlohmann::json({0.01, 0.03}));
  EXPECT_THROW(load_case_string("", {"output.vtk=[-0.1]"}), InputError);
  EXPECT_THROW(load_case_string("", {"output.vtk=\"yes\""}), InputError);
}

}  // namespace
}  // namespace rampart::compare
