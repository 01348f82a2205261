// The SVG reader (io.hpp, readSvg): walks an SVG document parsed by pugixml and collects the outlines of
// `path`, `rect`, `circle`, `ellipse`, `polygon` and `polyline` elements, each subpath one closed loop,
// under the transforms of the element and all its ancestors (SVG 1.1 chapters 7-9). Drawing commands
// become elements in svg_outline.cpp, attribute syntaxes are scanned in svg_syntax.cpp.
//
// Coordinates: the result is in SVG user space (the root's viewBox and size are ignored: a drawing's
// own units are what a mesh is wanted in) mirrored in y, so that y-down SVG drawings, font glyphs
// among them, come out upright in matmesh's y-up convention.
//
// Loops: each subpath is one. Z closes it with a line; a subpath without Z must end within the gap
// tolerance (tol.gap times the whole drawing's bounding-box diagonal) of its start and is snapped shut,
// or it is an "open subpath" error. A Drawing has one fill rule: the `fill-rule` (attribute or CSS in
// `style`, inherited, nonzero by default) of the first filled element with outlines; when other filled
// elements ask for the other rule, a warning says so.
//
// Not read, by design: `defs`, `symbol`, `clipPath`, `mask`, `pattern`, `marker`, `style` sheets,
// `text`, `image`, metadata and foreign elements (no outlines of their own); `use` and `line` elements
// are skipped with a warning (references are not followed, so no input can make the reader expand a
// tree of references exponentially; a line bounds no region).
#include "svg_internal.hpp"

#include <matmesh/io.hpp>

#include <pugixml.hpp>

#include <algorithm>
#include <cctype>
#include <optional>
#include <sstream>

namespace matmesh::io {
namespace {

using svg::Affine;
using svg::SyntaxError;

// y-down SVG user space to matmesh's y-up coordinates, applied after every transform. A mirror reverses
// every loop's drawn sense, which neither fill rule is affected by.
constexpr Affine kFlipY{1, 0, 0, -1, 0, 0};

bool sameIgnoringCase(std::string_view a, std::string_view b) {
  auto lower = [](char c) { return c >= 'A' && c <= 'Z' ? char(c - 'A' + 'a') : c; };
  return a.size() == b.size() &&
         std::equal(a.begin(), a.end(), b.begin(), [&](char x, char y) { return lower(x) == lower(y); });
}

std::string_view trim(std::string_view s) {
  const auto space = [](char c) { return c == ' ' || c == '\t' || c == '\n' || c == '\r' || c == '\f'; };
  while (!s.empty() && space(s.front())) s.remove_prefix(1);
  while (!s.empty() && space(s.back())) s.remove_suffix(1);
  return s;
}

// A CSS property of a `style` attribute ("fill-rule: evenodd; fill: none"); the last declaration wins.
std::optional<std::string_view> styleProperty(std::string_view style, std::string_view name) {
  std::optional<std::string_view> found;
  while (!style.empty()) {
    const size_t semi = style.find(';');
    const std::string_view decl = style.substr(0, semi);
    style = semi == std::string_view::npos ? std::string_view{} : style.substr(semi + 1);
    const size_t colon = decl.find(':');
    if (colon == std::string_view::npos || !sameIgnoringCase(trim(decl.substr(0, colon)), name)) continue;
    std::string_view value = trim(decl.substr(colon + 1));
    if (const size_t bang = value.find('!'); bang != std::string_view::npos)
      value = trim(value.substr(0, bang));
    found = value;
  }
  return found;
}

// The element's name in the SVG namespace ("svg:path" too), or "" for foreign elements and non-elements.
std::string_view localName(pugi::xml_node n) {
  if (n.type() != pugi::node_element) return {};
  const std::string_view s = n.name();
  if (s.substr(0, 4) == "svg:") return s.substr(4);
  return s.find(':') == std::string_view::npos ? s : std::string_view{};
}

bool isContainer(std::string_view kind) {
  return kind == "svg" || kind == "g" || kind == "a" || kind == "switch";
}
bool isShape(std::string_view kind) {
  return kind == "path" || kind == "rect" || kind == "circle" || kind == "ellipse" || kind == "polygon" ||
         kind == "polyline";
}

// The inherited properties that matter here (SVG 1.1, 11.3): the fill rule, and whether there is a fill.
struct Style {
  FillRule rule = FillRule::NonZero;  // SVG's initial value
  bool filled = true;
};

std::string formatted(double v) {
  std::ostringstream s;
  s.precision(6);
  s << v;
  return s.str();
}

class SvgReader {
 public:
  SvgReader(std::string_view text, const std::string& name, const Tolerances& tol)
      : text_(text), name_(name), tol_(tol) {}

  Drawing read() {
    pugi::xml_document doc;
    const auto r = doc.load_buffer(text_.empty() ? "" : text_.data(), text_.size(), pugi::parse_default,
                                   pugi::encoding_utf8);
    if (r.status == pugi::status_no_document_element)
      throw Error(name_ + ": no closed outlines found: no XML element in the document" + at(r.offset, true));
    if (!r) {
      std::string why = r.description();
      if (!why.empty()) why[0] = static_cast<char>(std::tolower(static_cast<unsigned char>(why[0])));
      throw Error(name_ + ": malformed XML: " + why + at(r.offset, true));
    }
    const pugi::xml_node root = doc.document_element();
    if (localName(root) != "svg")
      fail("not an SVG document: the root element is <" + svg::excerpt(root.name()) + ">", root);
    walk(root);
    return finish(root);
  }

 private:
  struct Pending {
    svg::Subpath path;
    std::string_view kind;  // the element's name (in the document, which outlives the reader)
    ptrdiff_t offset;       // of the element in the file
  };

  // " at line L" (and ", column C" for XML errors) of a byte offset into the file.
  std::string at(ptrdiff_t offset, bool with_column = false) const {
    if (!indexed_) {
      for (size_t i = 0; i < text_.size(); ++i)
        if (text_[i] == '\n') newlines_.push_back(i);
      indexed_ = true;
    }
    const size_t o = offset < 0 ? 0 : std::min(static_cast<size_t>(offset), text_.size());
    const auto it = std::lower_bound(newlines_.begin(), newlines_.end(), o);
    const size_t line = static_cast<size_t>(it - newlines_.begin()) + 1;
    std::string s = " at line " + std::to_string(line);
    if (with_column) s += ", column " + std::to_string(it == newlines_.begin() ? o + 1 : o - *(it - 1));
    return s;
  }

  [[noreturn]] void fail(const std::string& what, pugi::xml_node n) const {
    throw Error(name_ + ": " + what + at(n.offset_debug()));
  }
  [[noreturn]] void fail(const SyntaxError& e, ptrdiff_t offset, const char* attr) const {
    std::string where = at(offset);
    if (attr && e.column > 0) where += ", column " + std::to_string(e.column) + " of " + attr;
    throw Error(name_ + ": " + e.what + where);
  }

  // f applied to the attribute's value, its syntax errors named by file, line, column and attribute.
  template <class F> auto parsed(pugi::xml_node n, const char* attr, F f) const {
    try {
      return f(std::string_view(n.attribute(attr).value()));
    } catch (const SyntaxError& e) {
      fail(e, n.offset_debug(), attr);
    }
  }

  double length(pugi::xml_node n, const char* attr) const {
    if (!n.attribute(attr)) return 0.0;  // the initial value of every geometry attribute read here
    return parsed(n, attr, svg::parseLength);
  }

  // rx / ry of rect and ellipse: nothing when absent or "auto" (SVG 2), an error when negative.
  std::optional<double> radius(pugi::xml_node n, const char* attr) const {
    const auto a = n.attribute(attr);
    if (!a || trim(a.value()) == "auto") return std::nullopt;
    const double r = length(n, attr);
    if (r < 0) fail(std::string("negative ") + attr + " of " + n.name(), n);
    return r;
  }

  // Updates the inherited style with the element's own; false when the element is not rendered.
  // A property in `style` overrides the presentation attribute of the same name (SVG 1.1, 6.4).
  static bool applyStyle(pugi::xml_node n, Style& st) {
    auto property = [&](const char* p) -> std::optional<std::string_view> {
      if (const auto s = n.attribute("style"))
        if (const auto v = styleProperty(s.value(), p)) return v;
      if (const auto a = n.attribute(p)) return trim(a.value());
      return std::nullopt;
    };
    if (const auto d = property("display"); d && sameIgnoringCase(*d, "none")) return false;
    // "inherit" and invalid values leave the inherited value, as CSS ignores invalid declarations.
    if (const auto r = property("fill-rule")) {
      if (sameIgnoringCase(*r, "evenodd")) st.rule = FillRule::EvenOdd;
      else if (sameIgnoringCase(*r, "nonzero")) st.rule = FillRule::NonZero;
    }
    if (const auto f = property("fill")) {
      if (sameIgnoringCase(*f, "none")) st.filled = false;
      else if (!sameIgnoringCase(*f, "inherit")) st.filled = true;
    }
    return true;
  }

  // Warnings carry no file name: the preparation stage (pipeline.hpp) prefixes it.
  void warn(const std::string& what, pugi::xml_node n) {
    out_.warnings.push_back(what + at(n.offset_debug()));
  }

  // Skipped elements of one kind, counted so that a file full of them gives one warning.
  struct Ignored {
    size_t count = 0;
    pugi::xml_node first;
  };
  void warnIgnored(const Ignored& i, const char* kind, const char* why) {
    if (i.count == 1) warn(std::string(kind) + " element ignored (" + why + ")", i.first);
    if (i.count > 1)
      warn(std::to_string(i.count) + " " + kind + " elements ignored (" + why + "), the first", i.first);
  }

  // Depth-first in document order with an explicit stack: nesting depth is unbounded in a file.
  void walk(pugi::xml_node root) {
    struct Frame {
      pugi::xml_node node;
      Affine ctm;  // parent's user space to the root's user space
      Style style;
    };
    std::vector<Frame> stack{{root, Affine{}, Style{}}};
    while (!stack.empty()) {
      const Frame f = stack.back();
      stack.pop_back();
      const pugi::xml_node n = f.node;
      const std::string_view kind = localName(n);
      const bool skipped = kind == "use" || kind == "line";
      if (!isContainer(kind) && !isShape(kind) && !skipped) continue;
      Style style = f.style;
      if (!applyStyle(n, style)) continue;
      if (skipped) {
        Ignored& i = kind == "use" ? ignored_use_ : ignored_line_;
        if (i.count++ == 0) i.first = n;
        continue;
      }
      Affine ctm = f.ctm;
      if (n.attribute("transform")) ctm = ctm * parsed(n, "transform", svg::parseTransform);
      if (kind == "svg" && n != root) {
        // A nested viewport: its x and y move it; a viewBox would also need the viewport's size.
        if (n.attribute("viewBox")) fail("nested svg element with a viewBox is not supported", n);
        ctm = ctm * Affine{1, 0, 0, 1, length(n, "x"), length(n, "y")};
      }
      if (!ctm.finite()) fail("transform too large to represent", n);
      if (isShape(kind)) {
        if (ctm.normalizedDet() != 0) shape(n, kind, ctm, style);  // a non-invertible transform draws nothing
        continue;
      }
      if (kind == "switch") {  // renders its first child that it can; conditions are not evaluated
        for (pugi::xml_node c = n.first_child(); c; c = c.next_sibling())
          if (isContainer(localName(c)) || isShape(localName(c))) {
            stack.push_back({c, ctm, style});
            break;
          }
        continue;
      }
      for (pugi::xml_node c = n.last_child(); c; c = c.previous_sibling()) stack.push_back({c, ctm, style});
    }
  }

  void shape(pugi::xml_node n, std::string_view kind, const Affine& ctm, const Style& style) {
    std::vector<svg::Subpath> subpaths;
    svg::OutlineBuilder b(kFlipY * ctm, subpaths);
    try {
      if (kind == "path") parsed(n, "d", [&](std::string_view d) { svg::parsePathData(d, b); return 0; });
      else if (kind == "rect") rect(n, b);
      else if (kind == "circle") circle(n, b);
      else if (kind == "ellipse") ellipse(n, b);
      else polygon(n, b);
    } catch (const SyntaxError& e) {  // geometry out of range, at a command of `d` or in the element
      fail(e, n.offset_debug(), kind == "path" ? "d" : nullptr);
    }
    bool drawn = false;
    for (auto& s : subpaths)
      if (!s.elements.empty()) {
        pending_.push_back({std::move(s), kind, n.offset_debug()});
        drawn = true;
      }
    if (drawn) noteFillRule(n, style);
  }

  // Rounded corners as in SVG 2 (an absent rx or ry takes the other's value, both are clamped to half
  // the side, and either being zero gives square corners), drawn in SVG's order and direction.
  void rect(pugi::xml_node n, svg::OutlineBuilder& b) const {
    const double x = length(n, "x"), y = length(n, "y"), w = length(n, "width"), h = length(n, "height");
    if (w < 0 || h < 0) fail("negative width or height of rect", n);
    if (w == 0 || h == 0) return;  // disables rendering (SVG 1.1, 9.2)
    const auto rxa = radius(n, "rx"), rya = radius(n, "ry");
    const double rx = std::min(rxa ? *rxa : rya ? *rya : 0.0, w / 2);
    const double ry = std::min(rya ? *rya : rxa ? *rxa : 0.0, h / 2);
    if (rx == 0 || ry == 0) {
      b.moveTo({x, y});
      b.lineTo({x + w, y});
      b.lineTo({x + w, y + h});
      b.lineTo({x, y + h});
      b.close();
      return;
    }
    // A side whose corners take it all has no straight part: its two ends are made exactly equal.
    const double x1 = x + rx, x2 = 2 * rx < w ? x + w - rx : x1;
    const double y1 = y + ry, y2 = 2 * ry < h ? y + h - ry : y1;
    b.moveTo({x1, y});
    b.lineTo({x2, y});
    b.arcTo(rx, ry, 0, false, true, {x + w, y1});
    b.lineTo({x + w, y2});
    b.arcTo(rx, ry, 0, false, true, {x2, y + h});
    b.lineTo({x1, y + h});
    b.arcTo(rx, ry, 0, false, true, {x, y2});
    b.lineTo({x, y1});
    b.arcTo(rx, ry, 0, false, true, {x1, y});
    b.close();
  }

  void circle(pugi::xml_node n, svg::OutlineBuilder& b) const {
    const double r = length(n, "r");
    if (r < 0) fail("negative r of circle", n);
    if (r > 0) b.ellipse({length(n, "cx"), length(n, "cy")}, r, r);
  }

  void ellipse(pugi::xml_node n, svg::OutlineBuilder& b) const {
    const auto rxa = radius(n, "rx"), rya = radius(n, "ry");
    const double rx = rxa ? *rxa : rya ? *rya : 0.0, ry = rya ? *rya : rx;
    if (rx > 0 && ry > 0) b.ellipse({length(n, "cx"), length(n, "cy")}, rx, ry);
  }

  // polygon, and polyline read as a closed outline as well (a region's boundary is meant).
  void polygon(pugi::xml_node n, svg::OutlineBuilder& b) const {
    const auto v = parsed(n, "points", [](std::string_view s) {
      auto v = svg::parseNumberList(s);
      if (v.size() % 2 != 0) throw SyntaxError{"odd number of coordinates in points", 0};
      return v;
    });
    if (v.size() < 4) return;
    b.moveTo({v[0], v[1]});
    for (size_t i = 2; i < v.size(); i += 2) b.lineTo({v[i], v[i + 1]});
    b.close();
  }

  // A Drawing has one fill rule: that of the first filled element with outlines (of the first element
  // with outlines when none is filled). Filled elements asking for the other rule get a warning.
  void noteFillRule(pugi::xml_node n, const Style& style) {
    if (style.filled) (style.rule == FillRule::EvenOdd ? uses_evenodd_ : uses_nonzero_) = true;
    if (!rule_node_ || (style.filled && !rule_filled_)) {
      rule_node_ = n;
      rule_filled_ = style.filled;
      out_.fill_rule = style.rule;
    }
  }

  // Closes every subpath: exactly closed ones stay as they are, a gap within the gap tolerance (relative
  // to the whole drawing) is snapped, Z draws the closing line, anything else is an open subpath.
  Drawing finish(pugi::xml_node root) {
    Box box;
    for (const auto& p : pending_) {
      for (const auto& e : p.path.elements) box.add(boundingBox(e));
      if (!std::isfinite(box.diagonal()))
        throw Error(name_ + ": coordinates too large for the tolerances" + at(p.offset));
    }
    const double gap = tol_.gap * box.diagonal();
    for (auto& p : pending_) {
      auto& elements = p.path.elements;
      const Vec2 s = startPoint(elements.front()), e = endPoint(elements.back());
      if (e != s) {
        const double d = distance(e, s);
        if (d <= gap) joinEnds(elements.back(), elements.front(), gap);
        else if (p.path.closed) elements.push_back(Line{e, s});
        else
          fail(SyntaxError{"open subpath (its end is " + formatted(d) + " from its start)", p.path.column},
               p.offset, "d");
      }
      out_.loops.push_back(Loop{std::move(elements)});
      std::string origin = std::string(p.kind) + at(p.offset);
      if (p.path.column > 0) origin += ", column " + std::to_string(p.path.column) + " of d";
      out_.loop_origins.push_back(std::move(origin));
    }
    if (out_.loops.empty()) fail("no closed outlines found in the svg element", root);
    warnIgnored(ignored_use_, "use", "references are not followed");
    warnIgnored(ignored_line_, "line", "it bounds no region");
    if (uses_evenodd_ && uses_nonzero_)
      warn(std::string("filled elements use both fill rules; all are read with ") +
               (out_.fill_rule == FillRule::EvenOdd ? "evenodd" : "nonzero") + ", the rule of the element",
           rule_node_);
    return std::move(out_);
  }

  std::string_view text_;
  const std::string& name_;
  Tolerances tol_;
  mutable std::vector<size_t> newlines_;  // byte offsets of '\n', built on the first message
  mutable bool indexed_ = false;
  std::vector<Pending> pending_;
  Drawing out_;
  pugi::xml_node rule_node_;  // the element whose fill rule the drawing uses
  bool rule_filled_ = false;
  bool uses_evenodd_ = false, uses_nonzero_ = false;
  Ignored ignored_use_, ignored_line_;
};

}  // namespace

Drawing readSvg(std::string_view text, const std::string& name, const Tolerances& tol) {
  return SvgReader(text, name, tol).read();
}

}  // namespace matmesh::io
