// The Delaunay volumetric strain of a snapshot (Li 2020, ch. 7) against
// exact linear velocity fields, and the maps drawn from a snapshot.
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <functional>
#include <nlohmann/json.hpp>

#include "rampart/compare/figures/field_maps.hpp"

using namespace rampart::compare;
using nlohmann::json;
namespace fs = std::filesystem;

namespace {

// Centroids on a jittered 8 x 5 lattice of spacing 1 (no four on a circle)
// moving with the velocity field v(x, y).
json snapshot(const std::function<std::array<double, 2>(double, double)>& v) {
  json particles = json::array();
  int id = 0;
  for (int j = 0; j < 5; ++j)
    for (int i = 0; i < 8; ++i) {
      const double x = i + 0.5 + 0.13 * std::sin(7.1 * id),
                   y = j + 0.5 + 0.11 * std::cos(5.3 * id);
      const auto u = v(x, y);
      particles.push_back({{"id", id++},
                           {"position", {x, y}},
                           {"rotation", 0.0},
                           {"displacement", {0.0, 0.0}},
                           {"velocity", {u[0], u[1]}}});
    }
  const int nx = 4, ny = 2;
  json e = json::array();
  for (int k = 0; k < nx * ny; ++k) e.push_back(0.1 + 0.05 * k);
  e[nx * ny - 1] = nullptr;  // above the surface
  return {{"d_over_H", 0.02},
          {"particles", particles},
          {"contacts", json::array()},
          {"void_ratio_grid",
           {{"x0", 0.0},
            {"x1", 8.0},
            {"cell", 2.0},
            {"nx", nx},
            {"ny", ny},
            {"e", e}}}};
}

}  // namespace

// v = r (x, y): every triangle's area grows at 2 r (trace of r I), 1e-12.
TEST(VolumetricStrain, UniformDilationIsTwiceTheRate) {
  const double r = 0.003;
  const auto tris = volumetric_strain_rates(snapshot([&](double x, double y) {
                                              return std::array{r * x, r * y};
                                            }),
                                            2.5);
  ASSERT_GT(tris.size(), 40u);
  for (const StrainTriangle& t : tris)
    EXPECT_NEAR(t.volumetric_rate, 2 * r, 1e-12);
}

// Rigid rotation and simple shear change no area (trace 0); a uniaxial
// stretch v = (a x, 0) gives a.
TEST(VolumetricStrain, IsochoricFieldsGiveZeroAndUniaxialGivesItsRate) {
  const double w = 0.01, g = 0.02, a = -0.004;
  for (const StrainTriangle& t :
       volumetric_strain_rates(snapshot([&](double x, double y) {
                                 return std::array{-w * y, w * x};
                               }),
                               2.5))
    EXPECT_NEAR(t.volumetric_rate, 0.0, 1e-12);
  for (const StrainTriangle& t :
       volumetric_strain_rates(snapshot([&](double, double y) {
                                 return std::array{g * y, 0.0};
                               }),
                               2.5))
    EXPECT_NEAR(t.volumetric_rate, 0.0, 1e-12);
  for (const StrainTriangle& t :
       volumetric_strain_rates(snapshot([&](double x, double) {
                                 return std::array{a * x, 0.0};
                               }),
                               2.5))
    EXPECT_NEAR(t.volumetric_rate, a, 1e-12);
}

// Triangles with an edge above max_edge are left out; the kept ones have
// every edge within it.
TEST(VolumetricStrain, LongEdgesAreLeftOut) {
  const json s = snapshot([](double, double) { return std::array{0.0, 0.0}; });
  const auto all = volumetric_strain_rates(s, 100.0);
  const auto kept = volumetric_strain_rates(s, 1.3);
  EXPECT_LT(kept.size(), all.size());
  for (const StrainTriangle& t : kept)
    for (int k = 0; k < 3; ++k) {
      const json& p = s["particles"][t.particles[k]]["position"];
      const json& q = s["particles"][t.particles[(k + 1) % 3]]["position"];
      EXPECT_LE(std::hypot(p[0].get<double>() - q[0].get<double>(),
                           p[1].get<double>() - q[1].get<double>()),
                1.3);
    }
}

TEST(FieldMaps, BothMapsAreWrittenInThreeFormats) {
  const fs::path dir = fs::temp_directory_path() / "rampart_field_maps";
  fs::remove_all(dir);
  fs::create_directories(dir);
  const json s = snapshot([](double x, double y) {
    return std::array{1e-3 * x, -2e-3 * y};
  });
  FieldMapOptions o;
  const std::string v = write_void_ratio_map(s, o, dir / "void");
  const std::string e = write_volumetric_strain_map(s, o, dir / "strain");
  EXPECT_NE(v.find("<svg"), std::string::npos);
  EXPECT_NE(e.find("<svg"), std::string::npos);
  for (const char* f : {"void.png", "void.pdf", "void.svg", "strain.png",
                        "strain.pdf", "strain.svg"})
    EXPECT_GT(fs::file_size(dir / f), 500u) << f;
}
