#!/usr/bin/python3
"""Seeded generator of DXF drawings of mechanical plates (the common CAD case).

usage: gen_plates.py OUTDIR [N=360] [FIRST_SEED=1]

Each plate: an outline (rectangle, rounded rectangle, stadium, L, U/notch, tab, comb, angled polygon)
with tangent fillets (convex and concave; radii at random, some close to half a wall / notch width),
slots (two lines + two semicircles), circular holes (some grids of 100+ holes, some very close to the
outline or to each other). Entities: LINE/ARC, LWPOLYLINE with bulges, R12 POLYLINE/VERTEX with bulges,
CIRCLE, and circles as 2-vertex bulge polylines; mixed per feature, shuffled order and directions.

Every drawing is valid by construction: clearances between all loops are computed exactly (point to
line/arc distances) and kept >= MIN_GAP_REL x diagonal (well above matmesh's 1e-6 touching tolerance),
fillets never overrun their edges. OUTDIR/manifest.tsv records seed, template, features and the
smallest clearance of each file, so a rejection can be judged.
"""
import math
import os
import random
import sys

MIN_GAP_REL = 2e-5  # smallest loop-to-loop clearance relative to the bounding-box diagonal

# ---------------------------------------------------------------- geometry


def sub(a, b): return (a[0] - b[0], a[1] - b[1])
def add(a, b): return (a[0] + b[0], a[1] + b[1])
def mul(a, s): return (a[0] * s, a[1] * s)
def dot(a, b): return a[0] * b[0] + a[1] * b[1]
def cross(a, b): return a[0] * b[1] - a[1] * b[0]
def norm(a): return math.hypot(a[0], a[1])
def unit(a): n = norm(a); return (a[0] / n, a[1] / n)
def left(a): return (-a[1], a[0])


def seg_dist(p, a, b):
    ab = sub(b, a)
    L2 = dot(ab, ab)
    t = 0.0 if L2 == 0 else max(0.0, min(1.0, dot(sub(p, a), ab) / L2))
    return norm(sub(p, add(a, mul(ab, t))))


def ang_in(a, a0, sweep):
    """angle a within the CCW sweep from a0 (sweep > 0)"""
    d = (a - a0) % (2 * math.pi)
    return d <= sweep + 1e-15


def arc_dist(p, el):
    _, c, r, a0, sweep, s, e = el  # sweep signed (+ccw)
    d = sub(p, c)
    a = math.atan2(d[1], d[0])
    if sweep >= 0:
        inside = ang_in(a, a0, sweep)
    else:
        inside = ang_in(a, a0 + sweep, -sweep)
    if inside:
        return abs(norm(d) - r)
    return min(norm(sub(p, s)), norm(sub(p, e)))


def elem_dist(p, el):
    if el[0] == "L":
        return seg_dist(p, el[1], el[2])
    return arc_dist(p, el)


def loop_dist(p, loop):
    return min(elem_dist(p, e) for e in loop)


def start_of(el): return el[1] if el[0] == "L" else el[5]
def end_of(el): return el[2] if el[0] == "L" else el[6]


def arc_el(c, r, a0, sweep):
    s = (c[0] + r * math.cos(a0), c[1] + r * math.sin(a0))
    e = (c[0] + r * math.cos(a0 + sweep), c[1] + r * math.sin(a0 + sweep))
    return ("A", c, r, a0, sweep, s, e)


def fillet_polygon(pts, radii):
    """CCW polygon pts, radius per corner (0 = sharp). Returns elements (lines and tangent arcs) or
    None if a fillet does not fit."""
    n = len(pts)
    tangents = []  # per corner: (t_in, t_out, arc or None)
    for i in range(n):
        p0, p, p1 = pts[i - 1], pts[i], pts[(i + 1) % n]
        d1, d2 = unit(sub(p, p0)), unit(sub(p1, p))
        turn = math.atan2(cross(d1, d2), dot(d1, d2))  # + left (convex for CCW)
        r = radii[i]
        if r <= 0 or abs(turn) < 1e-12:
            tangents.append((p, p, None, 0.0))
            continue
        t = r * math.tan(abs(turn) / 2)
        t1, t2 = sub(p, mul(d1, t)), add(p, mul(d2, t))
        nrm = left(d1) if turn > 0 else mul(left(d1), -1)
        c = add(t1, mul(nrm, r))
        a0 = math.atan2(t1[1] - c[1], t1[0] - c[0])
        arc = arc_el(c, r, a0, turn)
        # use the exact tangent points as the arc's end points (as CAD does up to rounding)
        arc = ("A", c, r, a0, turn, t1, t2)
        tangents.append((t1, t2, arc, t))
    els = []
    for i in range(n):
        j = (i + 1) % n
        _, t_out, arc, ti = tangents[i]
        t_in_next, _, _, tj = tangents[j]
        L = norm(sub(pts[j], pts[i]))
        if ti + tj > L * (1 + 1e-12):
            return None
        if arc is not None:
            els.append(arc)
        if norm(sub(t_in_next, t_out)) > 1e-12 * L:
            els.append(("L", t_out, t_in_next))
    return els


def loop_area(loop):
    """signed area of a closed loop of lines and arcs (Green)"""
    A = 0.0
    for e in loop:
        if e[0] == "L":
            A += 0.5 * cross(e[1], e[2])
        else:
            _, c, r, a0, sw, s_, en = e
            A += 0.5 * cross(s_, en) + 0.5 * r * r * (sw - math.sin(sw))
    return A


def polygon_area(pts):
    return 0.5 * sum(cross(pts[i - 1], pts[i]) for i in range(len(pts)))


def near_half(rng, w):
    """a radius close to w/2: exactly, 1e-9..1e-2 below, or a bit below"""
    k = rng.random()
    if k < 0.2:
        return w / 2
    if k < 0.8:
        return w / 2 * (1 - 10 ** rng.uniform(-9, -2))
    return w / 2 * rng.uniform(0.8, 0.99)


# ---------------------------------------------------------------- outlines (CCW polygons + radii)


def outline(rng):
    kind = rng.choice(["rect", "rounded", "rounded", "stadium", "L", "U", "U", "tab", "comb", "angled"])
    W = rng.uniform(20, 300)
    H = rng.uniform(20, 200)
    feats = []
    if kind == "rect":
        pts = [(0, 0), (W, 0), (W, H), (0, H)]
        radii = [0] * 4
    elif kind == "rounded":
        pts = [(0, 0), (W, 0), (W, H), (0, H)]
        rc = rng.choice([rng.uniform(0.5, 10), rng.uniform(0.5, 0.5 * min(W, H)), near_half(rng, min(W, H))])
        radii = [rc] * 4 if rng.random() < 0.7 else [rng.uniform(0, 0.5 * min(W, H)) for _ in range(4)]
        feats.append(f"rc={rc:.6g}")
    elif kind == "stadium":
        H = min(W, H)
        pts = [(0, 0), (W, 0), (W, H), (0, H)]
        radii = [H / 2] * 4
    elif kind == "L":
        a, b = rng.uniform(0.2, 0.8) * W, rng.uniform(0.2, 0.8) * H
        pts = [(0, 0), (W, 0), (W, b), (a, b), (a, H), (0, H)]
        wall = min(b, a)
        radii = [rng.uniform(0, 0.3) * min(W, H) for _ in range(6)]
        radii[3] = rng.uniform(0, 0.5) * min(W - a, H - b)  # concave fillet
        if rng.random() < 0.5:
            radii[2] = radii[4] = near_half(rng, wall)  # outer corners of the thin arms
            radii[1] = radii[5] = 0.0
            feats.append("arm_fillet~half")
    elif kind == "U":
        w = rng.uniform(0.1, 0.6) * W           # notch width
        depth = rng.uniform(0.2, 0.9) * H
        x0 = rng.uniform(0.05, 0.95 - w / W) * W
        pts = [(0, 0), (W, 0), (W, H), (x0 + w, H), (x0 + w, H - depth), (x0, H - depth), (x0, H), (0, H)]
        radii = [rng.uniform(0, 0.2) * min(W, H) for _ in range(8)]
        rn = near_half(rng, w) if rng.random() < 0.7 else rng.uniform(0, 0.5) * w
        radii[4] = radii[5] = rn               # concave fillets at the notch bottom
        tl, tr = x0, W - x0 - w                 # wall thicknesses
        radii[6] = near_half(rng, tl) if rng.random() < 0.5 else rng.uniform(0, 0.5) * tl
        radii[7] = min(radii[7], tl - radii[6]) if tl - radii[6] > 0 else 0
        radii[3] = near_half(rng, tr) if rng.random() < 0.5 else rng.uniform(0, 0.5) * tr
        radii[2] = min(radii[2], tr - radii[3]) if tr - radii[3] > 0 else 0
        feats.append(f"notch_w={w:.6g},rn/w={rn / w:.12g}")
    elif kind == "tab":
        t = rng.uniform(0.05, 0.4) * H         # tab thickness
        L = rng.uniform(0.1, 0.6) * W
        y0 = rng.uniform(0.05, 0.95) * (H - t)
        pts = [(0, 0), (W, 0), (W, y0), (W + L, y0), (W + L, y0 + t), (W, y0 + t), (W, H), (0, H)]
        rt = near_half(rng, t)
        radii = [rng.uniform(0, 0.2) * min(W, H) for _ in range(8)]
        radii[3] = radii[4] = rt
        radii[2] = min(rng.uniform(0, 0.3) * t, y0 * 0.9, radii[2])
        radii[5] = min(rng.uniform(0, 0.3) * t, (H - y0 - t) * 0.9, radii[5])
        radii[1] = min(radii[1], y0 - radii[2]) if y0 - radii[2] > 0 else 0
        radii[6] = min(radii[6], H - y0 - t - radii[5]) if H - y0 - t - radii[5] > 0 else 0
        feats.append(f"tab_t={t:.6g},rt/t={rt / t:.12g}")
    elif kind == "comb":
        k = rng.randint(2, 6)
        base = rng.uniform(0.2, 0.5) * H
        pitch = W / k
        tooth = rng.uniform(0.2, 0.8) * pitch
        pts = [(0, 0), (W, 0)]
        radii = [rng.uniform(0, 0.1) * min(W, H), 0]
        # teeth from right to left along the top
        xs = []
        for i in range(k - 1, -1, -1):
            xr = (i + 1) * pitch - (pitch - tooth) / 2
            xs.append((xr, xr - tooth))
        pts = [(0, 0), (W, 0), (W, base)]
        radii = [rng.uniform(0, 0.1) * base, rng.uniform(0, 0.1) * base, 0]
        rtooth = near_half(rng, tooth) if rng.random() < 0.6 else rng.uniform(0, 0.5) * tooth
        gapw = pitch - tooth
        rgap = near_half(rng, gapw) if rng.random() < 0.5 else rng.uniform(0, 0.5) * gapw
        for (xr, xl) in xs:
            pts += [(xr, base), (xr, H), (xl, H), (xl, base)]
            radii += [min(rgap, H - base - rtooth), rtooth, rtooth, min(rgap, H - base - rtooth)]
        pts.append((0, base))
        radii.append(0)
        # drop collinear duplicates at the ends (W, base) vs first tooth etc. handled by fillet code
        cleaned, cr = [], []
        for p, r in zip(pts, radii):
            if cleaned and norm(sub(p, cleaned[-1])) < 1e-12:
                continue
            cleaned.append(p)
            cr.append(r)
        pts, radii = cleaned, cr
        # edge segments between teeth must hold both gap fillets
        feats.append(f"teeth={k},tooth={tooth:.6g},rt/t={rtooth / tooth:.12g},gap={gapw:.6g},rg/g={rgap / gapw:.12g}")
    else:  # angled: a convex-ish polygon with chamfers and one reflex notch
        n = rng.randint(5, 9)
        R = min(W, H) / 2
        angs = sorted(rng.uniform(0, 2 * math.pi) for _ in range(n))
        pts = [(R + R * rng.uniform(0.6, 1.0) * math.cos(a), R + R * rng.uniform(0.6, 1.0) * math.sin(a)) for a in angs]
        radii = [rng.uniform(0, 0.15) * R for _ in range(n)]
        W = H = 2 * R
    return kind, pts, radii, feats


# ---------------------------------------------------------------- features


def place_circles(rng, loops, box, diag, count, near_frac, rmin, rmax):
    """circles not closer than the minimum gap to any loop; some deliberately very close."""
    circles = []
    x0, y0, x1, y1 = box
    tries = 0
    min_gap = MIN_GAP_REL * diag
    while len(circles) < count and tries < count * 200:
        tries += 1
        c = (rng.uniform(x0, x1), rng.uniform(y0, y1))
        if not inside(c, loops[0]) or any(inside(c, l) for l in loops[1:]):
            continue
        dmin = min(loop_dist(c, l) for l in loops)
        for (cc, rr) in circles:
            dmin = min(dmin, norm(sub(c, cc)) - rr)
        if dmin <= min_gap + rmin:
            continue
        if rng.random() < near_frac:
            gap = diag * 10 ** rng.uniform(math.log10(MIN_GAP_REL) + 0.05, -2.5)
            r = dmin - gap
            if r < rmin or r > rmax * 3:
                r = min(rng.uniform(rmin, rmax), dmin - min_gap * 2)
        else:
            r = min(rng.uniform(rmin, rmax), dmin - min_gap * 2)
        if r < rmin * 0.5 or r <= 0:
            continue
        circles.append((c, r))
    return circles


def inside(p, loop):
    """point in the region of a closed loop of lines/arcs: ray casting on a fine polyline"""
    poly = flatten(loop, 64)
    x, y = p
    inside_ = False
    n = len(poly)
    for i in range(n):
        (xa, ya), (xb, yb) = poly[i - 1], poly[i]
        if (ya > y) != (yb > y):
            xi = xa + (y - ya) * (xb - xa) / (yb - ya)
            if xi > x:
                inside_ = not inside_
    return inside_


def flatten(loop, per_arc):
    out = []
    for e in loop:
        if e[0] == "L":
            out.append(e[1])
        else:
            _, c, r, a0, sw, s, _ = e
            k = max(2, int(per_arc * abs(sw) / (2 * math.pi)) + 1)
            out.append(s)
            for i in range(1, k):
                a = a0 + sw * i / k
                out.append((c[0] + r * math.cos(a), c[1] + r * math.sin(a)))
    return out


def slot_loop(c, L, w, ang):
    d = (math.cos(ang), math.sin(ang))
    n = left(d)
    r = w / 2
    a = sub(c, mul(d, L / 2))
    b = add(c, mul(d, L / 2))
    p1, p2 = sub(a, mul(n, r)), sub(b, mul(n, r))
    p3, p4 = add(b, mul(n, r)), add(a, mul(n, r))
    base = math.atan2(-n[1], -n[0])
    return [("L", p1, p2), ("A", b, r, base, math.pi, p2, p3), ("L", p3, p4),
            ("A", a, r, base + math.pi, math.pi, p4, p1)], (a, b, r)


def capsule_gap(cap, loops, circles, caps):
    """smallest distance from a capsule to loops (sampled along the axis, with a safety margin)"""
    a, b, r = cap
    L = norm(sub(b, a))
    k = max(20, int(L / r * 8))
    best = float("inf")
    for i in range(k + 1):
        p = add(a, mul(sub(b, a), i / k))
        for l in loops:
            best = min(best, loop_dist(p, l) - r)
        for (cc, rr) in circles:
            best = min(best, norm(sub(p, cc)) - rr - r)
        for (a2, b2, r2) in caps:
            best = min(best, seg_seg_dist(a, b, a2, b2) - r - r2)
    step = L / k
    return best - step  # conservative: the sampled minimum overestimates by at most step/2 * ...


def seg_seg_dist(a, b, c, d):
    def inter(p1, p2, p3, p4):
        d1, d2 = cross(sub(p4, p3), sub(p1, p3)), cross(sub(p4, p3), sub(p2, p3))
        d3, d4 = cross(sub(p2, p1), sub(p3, p1)), cross(sub(p2, p1), sub(p4, p1))
        return d1 * d2 < 0 and d3 * d4 < 0
    if inter(a, b, c, d):
        return 0.0
    return min(seg_dist(a, c, d), seg_dist(b, c, d), seg_dist(c, a, b), seg_dist(d, a, b))


# ---------------------------------------------------------------- DXF writing


def f(v):
    return repr(float(v))


class Dxf:
    def __init__(self, rng, version):
        self.rng = rng
        self.version = version  # "AC1009" (R12) or "AC1015" (R2000)
        self.ents = []
        self.handle = 0x100

    def _h(self):
        self.handle += 1
        return f"{self.handle:X}"

    def _common(self, name, sub_):
        if self.version == "AC1009":
            return [("0", name), ("8", "0")]
        return [("0", name), ("5", self._h()), ("100", "AcDbEntity"), ("8", "0"), ("100", sub_)]

    def line(self, p, q):
        if self.rng.random() < 0.5:
            p, q = q, p
        g = self._common("LINE", "AcDbLine")
        g += [("10", f(p[0])), ("20", f(p[1])), ("30", "0.0"), ("11", f(q[0])), ("21", f(q[1])), ("31", "0.0")]
        self.ents.append(g)

    def arc(self, el):
        _, c, r, a0, sw, s, e = el
        if sw < 0:
            a0, sw = a0 + sw, -sw
        g = self._common("ARC", "AcDbCircle")
        g += [("10", f(c[0])), ("20", f(c[1])), ("30", "0.0"), ("40", f(r))]
        if self.version != "AC1009":
            g += [("100", "AcDbArc")]
        d0 = math.degrees(a0) % 360.0
        d1 = (d0 + math.degrees(sw)) % 360.0
        g += [("50", f(d0)), ("51", f(d1))]
        self.ents.append(g)

    def circle(self, c, r):
        g = self._common("CIRCLE", "AcDbCircle")
        g += [("10", f(c[0])), ("20", f(c[1])), ("30", "0.0"), ("40", f(r))]
        self.ents.append(g)

    def loose(self, loop):
        for e in loop:
            if e[0] == "L":
                self.line(e[1], e[2])
            else:
                self.arc(e)

    def _verts(self, loop):
        if self.rng.random() < 0.5:  # reverse the loop: CW polylines are common
            loop = [rev(e) for e in reversed(loop)]
        vs = []
        for e in loop:
            b = 0.0 if e[0] == "L" else math.tan(e[4] / 4)
            vs.append((start_of(e), b))
        k = self.rng.randrange(len(vs))
        return vs[k:] + vs[:k]

    def lwpoly(self, loop):
        vs = self._verts(loop)
        if self.version == "AC1009":
            return self.poly12(vs)
        g = self._common("LWPOLYLINE", "AcDbPolyline")
        g += [("90", str(len(vs))), ("70", "1"), ("43", "0.0")]
        for (p, b) in vs:
            g += [("10", f(p[0])), ("20", f(p[1]))]
            if b != 0.0:
                g += [("42", f(b))]
        self.ents.append(g)

    def poly12(self, vs):
        g = self._common("POLYLINE", "AcDb2dPolyline")
        g += [("66", "1"), ("10", "0.0"), ("20", "0.0"), ("30", "0.0"), ("70", "1")]
        self.ents.append(g)
        for (p, b) in vs:
            v = self._common("VERTEX", "AcDbVertex")
            v += [("10", f(p[0])), ("20", f(p[1])), ("30", "0.0")]
            if b != 0.0:
                v += [("42", f(b))]
            self.ents.append(v)
        self.ents.append(self._common("SEQEND", "AcDbSeqEnd")[:2] + ([] if self.version == "AC1009" else []))

    def text(self):
        lines = ["0", "SECTION", "2", "HEADER", "9", "$ACADVER", "1", self.version, "9", "$INSUNITS", "70", "4",
                 "0", "ENDSEC", "0", "SECTION", "2", "ENTITIES"]
        order = list(range(len(self.ents)))
        # keep POLYLINE/VERTEX/SEQEND runs together while shuffling whole features
        groups, cur = [], []
        for i in order:
            name = self.ents[i][0][1]
            if name in ("VERTEX", "SEQEND"):
                cur.append(i)
            else:
                if cur:
                    groups.append(cur)
                cur = [i]
        if cur:
            groups.append(cur)
        self.rng.shuffle(groups)
        for grp in groups:
            for i in grp:
                for code, val in self.ents[i]:
                    lines += [code, val]
        lines += ["0", "ENDSEC", "0", "EOF"]
        return "\n".join(lines) + "\n"


def rev(e):
    if e[0] == "L":
        return ("L", e[2], e[1])
    _, c, r, a0, sw, s, en = e
    return ("A", c, r, a0 + sw, -sw, en, s)


def translate_loop(loop, o):
    out = []
    for e in loop:
        if e[0] == "L":
            out.append(("L", add(e[1], o), add(e[2], o)))
        else:
            _, c, r, a0, sw, s, en = e
            out.append(("A", add(c, o), r, a0, sw, add(s, o), add(en, o)))
    return out


# ---------------------------------------------------------------- one plate


def make_plate(seed):
    rng = random.Random(seed)
    for _ in range(100):
        kind, pts, radii, feats = outline(rng)
        if polygon_area(pts) <= 0:
            pts = pts[::-1]
            radii = radii[::-1]
        els = fillet_polygon(pts, radii)
        if els is not None:
            break
    xs = [p[0] for p in pts]
    ys = [p[1] for p in pts]
    box = (min(xs), min(ys), max(xs), max(ys))
    diag = math.hypot(box[2] - box[0], box[3] - box[1])
    loops = [els]
    # slots
    caps = []
    nslots = rng.choice([0, 0, 1, 2, 3, 5])
    for _ in range(nslots * 20):
        if len(caps) >= nslots:
            break
        w = rng.uniform(0.01, 0.08) * diag
        L = rng.uniform(0.5, 4) * w
        c = (rng.uniform(box[0], box[2]), rng.uniform(box[1], box[3]))
        if not inside(c, els):
            continue
        ang = rng.choice([0.0, math.pi / 2, rng.uniform(0, math.pi)])
        sl, cap = slot_loop(c, L, w, ang)
        if capsule_gap(cap, loops, [], caps) > MIN_GAP_REL * diag * 3:
            loops.append(sl)
            caps.append(cap)
    # holes
    mode = rng.random()
    if mode < 0.15:
        count = rng.randint(100, 400)  # perforated plate
        rmax = diag * 0.01
        rmin = diag * 0.001
        near = 0.05
        tag = "many"
    elif mode < 0.3:
        count = rng.randint(1, 8)
        rmin, rmax, near = diag * 0.005, diag * 0.08, 0.9
        tag = "near"
    else:
        count = rng.randint(0, 25)
        rmin, rmax, near = diag * 0.003, diag * 0.05, 0.2
        tag = "some"
    circles = []
    if tag == "many" and rng.random() < 0.5:
        # a regular grid of holes
        pitch = rng.uniform(0.02, 0.05) * diag
        r = pitch * rng.uniform(0.15, 0.45)
        gx = box[0] + pitch
        while gx < box[2]:
            gy = box[1] + pitch
            while gy < box[3]:
                c = (gx, gy)
                if inside(c, els) and not any(inside(c, l) for l in loops[1:]):
                    dmin = min(loop_dist(c, l) for l in loops)
                    for a, b, rr in caps:
                        dmin = min(dmin, seg_dist(c, a, b) - rr)
                    if dmin - r > MIN_GAP_REL * diag * 2:
                        circles.append((c, r))
                gy += pitch
            gx += pitch
        tag = "grid"
    # loops for clearance = outline + slots; place circles against them and each other
    more = place_circles(rng, loops, box, diag, count, near, rmin, rmax)
    for c, r in more:
        if all(norm(sub(c, cc)) - rr - r > MIN_GAP_REL * diag * 2 for cc, rr in circles):
            circles.append((c, r))
    # smallest clearance (exact for circles, sampled for slots)
    gaps = []
    for i, (c, r) in enumerate(circles):
        gaps.append(loop_dist(c, els) - r)
        for a, b, rr in caps:
            gaps.append(seg_dist(c, a, b) - rr - r)
    # circle-circle: check neighbours cheaply
    cs = sorted(circles)
    for i in range(len(cs)):
        for j in range(i + 1, len(cs)):
            if cs[j][0][0] - cs[i][0][0] > 0.2 * diag:
                break
            gaps.append(norm(sub(cs[i][0], cs[j][0])) - cs[i][1] - cs[j][1])
    for k, (a, b, r) in enumerate(caps):
        m = 4000
        best = min(loop_dist(add(a, mul(sub(b, a), i / m)), els) for i in range(m + 1))
        gaps.append(best - r - norm(sub(b, a)) / m)  # a lower bound (distance is 1-Lipschitz)
        for (a2, b2, r2) in caps[k + 1:]:
            gaps.append(seg_seg_dist(a, b, a2, b2) - r - r2)
    min_gap = min(gaps) / diag if gaps else float("nan")
    # entity style and placement
    style = rng.choice(["loose", "lwpoly", "mixed", "r12poly"])
    version = "AC1009" if style == "r12poly" or (style == "loose" and rng.random() < 0.5) else "AC1015"
    offset = (0.0, 0.0) if rng.random() < 0.7 else (rng.uniform(-5000, 5000), rng.uniform(-5000, 5000))
    dxf = Dxf(rng, version)
    all_loops = [translate_loop(l, offset) for l in loops]
    for i, l in enumerate(all_loops):
        s = style if style != "mixed" else rng.choice(["loose", "lwpoly"])
        if s == "loose":
            dxf.loose(l)
        else:
            dxf.lwpoly(l)
    for c, r in circles:
        c = add(c, offset)
        if style in ("lwpoly", "mixed") and rng.random() < 0.2:
            # a circle as two semicircle bulges
            a = rng.uniform(0, 2 * math.pi)
            p = (c[0] + r * math.cos(a), c[1] + r * math.sin(a))
            q = (c[0] - r * math.cos(a), c[1] - r * math.sin(a))
            dxf.lwpoly([("A", c, r, a, math.pi, p, q), ("A", c, r, a + math.pi, math.pi, q, p)])
        else:
            dxf.circle(c, r)
    lens = [norm(sub(e[2], e[1])) if e[0] == "L" else abs(e[4]) * e[2] for e in els]
    min_elem_rel = min(lens) / diag
    area = loop_area(els) - sum(abs(loop_area(l)) for l in loops[1:]) - sum(math.pi * r * r for _, r in circles)
    info = dict(seed=seed, kind=kind, style=style, version=version, holes=len(circles), slots=len(caps),
                hole_mode=tag, outline_elements=len(els), min_gap_rel=min_gap, features=";".join(feats),
                offset=f"{offset[0]:.3f},{offset[1]:.3f}", diag=diag, area=repr(area), min_elem_rel=min_elem_rel)
    return dxf.text(), info


def main():
    out = sys.argv[1]
    n = int(sys.argv[2]) if len(sys.argv) > 2 else 360
    first = int(sys.argv[3]) if len(sys.argv) > 3 else 1
    os.makedirs(out, exist_ok=True)
    keys = None
    with open(os.path.join(out, "manifest.tsv"), "w") as man:
        for seed in range(first, first + n):
            text, info = make_plate(seed)
            fn = os.path.join(out, f"plate_{seed:04d}.dxf")
            with open(fn, "w") as fh:
                fh.write(text)
            if keys is None:
                keys = list(info)
                man.write("file\t" + "\t".join(keys) + "\n")
            man.write(fn + "\t" + "\t".join(str(info[k]) for k in keys) + "\n")
    print(f"{n} plates in {out}")


if __name__ == "__main__":
    main()
