// The project's own shape format (README, "The JSON shape format"): regions with an outer loop and
// holes, each loop a list of line, arc, circle, bezier and nurbs elements, or a polygon shorthand.
// Errors name the JSON location as a pointer ("/regions/0/outer/3") or the parser's byte offset.
#include <matmesh/io.hpp>

#include <nlohmann/json.hpp>

#include <ostream>
#include <sstream>

namespace matmesh::io {
namespace {

using nlohmann::json;

struct Reader {
  const std::string& name;

  [[noreturn]] void fail(const std::string& where, const std::string& what) const {
    throw Error(name + ": " + what + " at " + (where.empty() ? "/" : where));
  }

  double number(const json& j, const std::string& where) const {
    if (!j.is_number()) fail(where, "expected a number");
    const double v = j.get<double>();
    if (!std::isfinite(v)) fail(where, "number is not finite");
    return v;
  }

  Vec2 point(const json& j, const std::string& where) const {
    if (!j.is_array() || j.size() != 2) fail(where, "expected a point [x, y]");
    return {number(j[0], where + "/0"), number(j[1], where + "/1")};
  }

  std::vector<Vec2> points(const json& j, const std::string& where, size_t at_least) const {
    if (!j.is_array()) fail(where, "expected an array of points");
    if (j.size() < at_least) fail(where, "expected at least " + std::to_string(at_least) + " points");
    std::vector<Vec2> p;
    for (size_t i = 0; i < j.size(); ++i) p.push_back(point(j[i], where + "/" + std::to_string(i)));
    return p;
  }

  const json& field(const json& j, const char* key, const std::string& where) const {
    auto it = j.find(key);
    if (it == j.end()) fail(where, std::string("missing \"") + key + "\"");
    return *it;
  }

  Element element(const json& j, const std::string& where) const {
    if (!j.is_object() || j.size() != 1) fail(where, "expected an element {\"line\"|\"arc\"|\"circle\"|\"bezier\"|\"nurbs\": …}");
    // Not `*j.items().begin()`: the items() proxy is a temporary and its iterator dangles.
    const auto first = j.begin();
    const std::string kind = first.key();
    const json& v = first.value();
    const std::string at = where + "/" + kind;
    if (kind == "line") {
      const auto p = points(v, at, 2);
      if (p.size() != 2) fail(at, "a line has two points");
      return Line{p[0], p[1]};
    }
    if (kind == "arc") {
      if (!v.is_object()) fail(at, "expected {\"center\", \"start\", \"end\", \"ccw\"}");
      const Vec2 c = point(field(v, "center", at), at + "/center");
      const Vec2 s = point(field(v, "start", at), at + "/start");
      const Vec2 e = point(field(v, "end", at), at + "/end");
      const json& ccw = field(v, "ccw", at);
      if (!ccw.is_boolean()) fail(at + "/ccw", "expected true or false");
      Arc a;
      a.center = c;
      a.start = s;
      a.end = e;
      a.radius = distance(c, s);
      a.ccw = ccw.get<bool>();
      return a;
    }
    if (kind == "circle") {
      if (!v.is_object()) fail(at, "expected {\"center\", \"radius\"}");
      const Vec2 c = point(field(v, "center", at), at + "/center");
      const double r = number(field(v, "radius", at), at + "/radius");
      if (!(r > 0)) fail(at + "/radius", "radius must be positive");
      bool ccw = true;
      if (auto it = v.find("ccw"); it != v.end()) {
        if (!it->is_boolean()) fail(at + "/ccw", "expected true or false");
        ccw = it->get<bool>();
      }
      return Arc::circle(c, r, ccw);
    }
    if (kind == "bezier") {
      auto p = points(v, at, 2);
      if (p.size() > 32) fail(at, "a Bezier has at most 32 control points");
      return Nurbs::bezier(std::move(p));
    }
    if (kind == "nurbs") {
      if (!v.is_object()) fail(at, "expected {\"degree\", \"points\", \"knots\", \"weights\"?}");
      Nurbs n;
      const json& deg = field(v, "degree", at);
      if (!deg.is_number_integer()) fail(at + "/degree", "expected an integer");
      n.degree = deg.get<int>();
      n.points = points(field(v, "points", at), at + "/points", 2);
      const json& knots = field(v, "knots", at);
      if (!knots.is_array()) fail(at + "/knots", "expected an array of numbers");
      for (size_t i = 0; i < knots.size(); ++i) n.knots.push_back(number(knots[i], at + "/knots/" + std::to_string(i)));
      if (auto it = v.find("weights"); it != v.end()) {
        if (!it->is_array()) fail(at + "/weights", "expected an array of numbers");
        for (size_t i = 0; i < it->size(); ++i)
          n.weights.push_back(number((*it)[i], at + "/weights/" + std::to_string(i)));
      } else {
        n.weights.assign(n.points.size(), 1.0);
      }
      if (const std::string why = n.check(); !why.empty()) fail(at, why);
      return n;
    }
    fail(where, "unknown element kind \"" + kind + "\"");
  }

  Loop loop(const json& j, const std::string& where) const {
    Loop l;
    if (j.is_object()) {
      const auto p = points(field(j, "polygon", where), where + "/polygon", 3);
      for (size_t i = 0; i < p.size(); ++i) l.elements.push_back(Line{p[i], p[(i + 1) % p.size()]});
      return l;
    }
    if (!j.is_array() || j.empty()) fail(where, "expected a loop: a non-empty array of elements or {\"polygon\": …}");
    for (size_t i = 0; i < j.size(); ++i) l.elements.push_back(element(j[i], where + "/" + std::to_string(i)));
    return l;
  }
};

json pointJson(Vec2 p) { return json::array({p.x, p.y}); }

json elementJson(const Element& e) {
  if (const auto* l = std::get_if<Line>(&e)) return {{"line", {pointJson(l->a), pointJson(l->b)}}};
  if (const auto* a = std::get_if<Arc>(&e)) {
    if (a->isFullCircle()) return {{"circle", {{"center", pointJson(a->center)}, {"radius", a->radius}, {"ccw", a->ccw}}}};
    return {{"arc", {{"center", pointJson(a->center)}, {"start", pointJson(a->start)}, {"end", pointJson(a->end)}, {"ccw", a->ccw}}}};
  }
  const auto& n = std::get<Nurbs>(e);
  json pts = json::array();
  for (Vec2 p : n.points) pts.push_back(pointJson(p));
  return {{"nurbs", {{"degree", n.degree}, {"points", pts}, {"weights", n.weights}, {"knots", n.knots}}}};
}

json loopJson(const Loop& l) {
  json a = json::array();
  for (const auto& e : l.elements) a.push_back(elementJson(e));
  return a;
}

}  // namespace

Drawing readJson(std::string_view text, const std::string& name) {
  json doc;
  try {
    doc = json::parse(text.begin(), text.end());
  } catch (const json::parse_error& e) {
    throw Error(name + ": invalid JSON at byte " + std::to_string(e.byte));
  } catch (const json::exception& e) {
    // Numbers out of double's range; nlohmann's message names the literal but not its place.
    std::string what = e.what();
    if (auto bracket = what.find("] "); bracket != std::string::npos) what = what.substr(bracket + 2);
    throw Error(name + ": invalid JSON: " + what);
  }
  const Reader r{name};
  if (!doc.is_object()) r.fail("", "expected an object with \"regions\"");
  const json& regions = r.field(doc, "regions", "");
  if (!regions.is_array() || regions.empty()) r.fail("/regions", "expected a non-empty array of regions");
  Drawing d;
  for (size_t i = 0; i < regions.size(); ++i) {
    const std::string at = "/regions/" + std::to_string(i);
    const json& reg = regions[i];
    if (!reg.is_object()) r.fail(at, "expected a region {\"outer\": …, \"holes\": […]}");
    Shape s;
    s.outer = r.loop(r.field(reg, "outer", at), at + "/outer");
    if (auto it = reg.find("holes"); it != reg.end()) {
      if (!it->is_array()) r.fail(at + "/holes", "expected an array of loops");
      for (size_t k = 0; k < it->size(); ++k) s.holes.push_back(r.loop((*it)[k], at + "/holes/" + std::to_string(k)));
    }
    d.regions.push_back(std::move(s));
  }
  return d;
}

void writeJson(std::ostream& out, const std::vector<Shape>& regions) {
  json doc;
  doc["format"] = "matmesh-shape";
  doc["version"] = 1;
  doc["regions"] = json::array();
  for (const auto& s : regions) {
    json h = json::array();
    for (const auto& l : s.holes) h.push_back(loopJson(l));
    doc["regions"].push_back({{"outer", loopJson(s.outer)}, {"holes", h}});
  }
  // nlohmann writes the shortest decimal form that reads back to the same double.
  out << doc.dump(1) << "\n";
}

void writeJsonFile(const std::string& path, const std::vector<Shape>& regions) {
  std::ostringstream text;
  writeJson(text, regions);
  writeFile(path, text.str());
}

}  // namespace matmesh::io
