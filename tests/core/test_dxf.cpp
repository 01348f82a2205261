// The DXF reader (io::readDxf): drawings written by ezdxf as R12, R2000, R2010 and R2018 (made by
// tests/data/dxf/make_dxf.py, whose expected.json holds exact areas, or numerically integrated ones for
// splines) give the stated regions and areas within 1e-6 relative, with LF, CRLF and CR line ends;
// every kind of bad file gives one io::Error line naming the file and the line, never a crash.
#include <doctest/doctest.h>

#include <algorithm>
#include <cmath>
#include <matmesh/io.hpp>
#include <nlohmann/json.hpp>
#include <string>

#include "test_util.hpp"

using namespace matmesh;

namespace {

const std::string kDir = std::string(MATMESH_TEST_DATA) + "/dxf/";

std::string withLineEnds(std::string text, const std::string& eol) {
  std::string lf;
  for (size_t i = 0; i < text.size(); ++i)
    if (!(text[i] == '\r' && i + 1 < text.size() && text[i + 1] == '\n')) lf += text[i];
  std::string out;
  for (char c : lf) c == '\n' ? out += eol : out += c;
  return out;
}

// A minimal file: the entities section only, as older tools and scripts write it.
std::string entities(const std::string& body) {
  return "0\nSECTION\n2\nENTITIES\n" + body + "0\nENDSEC\n0\nEOF\n";
}

const std::string kSquare =  // a closed LWPOLYLINE, 10 x 10
    "0\nLWPOLYLINE\n90\n4\n70\n1\n10\n0\n20\n0\n10\n10\n20\n0\n10\n10\n20\n10\n10\n0\n20\n10\n";

std::vector<double> regionAreas(const io::Drawing& d) {
  std::vector<double> a;
  for (const Shape& s : assembleRegions(d.loops, d.fill_rule)) a.push_back(s.area());
  std::sort(a.begin(), a.end());
  return a;
}

std::string errorOf(const std::string& text, const std::string& name = "t.dxf") {
  try {
    io::readDxf(text, name);
  } catch (const io::Error& e) {
    return e.what();
  }
  return "(no error)";
}

bool hasWarning(const io::Drawing& d, const std::string& part) {
  return std::any_of(d.warnings.begin(), d.warnings.end(),
                     [&](const std::string& w) { return w.find(part) != std::string::npos; });
}

}  // namespace

TEST_CASE("dxf drawings from R12 to R2018 give the expected regions and areas, with LF, CRLF and CR") {
  const auto expected = nlohmann::json::parse(io::readFile(kDir + "expected.json"));
  CHECK(expected.size() >= 25);
  for (const auto& [file, want] : expected.items()) {
    const std::string text = io::readFile(kDir + file);
    for (const std::string eol : {"\n", "\r\n", "\r"}) {
      const std::string ends = eol == "\n" ? "LF" : eol == "\r\n" ? "CRLF" : "CR";
      INFO(file << " with line ends " << ends);
      const io::Drawing d = io::readDxf(withLineEnds(text, eol), file);
      CHECK(d.fill_rule == FillRule::EvenOdd);
      CHECK(d.loop_origins.size() == d.loops.size());
      const auto areas = regionAreas(d);
      REQUIRE(areas.size() == want["regions"].get<size_t>());
      for (size_t i = 0; i < areas.size(); ++i) {
        const double a = want["areas"][i].get<double>();
        CHECK(std::abs(areas[i] - a) <= 1e-6 * a);
      }
    }
  }
}

TEST_CASE("dxf drawings prepare through the pipeline: validated regions with the exact total area") {
  for (const std::string file : {"plate_holes_R2018.dxf", "loose_lines_arcs_R12.dxf", "splines_R2010.dxf",
                                 "ocs_mirrored_R2000.dxf", "regions_R2018.dxf", "ellipses_R2018.dxf"}) {
    INFO(file);
    const auto expected = nlohmann::json::parse(io::readFile(kDir + "expected.json"))[file];
    const pipeline::Result l = test::prepareFile(kDir + file);
    REQUIRE(l.ok());
    double total = 0;
    for (const pipeline::Region& r : l.regions) total += r.input.area();
    CHECK(l.regions.size() == expected["regions"].get<size_t>());
    CHECK(std::abs(total - expected["area"].get<double>()) <= 1e-6 * total);
  }
}

TEST_CASE("dxf coordinates keep double precision far from the origin (libdime's float would not)") {
  const io::Drawing d = io::readDxf(io::readFile(kDir + "offset_plate_R2018.dxf"), "offset_plate_R2018.dxf");
  Box b;
  for (const Loop& l : d.loops) b.add(l.boundingBox());
  CHECK(b.min.x == 250000.123456);
  CHECK(b.min.y == 125000.654321);
  CHECK(b.max.x == 250000.123456 + 10);
}

TEST_CASE("dxf from current CAD tools: text, hatch, dimension, blocks, paper space, xdata, objects") {
  const io::Drawing d = io::readDxf(io::readFile(kDir + "cad_quirks_R2018.dxf"), "cad_quirks_R2018.dxf");
  CHECK(regionAreas(d) == std::vector<double>{100.0});
  CHECK(hasWarning(d, "ignored INSERT (block references are not expanded): 1"));
  CHECK(hasWarning(d, "ignored entities in paper space: 1"));
}

TEST_CASE("dxf entity kinds: ARC angles, POLYLINE bulges, ellipse as circle, closed spline flags") {
  SUBCASE("a half disc: ARC 0..180 and a LINE") {
    const auto d = io::readDxf(entities("0\nARC\n10\n0\n20\n0\n40\n2\n50\n0\n51\n180\n"
                                        "0\nLINE\n10\n-2\n20\n0\n11\n2\n21\n0\n"),
                               "t.dxf");
    CHECK(regionAreas(d)[0] == doctest::Approx(2 * kPi).epsilon(1e-12));
  }
  SUBCASE("an ARC whose end angle is below its start sweeps through 0") {
    const auto d = io::readDxf(entities("0\nARC\n10\n0\n20\n0\n40\n1\n50\n270\n51\n90\n"
                                        "0\nLINE\n10\n0\n20\n1\n11\n0\n21\n-1\n"),
                               "t.dxf");
    CHECK(regionAreas(d)[0] == doctest::Approx(kPi / 2).epsilon(1e-12));
  }
  SUBCASE("an ELLIPSE whose end parameter overshoots 2 pi in the last digits is whole") {
    const auto d = io::readDxf(entities("0\nELLIPSE\n10\n0\n20\n0\n11\n2\n21\n0\n40\n0.5\n41\n0\n"
                                        "42\n6.28318530717958844387\n"),
                               "t.dxf");
    CHECK(regionAreas(d)[0] == doctest::Approx(2 * kPi).epsilon(1e-12));
  }
  SUBCASE("an ELLIPSE of ratio 1 becomes an exact circle") {
    const auto d = io::readDxf(entities("0\nELLIPSE\n10\n1\n20\n2\n11\n3\n21\n0\n40\n1\n"), "t.dxf");
    REQUIRE(d.loops.size() == 1);
    CHECK(kindOf(d.loops[0].elements[0]) == ElementKind::Arc);
    CHECK(regionAreas(d)[0] == doctest::Approx(9 * kPi).epsilon(1e-12));
  }
  SUBCASE("a heavy POLYLINE: spline-frame vertices are not part of the outline") {
    const auto d = io::readDxf(entities("0\nPOLYLINE\n66\n1\n70\n1\n"
                                        "0\nVERTEX\n10\n0\n20\n0\n0\nVERTEX\n10\n4\n20\n0\n"
                                        "0\nVERTEX\n10\n99\n20\n99\n70\n16\n"
                                        "0\nVERTEX\n10\n4\n20\n3\n0\nSEQEND\n"),
                               "t.dxf");
    CHECK(regionAreas(d)[0] == doctest::Approx(6).epsilon(1e-12));
  }
  SUBCASE("an ELLIPSE with extrusion -Z turns clockwise: its half from 0 to pi lies below the axis") {
    const auto d =
        io::readDxf(entities("0\nELLIPSE\n10\n0\n20\n0\n11\n4\n21\n0\n40\n0.5\n41\n0\n42\n3.141592653589793\n"
                             "230\n-1\n0\nLINE\n10\n-4\n20\n0\n11\n4\n21\n0\n"),
                    "t.dxf");
    REQUIRE(d.loops.size() == 1);
    const Box b = d.loops[0].boundingBox();
    CHECK(b.min.y == doctest::Approx(-2).epsilon(1e-12));
    CHECK(b.max.y == doctest::Approx(0).epsilon(1e-12));
    CHECK(regionAreas(d)[0] == doctest::Approx(4 * kPi).epsilon(1e-12));
  }
  SUBCASE("an open LWPOLYLINE with a bulge, closed by a LINE") {
    const auto d = io::readDxf(entities("0\nLWPOLYLINE\n90\n2\n70\n0\n10\n0\n20\n0\n42\n-1\n10\n2\n20\n0\n"
                                        "0\nLINE\n10\n2\n20\n0\n11\n0\n21\n0\n"),
                               "t.dxf");
    CHECK(regionAreas(d)[0] == doctest::Approx(kPi / 2).epsilon(1e-12));
  }
}

TEST_CASE("dxf skips what is not a planar outline, with a warning") {
  SUBCASE("a CIRCLE in a tilted plane") {
    const auto d =
        io::readDxf(entities(kSquare + "0\nCIRCLE\n10\n5\n20\n5\n40\n1\n210\n1\n220\n0\n230\n0\n"), "t.dxf");
    CHECK(regionAreas(d) == std::vector<double>{100.0});
    CHECK(hasWarning(d, "not parallel to the XY plane"));
  }
  SUBCASE("paper space") {
    const auto d = io::readDxf(entities(kSquare + "0\nCIRCLE\n67\n1\n10\n5\n20\n5\n40\n1\n"), "t.dxf");
    CHECK(regionAreas(d) == std::vector<double>{100.0});
    CHECK(hasWarning(d, "paper space"));
  }
  SUBCASE("a 3D POLYLINE, an INSERT, text") {
    const auto d =
        io::readDxf(entities(kSquare + "0\nPOLYLINE\n66\n1\n70\n8\n0\nVERTEX\n10\n0\n20\n0\n30\n1\n70\n32\n"
                                       "0\nVERTEX\n10\n1\n20\n0\n30\n2\n70\n32\n0\nSEQEND\n"
                                       "0\nINSERT\n2\nB\n10\n0\n20\n0\n0\nTEXT\n1\nhi\n10\n0\n20\n0\n"),
                    "t.dxf");
    CHECK(regionAreas(d) == std::vector<double>{100.0});
    CHECK(hasWarning(d, "3D POLYLINE"));
    CHECK(hasWarning(d, "INSERT"));
  }
}

TEST_CASE("dxf bad files give one error line naming the file and the line") {
  auto check = [](const std::string& text, const std::string& part) {
    const std::string e = errorOf(text);
    INFO("message: " << e);
    CHECK(e.rfind("t.dxf: ", 0) == 0);
    CHECK(e.find(part) != std::string::npos);
    CHECK(e.find('\n') == std::string::npos);
  };
  check("", "empty file");
  check("  \r\n\n\t\n", "empty file");
  check(std::string("AutoCAD Binary DXF\r\n\x1a\0\x01\x02", 24), "binary DXF is not supported");
  check("hello world\n", "expected a group code, found 'hello world' at line 1");
  check("0\nSECTION\n2\n", "truncated file: group code 2 has no value at line 3");
  check("0\nSECTION\n2\nENTITIES\n0\nLINE\n", "no ENDSEC");
  check("0\nSECTION\n2\nENTITIES\n0\nENDSEC\n", "no EOF");
  check("0\nSECTION\n2\nHEADER\n0\nENDSEC\n0\nEOF\n", "no ENTITIES section");
  check("0\nSECTION\n2\nENTITIES\n10\n1\n0\nENDSEC\n0\nEOF\n", "group code 10 outside an entity at line 5");
  check("0\nLINE\n", "expected SECTION or EOF");
  check(entities("0\nTEXT\n1\nhi\n"), "no usable entities");
  check(entities("0\nLINE\n10\nnan\n20\n0\n11\n1\n21\n1\n"), "NaN or infinite) for group code 10 at line 8");
  check(entities("0\nLINE\n10\n-inf\n20\n0\n11\n1\n21\n1\n"), "NaN or infinite");
  check(entities("0\nLINE\n10\n1.2.3\n20\n0\n11\n1\n21\n1\n"),
        "bad number '1.2.3' for group code 10 at line 8");
  check(entities("0\nLINE\n10\n1e300\n20\n0\n11\n1\n21\n1\n"), "too large");
  check(entities("0\nLINE\n10\n" + std::string(2000, '7') + "\n20\n0\n11\n1\n21\n1\n"), "at line 8");
  check(entities("0\nLINE\n99999\n1\n"), "invalid group code 99999 at line 7");
  check(std::string("0\nSECTION\n2\nENT\0TIES\n", 21), "NUL byte");
  check(entities("0\nCIRCLE\n10\n0\n20\n0\n40\n-1\n"), "CIRCLE with radius -1");
  check(entities("0\nLWPOLYLINE\n90\n2\n70\n40000\n10\n0\n20\n0\n10\n1\n20\n0\n"), "out of range at line 10");
  check(entities("0\nLWPOLYLINE\n70\n1\n10\n0\n20\n0\n42\n1e9\n10\n1\n20\n0\n"), "bulge");
  check(entities("0\nELLIPSE\n10\n0\n20\n0\n11\n1\n21\n0\n40\n2\n"), "ELLIPSE with axis ratio 2");
  check(entities("0\nELLIPSE\n10\n0\n20\n0\n11\n0\n21\n0\n40\n0.5\n"), "ELLIPSE with a zero major axis");
  check(entities("0\nLINE\n10\n0\n20\n0\n11\n1\n21\n0\n0\nLINE\n10\n1\n20\n0\n11\n1\n21\n1\n"), "open loop");
  check(entities("0\nCIRCLE\n10\n0\n20\n0\n40\n1\n210\n0\n220\n0\n230\n0\n"),
        "zero extrusion direction at line 6");
  check(entities("0\nLINE\n10\n1e5\n20\n0\n11\n100000.0000000001\n21\n0\n"
                 "0\nLINE\n10\n100000.0000000001\n20\n0\n11\n1e5\n21\n1e-10\n"),
        "too small for its distance from the origin");
}

TEST_CASE("dxf bad SPLINE entities name the spline's line") {
  const std::string cps5 = "10\n0\n20\n0\n10\n1\n20\n0\n10\n2\n20\n1\n10\n3\n20\n0\n10\n4\n20\n0\n";
  const std::string knots9 = "40\n0\n40\n0\n40\n0\n40\n0\n40\n1\n40\n2\n40\n2\n40\n2\n40\n2\n";
  CHECK(errorOf(entities("0\nLINE\n10\n0\n20\n0\n11\n1\n21\n0\n0\nSPLINE\n71\n3\n40\n0\n40\n0\n40\n1\n" +
                         cps5)) ==
        "t.dxf: SPLINE with 3 knots for 5 control points of degree 3 (needs 9) at line 16");
  CHECK(errorOf(entities("0\nSPLINE\n71\n3\n74\n3\n11\n0\n21\n0\n11\n1\n21\n1\n11\n2\n21\n0\n")) ==
        "t.dxf: SPLINE defined by fit points only (no control points) is not supported at line 6");
  CHECK(errorOf(entities("0\nSPLINE\n71\n3\n72\n-5\n" + knots9 + cps5)) ==
        "t.dxf: SPLINE declares -5 knots but lists 9 at line 6");
  CHECK(errorOf(entities("0\nSPLINE\n71\n3\n73\n32767\n" + knots9 + cps5)) ==
        "t.dxf: SPLINE declares 32767 control points but lists 5 at line 6");
  CHECK(errorOf(entities("0\nSPLINE\n71\n3\n" + knots9 + "41\n1\n41\n2\n" + cps5)) ==
        "t.dxf: SPLINE with 2 weights for 5 control points at line 6");
  CHECK(errorOf(entities("0\nSPLINE\n71\n0\n" + knots9 + cps5)).find("of degree 0") != std::string::npos);
  CHECK(errorOf(entities("0\nSPLINE\n71\n3\n" + cps5 +
                         "40\n0\n40\n0\n40\n0\n40\n0\n40\n3\n40\n2\n40\n2\n40\n2\n40\n2\n"))
            .find("knots decrease") != std::string::npos);
  CHECK(errorOf(entities("0\nSPLINE\n71\n3\n" + cps5 +
                         "40\n0\n40\n0\n40\n0\n40\n1\n40\n1\n40\n1\n40\n1\n40\n1\n40\n1\n"))
            .find("empty knot domain") != std::string::npos);
  CHECK(errorOf(entities("0\nSPLINE\n71\n3\n" + knots9 + "41\n1\n41\n-1\n41\n1\n41\n1\n41\n1\n" + cps5))
            .find("weight 1 is not positive") != std::string::npos);
}

TEST_CASE("dxf every truncation of a file is an error, never a crash") {
  for (const std::string file : {"slot_bulges_R12.dxf", "splines_R2000.dxf"}) {
    const std::string text = io::readFile(kDir + file);
    const size_t eof = text.rfind("EOF");
    size_t cuts = 0;
    for (size_t i = 0; i < eof; i += 1 + i / 40) {  // every byte early on, then sparser
      ++cuts;
      CHECK_THROWS_AS(io::readDxf(text.substr(0, i), file), io::Error);
    }
    CHECK(cuts > 100);
  }
}
