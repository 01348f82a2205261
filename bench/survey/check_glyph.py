#!/usr/bin/python3
"""Independent validity check of a glyph outline (fontTools + shapely + numpy, not matmesh).

check(font_stem, glyph_name, scale) -> dict with
  contours, diag, min_pair_rel (smallest distance between two contours / diag), crossing (two
  contours intersect), self_simple (every contour is a simple ring), min_self_rel (closest approach of
  a contour to itself between parts at least 1% of the diagonal apart along it, / diag).
The quadratic segments are flattened into 64 chords each (error far below 1e-6 of the diagonal for
DejaVu's curves at em 2048, relative the same at any scale).
"""
import math
import sys

import numpy as np
from fontTools.pens.recordingPen import DecomposingRecordingPen
from fontTools.ttLib import TTFont
from shapely.geometry import LinearRing, LineString

FONTDIR = "/usr/share/fonts/truetype/dejavu"
_fonts = {}


def contours(stem, glyph, scale=1.0, per_quad=64):
    if stem not in _fonts:
        f = TTFont(f"{FONTDIR}/{stem}.ttf")
        _fonts[stem] = f.getGlyphSet()
    gs = _fonts[stem]
    rp = DecomposingRecordingPen(gs)
    gs[glyph].draw(rp)
    out, cur = [], []
    for op, args in rp.value:
        if op == "moveTo":
            cur = [args[0]]
        elif op == "lineTo":
            cur.append(args[0])
        elif op == "qCurveTo":
            pts = list(args)
            if pts[-1] is None:  # all off-curve contour
                pts = pts[:-1]
                raise NotImplementedError("implied on-curve contour")
            p0 = cur[-1]
            offs, end = pts[:-1], pts[-1]
            # implied on-curve points between consecutive off-curve points
            segs = []
            for i, c in enumerate(offs):
                e = end if i == len(offs) - 1 else ((c[0] + offs[i + 1][0]) / 2, (c[1] + offs[i + 1][1]) / 2)
                segs.append((c, e))
            for c, e in segs:
                for k in range(1, per_quad + 1):
                    t = k / per_quad
                    x = (1 - t) ** 2 * p0[0] + 2 * t * (1 - t) * c[0] + t * t * e[0]
                    y = (1 - t) ** 2 * p0[1] + 2 * t * (1 - t) * c[1] + t * t * e[1]
                    cur.append((x, y))
                p0 = e
        elif op == "curveTo":
            raise NotImplementedError("cubic")
        elif op in ("closePath", "endPath"):
            if len(cur) > 1 and cur[0] == cur[-1]:
                cur.pop()
            out.append([(x * scale, y * scale) for x, y in cur])
            cur = []
    return out


def _point_seg_dist(P, A, B):
    """P: (n,2); A,B: (m,2) -> (n,m) distances"""
    AB = B - A
    L2 = (AB ** 2).sum(1)
    L2[L2 == 0] = 1e-300
    AP = P[:, None, :] - A[None, :, :]
    t = np.clip((AP * AB[None]).sum(2) / L2[None], 0, 1)
    Q = A[None] + t[..., None] * AB[None]
    return np.sqrt(((P[:, None, :] - Q) ** 2).sum(2))


def check(stem, glyph, scale=1.0):
    return check_contours(contours(stem, glyph, scale))


def check_contours(cs):
    allp = np.array([p for c in cs for p in c])
    diag = float(np.hypot(*(allp.max(0) - allp.min(0))))
    res = dict(contours=len(cs), diag=diag)
    rings = [np.array(c + [c[0]]) for c in cs]
    mp, crossing = math.inf, False
    for i in range(len(cs)):
        for j in range(i + 1, len(cs)):
            a, b = rings[i], rings[j]
            d = min(_point_seg_dist(a[:-1], b[:-1], b[1:]).min(), _point_seg_dist(b[:-1], a[:-1], a[1:]).min())
            if LineString(a).intersects(LineString(b)):
                d = 0.0
                crossing = True
            mp = min(mp, d)
    res["min_pair_rel"] = mp / diag if math.isfinite(mp) else None
    res["crossing"] = crossing
    simple, ms = True, math.inf
    for r in rings:
        if len(r) > 3 and not LinearRing(r).is_simple:
            simple = False
        # closest approach between parts >= 1% of diag apart along the contour
        seg = np.sqrt(((r[1:] - r[:-1]) ** 2).sum(1))
        s = np.concatenate([[0], np.cumsum(seg)])
        total = s[-1]
        D = _point_seg_dist(r[:-1], r[:-1], r[1:])
        sp = s[:-1][:, None]
        sa, sb = s[:-1][None, :], s[1:][None, :]
        # arc-length separation between point k and segment j (cyclic)
        da, db = np.abs(sp - sa), np.abs(sp - sb)
        sep = np.minimum(np.minimum(da, total - da), np.minimum(db, total - db))
        mask = sep > 0.01 * diag
        if mask.any():
            ms = min(ms, D[mask].min())
    res["self_simple"] = simple
    res["min_self_rel"] = ms / diag if math.isfinite(ms) else None
    return res


if __name__ == "__main__":
    print(check(sys.argv[1], sys.argv[2], float(sys.argv[3]) if len(sys.argv) > 3 else 1.0))


def check_svg(path):
    """the same checks for a one-path SVG written as absolute M/L/H/V/Q/Z (glyph files, reductions)"""
    import re
    sys.path.insert(0, __import__("os").path.dirname(__import__("os").path.abspath(__file__)))
    from reduce import parse_path
    d = re.search(r' d="([^"]*)"', open(path).read()).group(1)
    cs = []
    for s in parse_path(d):
        cur = [s[0]]
        for seg in s[1:]:
            if seg[0] == "L":
                cur.append((seg[1], seg[2]))
            else:
                p0, c, e = cur[-1], (seg[1], seg[2]), (seg[3], seg[4])
                for k in range(1, 65):
                    t = k / 64
                    cur.append(((1 - t) ** 2 * p0[0] + 2 * t * (1 - t) * c[0] + t * t * e[0],
                                (1 - t) ** 2 * p0[1] + 2 * t * (1 - t) * c[1] + t * t * e[1]))
        if cur[-1] == cur[0]:
            cur.pop()
        cs.append(cur)
    return check_contours(cs)
