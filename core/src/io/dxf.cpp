// The DXF reader (io.hpp): boundary elements from the model-space entities of an ASCII DXF file, R12 to
// R2018, chained into closed loops (DESIGN.md, "Contracts"; paper 3.2 for the element kinds).
//
// LINE, ARC, CIRCLE, LWPOLYLINE and 2D POLYLINE (bulges, closed flag), SPLINE (degree, knots, weights;
// closed and periodic, in Autodesk's n+1-knot form too; the curve is the knot domain's range) and
// ELLIPSE (exact rational quadratic arcs; circles when the axis ratio is 1). Entities in an object
// coordinate system (ARC, CIRCLE, polylines; ELLIPSE's normal) are mapped to the world by the arbitrary
// axis algorithm when their extrusion is ±Z; others are not in the drawing plane and are skipped with a
// warning. Skipped too: paper space, 3D polylines and meshes, text, dimensions, hatches, and INSERT
// (block references are not expanded: a warning says how many were seen). Entities that close on
// themselves are loops; the rest are chained by end points within tol.gap × the drawing's diagonal.
// The file layer is in dxf_groups.cpp, libdime's part and its limits in dxf_dime.cpp.
#include <algorithm>
#include <cmath>
#include <limits>
#include <map>
#include <optional>

#include "dxf_internal.hpp"

namespace matmesh::io {
namespace {

using dxf::DimeEntity;
using dxf::File;
using dxf::Group;
using dxf::Record;

// Coordinates beyond this are refused outright: squares and products of them must stay finite.
constexpr double kMaxCoordinate = 1e100;

[[noreturn]] void fail(const std::string& name, const Record& rec, const std::string& what) {
  throw Error(name + ": " + std::string(rec.name) + " " + what + " at line " + std::to_string(rec.line));
}

// Read access to the groups of one entity record, reals at full precision.
class Fields {
 public:
  Fields(const File& f, const Record& r, const std::string& name) : file_(f), rec_(r), name_(name) {}

  const Group* find(int code) const {
    for (size_t k = rec_.begin + 1; k < rec_.end; ++k)
      if (file_.groups[k].code == code) return &file_.groups[k];
    return nullptr;
  }
  double real(int code, double fallback) const {
    const Group* g = find(code);
    return g ? value(*g) : fallback;
  }
  std::optional<long> integer(int code) const {
    const Group* g = find(code);
    if (!g) return std::nullopt;
    return dxf::toInteger(*g, name_);
  }
  std::vector<double> reals(int code) const {
    std::vector<double> v;
    for (size_t k = rec_.begin + 1; k < rec_.end; ++k)
      if (file_.groups[k].code == code) v.push_back(value(file_.groups[k]));
    return v;
  }
  /// Points written as runs of (x_code, x_code + 10): each x starts a point, the y after it completes it.
  std::vector<Vec2> points(int x_code) const {
    std::vector<Vec2> v;
    for (size_t k = rec_.begin + 1; k < rec_.end; ++k) {
      const Group& g = file_.groups[k];
      if (g.code == x_code) v.push_back({value(g), 0.0});
      if (g.code == x_code + 10 && !v.empty()) v.back().y = value(g);
    }
    return v;
  }
  Vec2 point(int x_code) const { return {real(x_code, 0.0), real(x_code + 10, 0.0)}; }
  /// A group's value as a real of sane magnitude.
  double value(const Group& g) const {
    const double v = dxf::toReal(g, name_);
    if (std::abs(v) > kMaxCoordinate)
      throw Error(name_ + ": " + std::string(rec_.name) + " value " + std::string(dxf::trimmed(g.value)) +
                  " too large for group code " + std::to_string(g.code) + " at line " +
                  std::to_string(g.line + 1));
    return v;
  }

  /// Orientation of the entity's object coordinate system seen from +Z: +1 the world's, -1 mirrored
  /// in x (extrusion -Z: the arbitrary axis algorithm gives Ax = (-1, 0, 0), Ay = (0, 1, 0)), 0 when
  /// the extrusion is not along Z and the entity is not in the drawing plane.
  int ocsSign() const {
    const double x = real(210, 0.0), y = real(220, 0.0), z = real(230, 1.0);
    const double len = std::sqrt(x * x + y * y + z * z);
    if (len == 0.0) fail(name_, rec_, "with a zero extrusion direction");
    if (z / len > 1.0 - 1e-9) return 1;
    if (z / len < -(1.0 - 1e-9)) return -1;
    return 0;
  }

 private:
  const File& file_;
  const Record& rec_;
  const std::string& name_;
};

Element mirrored(const Element& e, int sign) { return sign > 0 ? e : transformed(e, -1, 0, 0, 1, Vec2{0.0}); }

double degrees(double d) { return d * kPi / 180.0; }

// Sweep from a start to an end angle, counter-clockwise, in (0, period]: equal angles mean a full turn.
// Within 1e-12 of a whole turn is a whole turn: 2π written with a few more digits than a double has
// must not become an arc of sweep 1e-15.
double ccwSweep(double start, double end, double period) {
  double s = std::fmod(end - start, period);
  if (s <= 0) s += period;
  if (s >= period * (1 - 1e-12) || s <= period * 1e-12) s = period;
  return s;
}

struct Vertex {
  Vec2 p;
  double bulge = 0;
};

// Segments of a 2D polyline in its OCS; coincident consecutive vertices add nothing.
std::vector<Element> polylineElements(const std::vector<Vertex>& vs, bool closed, const std::string& name,
                                      const Record& rec) {
  std::vector<Element> out;
  const size_t n = vs.size();
  const size_t segments = closed ? n : (n == 0 ? 0 : n - 1);
  for (size_t i = 0; i < segments; ++i) {
    const Vec2 p0 = vs[i].p, p1 = vs[(i + 1) % n].p;
    if (p0 == p1) continue;
    const double b = vs[i].bulge;
    // |bulge| = tan(sweep / 4): 1e8 is a full turn less 4e-8 radians; beyond it the centre is lost.
    if (std::abs(b) > 1e8) fail(name, rec, "with bulge " + std::to_string(b) + " (out of range)");
    if (b == 0.0)
      out.push_back(Line{p0, p1});
    else
      out.push_back(Arc::fromBulge(p0, p1, b));
  }
  return out;
}

Nurbs splineFrom(const Fields& f, const DimeEntity& d, const std::string& name, const Record& rec) {
  Nurbs n;
  n.degree = d.degree;
  n.knots = f.reals(40);
  n.weights = f.reals(41);
  n.points = f.points(10);
  const size_t cps = n.points.size(), fits = f.points(11).size();
  if (cps == 0) {
    if (fits > 0) fail(name, rec, "defined by fit points only (no control points) is not supported");
    fail(name, rec, "without control points");
  }
  if (n.degree < 1 || n.degree > 31)
    fail(name, rec, "of degree " + std::to_string(n.degree) + " (not 1..31)");
  const auto declared = [&](int code, size_t actual, const char* what) {
    if (const auto v = f.integer(code); v && *v != static_cast<long>(actual))
      fail(name, rec, "declares " + std::to_string(*v) + " " + what + " but lists " + std::to_string(actual));
  };
  declared(72, n.knots.size(), "knots");
  declared(73, cps, "control points");
  if (n.weights.empty()) n.weights.assign(cps, 1.0);
  if (n.weights.size() != cps)
    fail(name, rec,
         "with " + std::to_string(n.weights.size()) + " weights for " + std::to_string(cps) +
             " control points");
  const size_t p = n.degree;
  const bool periodic = d.periodic;
  if (periodic && n.knots.size() == cps + 1 && cps >= 2) {
    // Autodesk's periodic form: n control points, n+1 knots, the points repeating with period
    // T = u[n] - u[0]. Unrolled into the clamped-free form the Nurbs model takes: the first p points
    // appended again and the knots continued periodically on both sides, so that the domain
    // [knots[p], knots[n+p]] is [u[0], u[n]], one whole turn.
    const std::vector<double> u = n.knots;
    const double period = u[cps] - u[0];
    auto knotAt = [&](long i) {
      const long m = static_cast<long>(cps);
      const long q = (i >= 0 ? i / m : -((-i + m - 1) / m));
      return u[static_cast<size_t>(i - q * m)] + static_cast<double>(q) * period;
    };
    n.knots.clear();
    for (long j = 0; j <= static_cast<long>(cps + 2 * p); ++j)
      n.knots.push_back(knotAt(j - static_cast<long>(p)));
    for (size_t j = 0; j < p; ++j) {
      n.points.push_back(n.points[j % cps]);
      n.weights.push_back(n.weights[j % cps]);
    }
  } else if (n.knots.size() != cps + p + 1) {
    fail(name, rec,
         "with " + std::to_string(n.knots.size()) + " knots for " + std::to_string(cps) +
             " control points of degree " + std::to_string(p) + " (needs " + std::to_string(cps + p + 1) +
             ")");
  }
  if (const std::string why = n.check(); !why.empty()) fail(name, rec, "is invalid: " + why);
  return n;
}

Element ellipseFrom(const Fields& f, int sign, const std::string& name, const Record& rec) {
  const Vec2 c = f.point(10), major = f.point(11);
  const double ratio = f.real(40, 1.0);
  const double r = norm(major);
  if (r == 0.0) fail(name, rec, "with a zero major axis");
  if (!(ratio > 0.0) || ratio > 1.0 + 1e-9)
    fail(name, rec, "with axis ratio " + std::to_string(ratio) + " (not in (0, 1])");
  const double t0 = f.real(41, 0.0), t1 = f.real(42, 2 * kPi);
  const double sweep = ccwSweep(t0, t1, 2 * kPi);
  // The minor axis is ratio × (normal × major): a -Z normal turns the ellipse clockwise in the world.
  const Vec2 minor = ratio * static_cast<double>(sign) * perpLeft(major);
  if (std::abs(ratio - 1.0) <= 1e-12) {
    const double phi = std::atan2(major.y, major.x);
    return sign > 0 ? Arc::fromAngles(c, r, phi + t0, sweep) : Arc::fromAngles(c, r, phi - t0, -sweep);
  }
  return ellipticalArc(c, major, minor, t0, sweep);
}

// The elements of one model-space entity, end to end in the entity's order (empty when it is skipped,
// counted in `skipped` by reason).
std::vector<Element> entityElements(const File& file, const DimeEntity& d, const std::string& name,
                                    std::map<std::string, size_t>& skipped) {
  const Record& rec = file.records[d.record];
  const Fields f(file, rec, name);
  std::vector<Element> chain;
  using Kind = DimeEntity::Kind;
  switch (d.kind) {
    case Kind::Line: {
      const Vec2 a = f.point(10), b = f.point(11);
      if (a == b)
        ++skipped["zero-length LINE"];
      else
        chain.push_back(Line{a, b});
      break;
    }
    case Kind::Circle:
    case Kind::Arc: {
      const int sign = f.ocsSign();
      if (sign == 0) {
        ++skipped["entities not parallel to the XY plane"];
        break;
      }
      const Vec2 c = f.point(10);
      const double r = f.real(40, 0.0);
      if (!(r > 0.0)) fail(name, rec, "with radius " + std::to_string(r));
      const Arc arc = d.kind == Kind::Circle
                          ? Arc::circle(c, r)
                          : Arc::fromAngles(c, r, degrees(f.real(50, 0.0)),
                                            degrees(ccwSweep(f.real(50, 0.0), f.real(51, 360.0), 360.0)));
      chain.push_back(mirrored(arc, sign));
      break;
    }
    case Kind::LWPolyline:
    case Kind::Polyline: {
      const bool lw = d.kind == Kind::LWPolyline;
      if (d.not_planar) {
        ++skipped["3D POLYLINE or mesh"];
        break;
      }
      const int sign = f.ocsSign();
      if (sign == 0) {
        ++skipped["entities not parallel to the XY plane"];
        break;
      }
      std::vector<Vertex> vs;
      if (lw) {
        // Each 10 starts a vertex; the 20 and 42 (bulge of the segment leaving it) after it belong to it.
        for (size_t k = rec.begin + 1; k < rec.end; ++k) {
          const Group& g = file.groups[k];
          if (g.code == 10) vs.push_back({{f.value(g), 0.0}, 0.0});
          if (vs.empty()) continue;
          if (g.code == 20) vs.back().p.y = f.value(g);
          if (g.code == 42) vs.back().bulge = f.value(g);
        }
      } else {
        for (size_t v : d.vertices) {
          const Fields fv(file, file.records[v], name);
          vs.push_back({fv.point(10), fv.real(42, 0.0)});
        }
      }
      for (const Element& e : polylineElements(vs, d.closed, name, rec)) chain.push_back(mirrored(e, sign));
      break;
    }
    case Kind::Spline:
      chain.push_back(splineFrom(f, d, name, rec));
      break;
    case Kind::Ellipse: {
      const int sign = f.ocsSign();
      if (sign == 0)
        ++skipped["entities not parallel to the XY plane"];
      else
        chain.push_back(ellipseFrom(f, sign, name, rec));
      break;
    }
  }
  return chain;
}

}  // namespace

Drawing readDxf(std::string_view text, const std::string& name, const Tolerances& tol) {
  const File file = dxf::parseFile(text, name);
  const std::vector<DimeEntity> entities = dxf::readWithDime(file, name);

  Drawing drawing;
  drawing.fill_rule = FillRule::EvenOdd;
  std::map<std::string, size_t> skipped;  // what was skipped → how many
  for (const Record& rec : file.records) {
    if (rec.name == "INSERT") ++skipped["INSERT (block references are not expanded)"];
  }

  struct Chain {
    std::vector<Element> elements;  // end to end, in the entity's order
    std::string origin;             // "LWPOLYLINE at line 120", for messages
  };
  std::vector<Chain> chains;  // one per entity
  for (const DimeEntity& d : entities) {
    if (d.paper_space) {
      ++skipped["entities in paper space"];
      continue;
    }
    std::vector<Element> chain = entityElements(file, d, name, skipped);
    const Record& rec = file.records[d.record];
    if (!chain.empty())
      chains.push_back({std::move(chain), std::string(rec.name) + " at line " + std::to_string(rec.line)});
  }

  for (const auto& [why, count] : skipped)
    drawing.warnings.push_back("ignored " + why + ": " + std::to_string(count));
  if (chains.empty())
    throw Error(
        name +
        ": no usable entities (LINE, ARC, CIRCLE, LWPOLYLINE, POLYLINE, SPLINE, ELLIPSE) in model space");

  Box box;
  for (const auto& chain : chains)
    for (const Element& e : chain.elements) box.add(boundingBox(e));
  const double gap = tol.gap * box.diagonal();
  if (!std::isfinite(gap)) throw Error(name + ": the drawing's extent is too large");
  // A gap that doubles cannot resolve at the drawing's distance from the origin: nothing can be
  // joined or told apart there.
  const double magnitude =
      std::max({std::abs(box.min.x), std::abs(box.min.y), std::abs(box.max.x), std::abs(box.max.y)});
  if (gap <= 16 * std::numeric_limits<double>::epsilon() * magnitude)
    throw Error(name + ": the drawing (extent " + std::to_string(box.diagonal()) +
                ") is too small for its distance from the origin (" + std::to_string(magnitude) + ")");

  // Entities that close on themselves are loops, unless they fit within the gap of one point (left to
  // chainLoops, which drops them); chained loops get no origin (they have many).
  std::vector<Element> loose;
  std::vector<std::string> loose_origins;
  for (auto& chain : chains) {
    auto& es = chain.elements;
    double len = 0;
    for (const Element& e : es) len += length(e);
    const bool closes = distance(startPoint(es.front()), endPoint(es.back())) <= gap && len > 2 * gap &&
                        (es.size() > 1 || kindOf(es.front()) != ElementKind::Line);
    if (closes) {
      joinEnds(es.back(), es.front(), gap);
      drawing.loops.push_back(Loop{std::move(es)});
      drawing.loop_origins.push_back(chain.origin);
    } else {
      loose.insert(loose.end(), es.begin(), es.end());
      loose_origins.insert(loose_origins.end(), es.size(), chain.origin);
    }
  }
  if (!loose.empty()) {
    std::vector<Loop> chained = chainLoops(std::move(loose), gap, name, &loose_origins, &drawing.warnings);
    drawing.loop_origins.insert(drawing.loop_origins.end(), chained.size(), "");
    drawing.loops.insert(drawing.loops.end(), chained.begin(), chained.end());
  }
  return drawing;
}

}  // namespace matmesh::io
