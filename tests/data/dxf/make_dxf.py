#!/usr/bin/python3
"""Generates the DXF test drawings in this folder and expected.json (regions and areas per file).

Run once with Debian's python3-ezdxf (`apt-get install python3-ezdxf`, then
`/usr/bin/python3 tests/data/dxf/make_dxf.py`); the generated files are committed, so the test run does
not need ezdxf. Every drawing is written as R12 (where the entities exist in R12: LINE, ARC, CIRCLE,
POLYLINE), R2000, R2010 and R2018, the latter with ezdxf's full set-up of tables, styles and objects.

Expected areas are exact formulas, except for splines: those are integrated numerically here with
ezdxf's own B-spline evaluator (Green's theorem, 1/2 ∮ x dy - y dx, 64-point Gauss-Legendre on 64
pieces of every knot span), independently of matmesh's NURBS code.
"""
import json
import math
import os
import random

import ezdxf
import numpy as np
from ezdxf.math import BSpline

HERE = os.path.dirname(os.path.abspath(__file__))
VERSIONS = ["R12", "R2000", "R2010", "R2018"]
EXPECTED = {}


def new_doc(version):
    # R2018 gets every table, style and object ezdxf knows, as current CAD tools write them.
    return ezdxf.new(version, setup=(version == "R2018"))


def save(doc, name, areas, crlf=False):
    path = os.path.join(HERE, name)
    doc.saveas(path)
    if crlf:
        with open(path, "rb") as f:
            data = f.read().replace(b"\r\n", b"\n").replace(b"\n", b"\r\n")
        with open(path, "wb") as f:
            f.write(data)
    EXPECTED[name] = {"regions": len(areas), "areas": sorted(areas), "area": sum(areas)}


def polyline(msp, version, points, close=True, dxfattribs=None):
    """points: (x, y, bulge) of each vertex; R12 has only the heavy POLYLINE."""
    attribs = dict(dxfattribs or {})
    if version == "R12":
        pl = msp.add_polyline2d([(x, y) for x, y, _ in points], close=close, dxfattribs=attribs)
        for v, (_, _, b) in zip(pl.vertices, points):
            v.dxf.bulge = b
        return pl
    return msp.add_lwpolyline([(x, y, 0, 0, b) for x, y, b in points], format="xyseb", close=close,
                              dxfattribs=attribs)


def spline_area(control_points, degree, knots, weights=None):
    """1/2 ∮ (x y' - y x') dt over the knot domain [knots[degree], knots[n]], closed by the chord from
    the curve's end back to its start (zero for a closed curve)."""
    spline = BSpline(control_points, order=degree + 1, knots=knots, weights=weights)
    xs, ws = np.polynomial.legendre.leggauss(64)
    n = len(control_points)
    breaks = sorted(set(knots[degree:n + 1]))
    total = 0.0
    for a, b in zip(breaks, breaks[1:]):
        for k in range(64):
            lo, hi = a + (b - a) * k / 64, a + (b - a) * (k + 1) / 64
            for x, w in zip(xs, ws):
                t = 0.5 * (lo + hi) + 0.5 * (hi - lo) * x
                p, d = spline.derivative(t, n=1)
                total += 0.5 * (hi - lo) * w * 0.5 * (p.x * d.y - p.y * d.x)
    start, end = spline.point(breaks[0]), spline.point(breaks[-1])
    total += 0.5 * (end.x * start.y - start.x * end.y)
    return abs(total)


def plate(version):
    """A 100 x 60 plate with three circular holes."""
    doc = new_doc(version)
    msp = doc.modelspace()
    polyline(msp, version, [(0, 0, 0), (100, 0, 0), (100, 60, 0), (0, 60, 0)])
    holes = [((20, 30), 5), ((50, 30), 5), ((80, 30), 8)]
    for c, r in holes:
        msp.add_circle(c, r)
    area = 100 * 60 - sum(math.pi * r * r for _, r in holes)
    save(doc, f"plate_holes_{version}.dxf", [area], crlf=(version == "R2010"))


def loose(version):
    """A rounded rectangle (4 LINE + 4 ARC) with a triangular hole of 3 LINEs, all in random order,
    lines in random directions, end points off by up to 1e-8 (the gap tolerance is 1e-6 of the diagonal)."""
    rng = random.Random(20240602)
    doc = new_doc(version)
    msp = doc.modelspace()
    w, h, r = 80.0, 40.0, 10.0
    jitter = lambda: rng.uniform(-1e-8, 1e-8)
    items = []
    for a, b in [((r, 0), (w - r, 0)), ((w, r), (w, h - r)), ((w - r, h), (r, h)), ((0, h - r), (0, r))]:
        items.append(("line", a, b))
    for c, a0 in [((w - r, r), 270), ((w - r, h - r), 0), ((r, h - r), 90), ((r, r), 180)]:
        items.append(("arc", c, a0))
    for a, b in [((30, 10), (50, 10)), ((50, 10), (40, 30)), ((40, 30), (30, 10))]:
        items.append(("line", a, b))
    rng.shuffle(items)
    for kind, p, q in items:
        if kind == "line":
            if rng.random() < 0.5:
                p, q = q, p
            msp.add_line((p[0] + jitter(), p[1] + jitter()), (q[0] + jitter(), q[1] + jitter()))
        else:
            msp.add_arc((p[0] + jitter(), p[1] + jitter()), r, q + jitter(), q + 90 + jitter())
    area = w * h - (4 - math.pi) * r * r - 0.5 * 20 * 20
    save(doc, f"loose_lines_arcs_{version}.dxf", [area])


def slot(version):
    """A rounded slot: straight length 50 between two semicircles of radius 7 (bulge 1)."""
    doc = new_doc(version)
    msp = doc.modelspace()
    L, r = 50.0, 7.0
    polyline(msp, version, [(0, 0, 0), (L, 0, 1), (L, 2 * r, 0), (0, 2 * r, 1)])
    save(doc, f"slot_bulges_{version}.dxf", [L * 2 * r + math.pi * r * r])


def splines(version):
    """Four disjoint regions bounded by splines: a closed periodic cubic (ezdxf's wrapped form), the
    same written in Autodesk's periodic form (n control points, n+1 knots), an exact circle as a closed
    rational quadratic, and a D shape: an open rational cubic closed by a LINE."""
    doc = new_doc(version)
    msp = doc.modelspace()
    areas = []

    star = [(10 + 6 * math.cos(a) * (1 + 0.3 * math.cos(5 * a)), 10 + 6 * math.sin(a) * (1 + 0.3 * math.cos(5 * a)))
            for a in [2 * math.pi * k / 10 for k in range(10)]]
    s = msp.add_spline()
    s.set_closed([(x, y, 0) for x, y in star], degree=3)
    areas.append(spline_area(list(s.control_points), 3, list(s.knots)))

    # Autodesk's periodic form; the area is that of the wrapped equivalent with uniform knots.
    shifted = [(x + 30, y) for x, y in star]
    s = msp.add_spline()
    s.dxf.flags = 1 | 2 | 8  # closed, periodic, planar
    s.dxf.degree = 3
    s.control_points = [(x, y, 0) for x, y in shifted]
    s.knots = [float(k) for k in range(len(shifted) + 1)]
    wrapped = shifted + shifted[:3]
    areas.append(spline_area(wrapped, 3, [float(k) for k in range(len(wrapped) + 4)]))

    # Circle of radius 5 about (55, 10): 9 control points, weights 1, √2/2 alternating.
    c, R, w = (55.0, 10.0), 5.0, math.sqrt(0.5)
    cps = [(c[0] + R * x, c[1] + R * y, 0) for x, y in
           [(1, 0), (1, 1), (0, 1), (-1, 1), (-1, 0), (-1, -1), (0, -1), (1, -1), (1, 0)]]
    s = msp.add_spline()
    s.dxf.flags = 1 | 4 | 8  # closed, rational, planar
    s.dxf.degree = 2
    s.control_points = cps
    s.knots = [0, 0, 0, 1, 1, 2, 2, 3, 3, 4, 4, 4]
    s.weights = [1, w, 1, w, 1, w, 1, w, 1]
    areas.append(math.pi * R * R)

    # D shape: rational cubic from (70, 0) to (70, 20) bulging right, and the LINE back.
    cps = [(70, 0, 0), (80, 0, 0), (85, 10, 0), (80, 20, 0), (70, 20, 0)]
    weights = [1, 2, 0.5, 2, 1]
    s = msp.add_rational_spline(cps, weights, degree=3)
    msp.add_line((70, 20), (70, 0))
    areas.append(spline_area(cps, 3, list(s.knots), weights))
    save(doc, f"splines_{version}.dxf", areas)


def ellipses(version):
    """A full ellipse (rotated 30°) and a half ellipse closed by a LINE along its major axis."""
    doc = new_doc(version)
    msp = doc.modelspace()
    a, b = 10.0, 4.0
    phi = math.radians(30)
    msp.add_ellipse((0, 0), (a * math.cos(phi), a * math.sin(phi)), b / a)
    msp.add_ellipse((30, 0), (a, 0), b / a, start_param=0, end_param=math.pi)
    msp.add_line((20, 0), (40, 0))
    save(doc, f"ellipses_{version}.dxf", [math.pi * a * b, 0.5 * math.pi * a * b])


def regions(version):
    """Three disjoint parts and an island: a square with a square hole holding a disc (even-odd: the
    disc is a region of its own), a triangle of LINEs, a circle."""
    doc = new_doc(version)
    msp = doc.modelspace()
    polyline(msp, version, [(0, 0, 0), (40, 0, 0), (40, 40, 0), (0, 40, 0)])
    polyline(msp, version, [(10, 10, 0), (30, 10, 0), (30, 30, 0), (10, 30, 0)])
    msp.add_circle((20, 20), 5)
    for p, q in [((50, 0), (80, 0)), ((80, 0), (65, 30)), ((65, 30), (50, 0))]:
        msp.add_line(p, q)
    msp.add_circle((100, 20), 8)
    areas = [40 * 40 - 20 * 20, math.pi * 25, 0.5 * 30 * 30, math.pi * 64]
    save(doc, f"regions_{version}.dxf", areas)


def ocs_mirrored(version):
    """A slot whose two half-circle ends are ARCs with extrusion (0, 0, -1), a CIRCLE hole with that
    extrusion, and a second region: an LWPOLYLINE (POLYLINE in R12) with a bulge, extrusion -Z.
    In such an OCS, x is mirrored: the world point (x, y) is (-x, y) and arcs turn clockwise."""
    doc = new_doc(version)
    msp = doc.modelspace()
    down = {"extrusion": (0, 0, -1)}
    L, r = 40.0, 10.0
    msp.add_line((0, 0), (L, 0))
    msp.add_line((L, 2 * r), (0, 2 * r))
    # World arc about (L, r) from -90° to 90° counter-clockwise: in the OCS its centre is (-L, r) and
    # it runs counter-clockwise from 180° - 90° to 180° + 90°.
    msp.add_arc((-L, r), r, 90, 270, dxfattribs=down)
    # World arc about (0, r) from 90° to 270°: OCS centre (0, r), angles 180° - 270° .. 180° - 90°.
    msp.add_arc((0, r), r, -90, 90, dxfattribs=down)
    msp.add_circle((-L / 2, r), 4, dxfattribs=down)
    # World square (60..80) x (0..20) with its top edge bulged outwards (semicircle), OCS x negated.
    pts = [(-60, 0, 0), (-80, 0, 0), (-80, 20, 0), (-60, 20, 0)]
    # The OCS segment (-80, 20) -> (-60, 20) runs right; bulging upwards is clockwise there (bulge -1),
    # and counter-clockwise in the world, where the same edge runs left from (80, 20) to (60, 20).
    pts[2] = (-80, 20, -1)
    polyline(msp, version, pts, dxfattribs=down)
    areas = [L * 2 * r + math.pi * r * r - math.pi * 16, 20 * 20 + 0.5 * math.pi * 100]
    save(doc, f"ocs_mirrored_{version}.dxf", areas)


def offset_plate():
    """A 10 x 6 plate with a hole, placed at (250000, 125000): float (libdime's dxfdouble) keeps about
    0.016 there, 1e-3 of the plate, so this guards reading the coordinates at double precision."""
    doc = new_doc("R2018")
    msp = doc.modelspace()
    x0, y0 = 250000.123456, 125000.654321
    msp.add_lwpolyline([(x0, y0), (x0 + 10, y0), (x0 + 10, y0 + 6), (x0, y0 + 6)], close=True)
    msp.add_circle((x0 + 5, y0 + 3), 1.5)
    save(doc, "offset_plate_R2018.dxf", [60 - math.pi * 2.25])


def cad_quirks():
    """What current CAD files carry besides geometry: TEXT, MTEXT, HATCH, DIMENSION, a block and an
    INSERT, paper-space entities, extended data, and an XRECORD with values outside libdime's integer
    ranges (280 = 200, 70 = 40000), which make dime abort the whole file. One square region counts."""
    doc = ezdxf.new("R2018", setup=True)
    msp = doc.modelspace()
    line = msp.add_line((0, 0), (10, 0))
    line.set_xdata("ACAD", [(1000, "note"), (1040, 3.5), (1070, 5), (1071, 123456)])
    msp.add_line((10, 0), (10, 10))
    msp.add_line((10, 10), (0, 10))
    msp.add_line((0, 10), (0, 0))
    msp.add_text("hello").set_placement((1, 1))
    msp.add_mtext("two\\Plines")
    hatch = msp.add_hatch(color=2)
    hatch.paths.add_polyline_path([(0, 0), (1, 0), (1, 1)], is_closed=True)
    msp.add_linear_dim(base=(0, 13), p1=(0, 10), p2=(10, 10)).render()
    block = doc.blocks.new("BOLT")
    block.add_circle((0, 0), 1)
    msp.add_blockref("BOLT", (50, 50))
    doc.layout("Layout1").add_circle((0, 0), 3)
    xrecord = doc.objects.add_xrecord(doc.rootdict.dxf.handle)
    xrecord.reset([(1, "x"), (280, 200), (70, 40000), (90, 5)])
    save(doc, "cad_quirks_R2018.dxf", [100.0])


def main():
    for v in VERSIONS:
        plate(v)
        loose(v)
        slot(v)
        regions(v)
        ocs_mirrored(v)
        if v != "R12":
            splines(v)
            ellipses(v)
    offset_plate()
    cad_quirks()
    with open(os.path.join(HERE, "expected.json"), "w") as f:
        json.dump(EXPECTED, f, indent=1, sort_keys=True)
        f.write("\n")


if __name__ == "__main__":
    main()
