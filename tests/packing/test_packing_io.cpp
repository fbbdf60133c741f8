// packing.json round trip and validation; the SVG picture.
#include <gtest/gtest.h>

#include "rampart/packing/chamfer.hpp"
#include "rampart/packing/packing_check.hpp"
#include "rampart/packing/packing_io.hpp"
#include "rampart/packing/seeds.hpp"
#include "rampart/packing/shapes.hpp"
#include "rampart/packing/skin.hpp"
#include "rampart/packing/voronoi.hpp"

using namespace rampart::packing;

namespace {
Packing sample() {
  const Rect d{0, 0, 10, 8};
  SeedOptions o;
  o.count = 60;
  Packing p = tessellate(d, make_seeds(d, o));
  Packing cut;
  std::string why;
  chamfer(p, 0.1, &cut, &why);
  return cut;
}
}  // namespace

TEST(PackingIo, RoundTripIsBitwise) {
  const Packing p = sample();
  const Packing q =
      packing_from_json(nlohmann::json::parse(packing_to_json(p).dump()));
  ASSERT_EQ(q.cells.size(), p.cells.size());
  for (std::size_t i = 0; i < p.cells.size(); ++i) {
    EXPECT_EQ(q.cells[i].vertices(), p.cells[i].vertices());
    EXPECT_EQ(q.seeds[i], p.seeds[i]);
  }
  ASSERT_EQ(q.contacts.size(), p.contacts.size());
  for (std::size_t i = 0; i < p.contacts.size(); ++i) {
    EXPECT_EQ(q.contacts[i].p, p.contacts[i].p);
    EXPECT_EQ(q.contacts[i].edge_b, p.contacts[i].edge_b);
  }
  EXPECT_EQ(q.chamfer, p.chamfer);
}

TEST(PackingIo, ParticleListRoundTrip) {
  ShapeOptions o;
  o.family = ShapeFamily::kDodecagon;
  ParticleList list = make_particles(5, o);
  list.push_back({5, disc_shape(0.6), {1, 2}, 0.3});
  const ParticleList back = particles_from_json(
      nlohmann::json::parse(particles_to_json({0, 0, 4, 4}, list).dump()));
  ASSERT_EQ(back.size(), list.size());
  EXPECT_EQ(back[0].shape.polygon.vertices(), list[0].shape.polygon.vertices());
  EXPECT_EQ(back[5].shape.kind, ShapeKind::kDisc);
  EXPECT_EQ(back[5].shape.radius, 0.3);
}

TEST(PackingIo, MalformedDocumentsNameTheField) {
  nlohmann::json doc = packing_to_json(sample());
  doc["version"] = 2;
  try {
    packing_from_json(doc);
    FAIL();
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find("version"), std::string::npos);
  }
  doc = packing_to_json(sample());
  doc["cells"][3]["vertices"][1] = {1e9, "x"};
  try {
    packing_from_json(doc);
    FAIL();
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find("cells[3].vertices[1]"),
              std::string::npos);
  }
}

namespace {
// A packing as the pack scene makes it: tessellated, chamfered and shrunk
// by a skin, small edges merged.
Packing made(double fraction, double skin, double min_edge, int count = 200) {
  const Rect d{0, 0, 4, 3};
  SeedOptions o;
  o.count = count;
  TessellationOptions t;
  t.min_edge = min_edge;
  const Packing p = tessellate(d, make_seeds(d, o), t);
  Packing cut, out;
  std::string why;
  EXPECT_TRUE(chamfer(p, fraction, &cut, &why, min_edge)) << why;
  EXPECT_TRUE(shrink_by_skin(cut, skin, &out, &why, min_edge)) << why;
  return out;
}

// The refusal of a mutated document: the Invalid it carries.
rampart::Invalid refusal(const nlohmann::json& doc) {
  try {
    packing_from_json(nlohmann::json::parse(doc.dump()));
  } catch (const PackingFormatError& e) {
    return e.why();
  }
  ADD_FAILURE() << "accepted";
  return {};
}

// The first contact whose edges were both kept.
std::size_t kept_contact(const nlohmann::json& doc) {
  for (std::size_t i = 0; i < doc["contacts"].size(); ++i)
    if (doc["contacts"][i]["edge_a"] >= 0 && doc["contacts"][i]["edge_b"] >= 0)
      return i;
  return 0;
}
}  // namespace

TEST(PackingCheck, PackingsThisLibraryMakesPass) {
  for (const double f : {0.0, 0.1, 0.2, 0.3, 0.45})
    for (const double skin : {0.0, 0.002, 0.01})
      for (const double min_edge : {0.0, 0.005, 0.02, 0.05}) {
        const Packing p = made(f, skin, min_edge);
        rampart::Invalid why;
        EXPECT_TRUE(check_packing(p, &why))
            << "chamfer " << f << " skin " << skin << " min_edge " << min_edge
            << ": " << why;
        EXPECT_NO_THROW(packing_from_json(
            nlohmann::json::parse(packing_to_json(p).dump())));
      }
}

TEST(PackingCheck, EdgeIndicesOutsideTheirCellAreRefused) {
  const nlohmann::json good = packing_to_json(made(0.1, 0.0, 0.005));
  const std::size_t i = kept_contact(good);
  const std::string field = "contacts[" + std::to_string(i) + "]";
  for (const long long bad : {1000000LL, 100LL, -2LL}) {
    nlohmann::json doc = good;
    doc["contacts"][i]["edge_a"] = bad;
    const rampart::Invalid why = refusal(doc);
    EXPECT_EQ(why.field, field + ".edge_a");
    EXPECT_EQ(why.value, std::to_string(bad));
  }
  nlohmann::json doc = good;
  doc["contacts"][i]["edge_b"] = 4294967396LL;  // wraps to 100 in an int
  EXPECT_EQ(refusal(doc).field, field + ".edge_b");
}

TEST(PackingCheck, AContactOnTheWrongEdgeIsRefused) {
  const Packing p = made(0.0, 0.0, 0.0);
  nlohmann::json doc = packing_to_json(p);
  const std::size_t i = kept_contact(doc);
  const Contact& k = p.contacts[i];
  const ConvexPolygon& cell = p.cells[static_cast<std::size_t>(k.a)];
  // The edge across the cell (half its edges on): a contact filed there
  // lies a cell's width off it.
  doc["contacts"][i]["edge_a"] =
      (k.edge_a + static_cast<int>(cell.size()) / 2) %
      static_cast<int>(cell.size());
  const rampart::Invalid why = refusal(doc);
  EXPECT_EQ(why.field, "contacts[" + std::to_string(i) + "].edge_a");
  EXPECT_NE(why.rule.find("off edge"), std::string::npos) << why;
}

TEST(PackingCheck, ContactsNameTwoDifferentCells) {
  nlohmann::json doc = packing_to_json(made(0.0, 0.0, 0.0, 50));
  doc["contacts"][2]["b"] = doc["contacts"][2]["a"];
  EXPECT_EQ(refusal(doc).field, "contacts[2].b");
  doc = packing_to_json(made(0.0, 0.0, 0.0, 50));
  doc["contacts"][2]["a"] = 50;
  EXPECT_EQ(refusal(doc).field, "contacts[2].a");
}

TEST(PackingCheck, CellsOutsideTheDomainOrTurnedAreRefused) {
  const nlohmann::json good = packing_to_json(made(0.0, 0.0, 0.0, 50));
  nlohmann::json doc = good;
  for (auto& v : doc["cells"][7]["vertices"]) v[0] = v[0].get<double>() + 1000;
  EXPECT_EQ(refusal(doc).field, "cells[7].vertices[0]");
  doc = good;
  doc["cells"][7]["seed"][1] = -1000.0;
  EXPECT_EQ(refusal(doc).field, "cells[7].seed");
  doc = good;
  auto& v = doc["cells"][7]["vertices"];
  std::reverse(v.begin(), v.end());
  const rampart::Invalid why = refusal(doc);
  EXPECT_EQ(why.field, "cells[7].vertices");
  EXPECT_NE(why.rule.find("counter-clockwise"), std::string::npos);
  doc = good;
  doc["contacts"][3]["segment"][1][0] = 1e6;
  EXPECT_EQ(refusal(doc).field, "contacts[3].segment[1]");
}

TEST(PackingCheck, OverlappingCellsAreRefused) {
  nlohmann::json doc = packing_to_json(made(0.0, 0.0, 0.0, 50));
  doc["contacts"] = nlohmann::json::array();  // the cells alone
  doc["cells"][9]["vertices"] = doc["cells"][4]["vertices"];
  doc["cells"][9]["seed"] = doc["cells"][4]["seed"];
  // The copy is also more solid than the domain holds: the area rule
  // comes first when the total exceeds it; shrink the copy so only the
  // sweep finds it.
  auto& v = doc["cells"][9]["vertices"];
  const nlohmann::json s = doc["cells"][4]["seed"];
  for (auto& p : v)
    for (int k = 0; k < 2; ++k)
      p[k] =
          s[k].get<double>() + 0.5 * (p[k].get<double>() - s[k].get<double>());
  const rampart::Invalid why = refusal(doc);
  EXPECT_EQ(why.field, "cells[9].vertices");
  EXPECT_NE(why.rule.find("overlaps cell 4"), std::string::npos) << why;
}

TEST(PackingCheck, ChamferAndSkinAreInRange) {
  nlohmann::json doc = packing_to_json(made(0.0, 0.0, 0.0, 50));
  doc["chamfer"] = -0.1;
  EXPECT_EQ(refusal(doc).field, "chamfer");
  doc["chamfer"] = 0.5;
  EXPECT_EQ(refusal(doc).field, "chamfer");
  doc["chamfer"] = 0.0;
  doc["skin"] = -1.0;
  EXPECT_EQ(refusal(doc).field, "skin");
}

TEST(PackingCheck, VersionAndIdsMustFitAnInt) {
  nlohmann::json doc = packing_to_json(made(0.0, 0.0, 0.0, 50));
  doc["version"] = 4294967297LL;  // 1 in 32 bits
  EXPECT_EQ(refusal(doc).field, "version");
  doc = packing_to_json(made(0.0, 0.0, 0.0, 50));
  doc["cells"][0]["id"] = 18446744073709551615ULL;
  EXPECT_EQ(refusal(doc).field, "cells[0].id");
}

TEST(PackingIo, SvgDrawsEveryCell) {
  const Packing p = sample();
  const std::string svg = packing_svg(p);
  std::size_t count = 0;
  for (std::size_t at = svg.find("<polygon"); at != std::string::npos;
       at = svg.find("<polygon", at + 1))
    ++count;
  EXPECT_EQ(count, p.cells.size());
  EXPECT_EQ(svg.rfind("</svg>"), svg.size() - 7);
}
