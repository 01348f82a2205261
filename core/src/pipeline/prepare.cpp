// The preparation stage (pipeline.hpp): read → tidy → validate → sort into regions → normalise →
// approximate. Everything the medial axis relies on (paper 3.2: a region bounded by closed loops of lines
// and arcs, holes inside the outer loop, no crossings) is established here, so that a region that leaves
// this stage never makes a later one fail for its shape. A reader's io::Error and every finding of the
// validator become the result's Error; nothing throws.
#include "stages.hpp"

#include <algorithm>

namespace matmesh::pipeline {
namespace {

using detail::Clock;
using detail::fail;
using detail::secondsSince;

bool hasCurves(const Shape& s) {
  const auto curved = [](const Loop& l) {
    return std::any_of(l.elements.begin(), l.elements.end(),
                       [](const Element& e) { return std::holds_alternative<Nurbs>(e); });
  };
  return curved(s.outer) || std::any_of(s.holes.begin(), s.holes.end(), curved);
}

// The first error among issues, or nullptr.
const Issue* firstErrorOf(const std::vector<Issue>& issues) {
  for (const Issue& i : issues)
    if (i.severity == Issue::Severity::Error) return &i;
  return nullptr;
}

// Loose loops (SVG, DXF, Triangle's files): tidied and checked as a set (crossings between any two), then
// sorted into regions by their nesting.
bool regionsOfLoops(Result& r, io::Drawing& d) {
  const std::string& file = r.source.file;
  const Tolerances& tol = r.params.prepare.tolerances;
  if (d.loops.empty()) {
    fail(r, Stage::Prepare, -1, "", "no closed outlines found");
    return false;
  }
  Box box;
  for (const Loop& l : d.loops) box.add(l.boundingBox());
  const double diagonal = box.diagonal();
  for (const Issue& w : tidy(d.loops, diagonal, tol)) r.warnings.push_back(file + ": " + w.message());
  std::vector<Loop> loops;
  std::vector<std::string> origins;
  for (size_t i = 0; i < d.loops.size(); ++i)
    if (!d.loops[i].elements.empty()) {
      loops.push_back(std::move(d.loops[i]));
      origins.push_back(i < d.loop_origins.size() ? d.loop_origins[i] : "");
    }
  const std::vector<Issue> issues = validateLoops(loops, diagonal, tol);
  if (const Issue* i = firstErrorOf(issues)) {
    // Named by where the loop is in the file when the reader said so ("path at line 12").
    std::string what = i->message();
    if (i->loop >= 0 && static_cast<size_t>(i->loop) < origins.size() && !origins[i->loop].empty())
      what += " (" + origins[i->loop] + ")";
    fail(r, Stage::Prepare, -1, "", what);
    return false;
  }
  d.regions = assembleRegions(std::move(loops), d.fill_rule);
  if (d.regions.empty()) {
    fail(r, Stage::Prepare, -1, "", "no filled region (every loop is a hole under the fill rule)");
    return false;
  }
  return true;
}

}  // namespace

Shape approximateValid(const Shape& region, const Tolerances& tol, std::vector<Issue>& issues) {
  issues.clear();
  if (!hasCurves(region)) return region;
  // Arcs within the tolerance of a spike or a gap narrower than it may cross where the curves do not:
  // ten times finer until the approximation is valid (or the curves themselves are not).
  Shape out = approximateCurves(region, tol.curve);
  issues = validate(out, tol);
  for (double finer = tol.curve / 10; hasErrors(issues) && finer >= kMinRefinedTolerance; finer /= 10) {
    out = approximateCurves(region, finer);
    issues = validate(out, tol);
  }
  return out;
}

namespace detail {

bool prepare(Result& r) {
  const std::string& file = r.source.file;
  const Tolerances& tol = r.params.prepare.tolerances;
  const auto t_read = Clock::now();
  io::Drawing d;
  if (r.source.drawing) {
    d = *r.source.drawing;  // a copy: the source stays for a rerun
  } else {
    try {
      d = io::readDrawing(file, tol);
    } catch (const io::Error& e) {
      // The reader's message names the file already; `what` is the rest.
      const std::string text = e.what(), head = file + ": ";
      fail(r, Stage::Prepare, -1, "", text.rfind(head, 0) == 0 ? text.substr(head.size()) : text);
      r.error->message = text;
      return false;
    }
  }
  r.seconds.read = secondsSince(t_read);

  for (const std::string& w : d.warnings) r.warnings.push_back(file + ": " + w);
  if (d.regions.empty() && !regionsOfLoops(r, d)) return false;
  const size_t n = d.regions.size();
  r.regions.resize(n);
  for (size_t k = 0; k < n; ++k) {
    const auto t0 = Clock::now();
    Shape& s = d.regions[k];
    const std::string suffix = n > 1 ? " of region " + std::to_string(k + 1) : "";
    for (const Issue& w : tidy(s, tol)) r.warnings.push_back(file + ": " + w.message() + suffix);
    const std::vector<Issue> issues = validate(s, tol);
    if (const Issue* i = firstErrorOf(issues)) {
      fail(r, Stage::Prepare, static_cast<int>(k), "", i->message() + suffix);
      return false;
    }
    r.regions[k].input = normalize(std::move(s));
    r.regions[k].seconds.prepare = secondsSince(t0);
  }
  for (size_t k = 0; k < n; ++k) {
    const auto t0 = Clock::now();
    Region& region = r.regions[k];
    std::vector<Issue> issues;
    region.shape = normalize(approximateValid(region.input, tol, issues));
    region.seconds.prepare += secondsSince(t0);
    // Curves that come closer than the join tolerance (a self-overlapping cusp in a font) stay invalid
    // however finely they are approximated.
    if (const std::string why = firstError(issues); !why.empty()) {
      fail(r, Stage::Prepare, static_cast<int>(k),
           "region " + std::to_string(k + 1) + " approximated by arcs: ", why);
      return false;
    }
  }
  return true;
}

}  // namespace detail
}  // namespace matmesh::pipeline
