#include "rampart/packing/packing_io.hpp"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <limits>
#include <sstream>
#include <stdexcept>

#include "rampart/packing/packing_check.hpp"

namespace rampart::packing {
namespace {

using nlohmann::json;

json point(Vec2 p) { return json::array({p.x, p.y}); }

json points(const ConvexPolygon& poly) {
  json a = json::array();
  for (const Vec2& v : poly.vertices()) a.push_back(point(v));
  return a;
}

[[noreturn]] void malformed(const std::string& where, const std::string& rule) {
  throw PackingFormatError(Invalid{where, {}, rule});
}

const json& field(const json& obj, const char* key, const std::string& where) {
  if (!obj.is_object() || !obj.contains(key))
    malformed(where, std::string("missing '") + key + "'");
  return obj.at(key);
}

double number(const json& j, const std::string& where) {
  if (!j.is_number()) malformed(where, "expected a number");
  const double v = j.get<double>();
  if (!std::isfinite(v)) malformed(where, "must be finite");
  return v;
}

// An index or a count: refused, never wrapped, when an int cannot hold it.
int integer(const json& j, const std::string& where) {
  if (!j.is_number_integer()) malformed(where, "expected an integer");
  const bool fits =
      j.is_number_unsigned()
          ? j.get<std::uint64_t>() <=
                static_cast<std::uint64_t>(std::numeric_limits<int>::max())
          : j.get<std::int64_t>() >= std::numeric_limits<int>::min() &&
                j.get<std::int64_t>() <= std::numeric_limits<int>::max();
  if (!fits)
    throw PackingFormatError(
        Invalid{where, j.dump(), "is out of range for an index"});
  return j.get<int>();
}

Vec2 read_point(const json& j, const std::string& where) {
  if (!j.is_array() || j.size() != 2) malformed(where, "expected [x, y]");
  return {number(j[0], where + "[0]"), number(j[1], where + "[1]")};
}

ConvexPolygon read_polygon(const json& j, const std::string& where) {
  if (!j.is_array() || j.size() < 3)
    malformed(where, "expected at least 3 vertices");
  std::vector<Vec2> v;
  for (std::size_t k = 0; k < j.size(); ++k)
    v.push_back(read_point(j[k], where + "[" + std::to_string(k) + "]"));
  return ConvexPolygon(std::move(v));
}

void check_header(const json& doc) {
  if (!doc.is_object()) malformed("document", "expected an object");
  if (!doc.contains("format") || doc["format"] != "rampart.packing")
    malformed("format", "must be \"rampart.packing\"");
  const int version = integer(field(doc, "version", "document"), "version");
  if (version != kPackingFormatVersion)
    malformed("version", std::to_string(version) +
                             " is not supported (this build reads " +
                             std::to_string(kPackingFormatVersion) + ")");
}

Rect read_domain(const json& doc) {
  const json& d = field(doc, "domain", "document");
  Rect r{number(field(d, "x0", "domain"), "domain.x0"),
         number(field(d, "y0", "domain"), "domain.y0"),
         number(field(d, "x1", "domain"), "domain.x1"),
         number(field(d, "y1", "domain"), "domain.y1")};
  if (!(r.width() > 0 && r.height() > 0))
    malformed("domain", "must have positive width and height");
  return r;
}

json header(const Rect& d) {
  return {{"format", "rampart.packing"},
          {"version", kPackingFormatVersion},
          {"domain", {{"x0", d.x0}, {"y0", d.y0}, {"x1", d.x1}, {"y1", d.y1}}}};
}

}  // namespace

PackingFormatError::PackingFormatError(Invalid why)
    : std::runtime_error("packing.json: " + why.message()),
      why_(std::move(why)) {}

json packing_to_json(const Packing& p) {
  json doc = header(p.domain);
  doc["chamfer"] = p.chamfer;
  doc["skin"] = p.skin;
  json cells = json::array();
  for (std::size_t i = 0; i < p.cells.size(); ++i) {
    json c{{"id", i}, {"vertices", points(p.cells[i])}};
    if (i < p.seeds.size()) c["seed"] = point(p.seeds[i]);
    cells.push_back(std::move(c));
  }
  doc["cells"] = std::move(cells);
  json contacts = json::array();
  for (const Contact& c : p.contacts)
    contacts.push_back({{"a", c.a},
                        {"b", c.b},
                        {"edge_a", c.edge_a},
                        {"edge_b", c.edge_b},
                        {"segment", json::array({point(c.p), point(c.q)})}});
  doc["contacts"] = std::move(contacts);
  return doc;
}

json particles_to_json(const Rect& domain, const ParticleList& particles) {
  json doc = header(domain);
  json list = json::array();
  for (const Particle& q : particles) {
    json j{{"id", q.id}, {"position", point(q.position)}, {"angle", q.angle}};
    if (q.shape.kind == ShapeKind::kDisc) {
      j["shape"] = "disc";
      j["radius"] = q.shape.radius;
    } else {
      j["shape"] = "polygon";
      j["vertices"] = points(q.shape.polygon);
    }
    list.push_back(std::move(j));
  }
  doc["particles"] = std::move(list);
  return doc;
}

Packing packing_from_json(const json& doc) {
  check_header(doc);
  Packing p;
  p.domain = read_domain(doc);
  if (doc.contains("chamfer")) p.chamfer = number(doc["chamfer"], "chamfer");
  if (doc.contains("skin")) p.skin = number(doc["skin"], "skin");
  const json& cells = field(doc, "cells", "document");
  if (!cells.is_array()) malformed("cells", "expected an array");
  for (std::size_t i = 0; i < cells.size(); ++i) {
    const std::string where = "cells[" + std::to_string(i) + "]";
    if (integer(field(cells[i], "id", where), where + ".id") !=
        static_cast<int>(i))
      malformed(where + ".id", "cells must be numbered 0, 1, ... in order");
    p.cells.push_back(
        read_polygon(field(cells[i], "vertices", where), where + ".vertices"));
    if (cells[i].contains("seed"))
      p.seeds.push_back(read_point(cells[i]["seed"], where + ".seed"));
  }
  const json& contacts = field(doc, "contacts", "document");
  if (!contacts.is_array()) malformed("contacts", "expected an array");
  for (std::size_t i = 0; i < contacts.size(); ++i) {
    const std::string where = "contacts[" + std::to_string(i) + "]";
    const json& c = contacts[i];
    Contact k;
    k.a = integer(field(c, "a", where), where + ".a");
    k.b = integer(field(c, "b", where), where + ".b");
    k.edge_a = integer(field(c, "edge_a", where), where + ".edge_a");
    k.edge_b = integer(field(c, "edge_b", where), where + ".edge_b");
    const json& s = field(c, "segment", where);
    if (!s.is_array() || s.size() != 2)
      malformed(where + ".segment", "expected two points");
    k.p = read_point(s[0], where + ".segment[0]");
    k.q = read_point(s[1], where + ".segment[1]");
    p.contacts.push_back(k);
  }
  Invalid why;
  if (!check_packing(p, &why)) throw PackingFormatError(std::move(why));
  return p;
}

ParticleList particles_from_json(const json& doc) {
  check_header(doc);
  const json& list = field(doc, "particles", "document");
  if (!list.is_array()) malformed("particles", "expected an array");
  ParticleList out;
  for (std::size_t i = 0; i < list.size(); ++i) {
    const std::string where = "particles[" + std::to_string(i) + "]";
    const json& j = list[i];
    Particle q;
    q.id = integer(field(j, "id", where), where + ".id");
    q.position = read_point(field(j, "position", where), where + ".position");
    if (j.contains("angle")) q.angle = number(j["angle"], where + ".angle");
    const json& shape = field(j, "shape", where);
    if (shape == "disc") {
      q.shape.kind = ShapeKind::kDisc;
      q.shape.radius = number(field(j, "radius", where), where + ".radius");
      if (!(q.shape.radius > 0)) malformed(where + ".radius", "must be > 0");
    } else if (shape == "polygon") {
      q.shape.kind = ShapeKind::kPolygon;
      q.shape.polygon =
          read_polygon(field(j, "vertices", where), where + ".vertices");
      if (!q.shape.polygon.is_convex_ccw(1e-9))
        malformed(where + ".vertices",
                  "polygon must be convex and counter-clockwise");
    } else {
      malformed(where + ".shape", "must be \"polygon\" or \"disc\"");
    }
    out.push_back(std::move(q));
  }
  return out;
}

std::string packing_svg(const Packing& p, double ppm) {
  const Rect& d = p.domain;
  if (ppm <= 0.0) ppm = 800.0 / std::max(d.width(), d.height());
  const double margin = 10.0;
  const double w = d.width() * ppm + 2 * margin,
               h = d.height() * ppm + 2 * margin;
  auto X = [&](double x) { return margin + (x - d.x0) * ppm; };
  auto Y = [&](double y) { return margin + (d.y1 - y) * ppm; };
  std::ostringstream s;
  s.precision(6);
  s << "<svg xmlns=\"http://www.w3.org/2000/svg\" width=\"" << w
    << "\" height=\"" << h << "\" viewBox=\"0 0 " << w << ' ' << h << "\">\n";
  s << "<rect x=\"" << X(d.x0) << "\" y=\"" << Y(d.y1) << "\" width=\""
    << d.width() * ppm << "\" height=\"" << d.height() * ppm
    << "\" fill=\"#ffffff\" stroke=\"#000000\"/>\n";
  s << "<g fill=\"#d9c7a3\" stroke=\"#6b5a3a\" stroke-width=\"0.6\">\n";
  for (const ConvexPolygon& c : p.cells) {
    s << "<polygon points=\"";
    for (const Vec2& v : c.vertices()) s << X(v.x) << ',' << Y(v.y) << ' ';
    s << "\"/>\n";
  }
  s << "</g>\n<g stroke=\"#b03020\" stroke-width=\"1.2\">\n";
  if (p.chamfer > 0.0 || p.skin > 0.0)
    for (const Contact& c : p.contacts)
      s << "<line x1=\"" << X(c.p.x) << "\" y1=\"" << Y(c.p.y) << "\" x2=\""
        << X(c.q.x) << "\" y2=\"" << Y(c.q.y) << "\"/>\n";
  s << "</g>\n</svg>\n";
  return s.str();
}

}  // namespace rampart::packing
