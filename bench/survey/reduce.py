#!/usr/bin/python3
"""Reduce a failing input by deleting parts (SVG subpaths or DXF features) while `matmesh mat` still
fails with the same error pattern.

usage: reduce.py MATMESH INPUT OUTPUT [OUTPUT_SEGMENTS]
OUTPUT: fewest subpaths/features; for SVG with OUTPUT_SEGMENTS, that file also has segments deleted.
The pattern is that of the first run (runner.pattern_of); greedy ddmin: chunks, then single parts.
"""
import os
import re
import subprocess
import sys
import tempfile

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
import dxftool  # noqa: E402
from runner import pattern_of  # noqa: E402


def run(binary, path):
    with tempfile.TemporaryDirectory() as d:
        p = subprocess.run([binary, "mat", path, "-o", os.path.join(d, "o.json")], capture_output=True,
                           text=True, timeout=120)
    lines = [l for l in p.stderr.splitlines() if l.startswith("error:")]
    return p.returncode, (lines[0] if lines else "")


def parse_path(d):
    """absolute M/L/H/V/Q/Z path (as SVGPathPen writes it) -> [[(x0, y0), seg...]], seg = ('L', x, y)
    or ('Q', cx, cy, x, y)"""
    toks = re.findall(r"[MLHVQZ]|-?[0-9.]+(?:e-?[0-9]+)?", d)
    subs, cmd, i, cur = [], None, 0, (0.0, 0.0)
    while i < len(toks):
        t = toks[i]
        if t in "MLHVQZ":
            cmd = t
            i += 1
            if t == "Z":
                cur = subs[-1][0]
                continue
        nums = lambda k: [float(x) for x in toks[i:i + k]]
        if cmd == "M":
            x, y = nums(2); i += 2
            subs.append([(x, y)]); cur = (x, y); cmd = "L"
        elif cmd == "L":
            x, y = nums(2); i += 2
            subs[-1].append(("L", x, y)); cur = (x, y)
        elif cmd == "H":
            (x,) = nums(1); i += 1
            subs[-1].append(("L", x, cur[1])); cur = (x, cur[1])
        elif cmd == "V":
            (y,) = nums(1); i += 1
            subs[-1].append(("L", cur[0], y)); cur = (cur[0], y)
        elif cmd == "Q":
            cx, cy, x, y = nums(4); i += 4
            subs[-1].append(("Q", cx, cy, x, y)); cur = (x, y)
    return subs


def fmt_path(subs):
    f = lambda v: repr(v) if v != int(v) else str(int(v))
    out = []
    for s in subs:
        out.append(f"M{f(s[0][0])} {f(s[0][1])}")
        for seg in s[1:]:
            out.append(seg[0] + " ".join(f(v) for v in seg[1:]))
        out.append("Z")
    return "".join(out)


def write_svg(subs, out):
    open(out, "w").write('<svg xmlns="http://www.w3.org/2000/svg">\n<path fill-rule="nonzero" d="' +
                         fmt_path(subs) + '"/>\n</svg>\n')


def svg_parts(path):
    text = open(path).read()
    d = re.search(r' d="([^"]*)"', text).group(1)
    return parse_path(d), write_svg


def svg_segment_parts(subs):
    """second stage: every segment of every subpath is a part (a subpath keeps its start point)"""
    parts = [(k, j) for k, s in enumerate(subs) for j in range(1, len(s))]

    def write(ps, out):
        keep = set(ps)
        new = []
        for k, s in enumerate(subs):
            segs = [s[j] for j in range(1, len(s)) if (k, j) in keep]
            if segs:
                new.append([s[0]] + segs)
        write_svg(new, out)
    return parts, write


def dxf_parts(path):
    head, feats, tail = dxftool.read(path)
    return feats, lambda parts, out: dxftool.write(out, head, parts, tail)


def main():
    binary, src, dst = sys.argv[1:4]
    ext = os.path.splitext(src)[1]
    parts, write = svg_parts(src) if ext == ".svg" else dxf_parts(src)
    rc, msg = run(binary, src)
    want = pattern_of(msg)
    is_engine = "medial axis of region" in msg
    tmp = dst + ".try" + ext
    state = {"write": write}

    def fails(ps):
        if not ps:
            return False
        state["write"](ps, tmp)
        rc2, m2 = run(binary, tmp)
        return rc2 == rc and pattern_of(m2) == want and (("medial axis of region" in m2) == is_engine)

    parts = ddmin(parts, fails)
    if ext == ".svg" and len(sys.argv) > 4:
        # argv[4]: also keep the segment-level reduction there (dst stays contour-level)
        write(parts, dst)
        dst = sys.argv[4]
        write(parts, tmp)
        subs = parse_path(re.search(r' d="([^"]*)"', open(tmp).read()).group(1))
        parts, write = svg_segment_parts(subs)
        state["write"] = write
        parts = ddmin(parts, fails)
    write(parts, dst)
    if os.path.exists(tmp):
        os.unlink(tmp)
    rc3, m3 = run(binary, dst)
    print(f"{len(parts)} parts; rc={rc3}; {m3}")


def ddmin(parts, fails):
    n = 2
    while len(parts) >= 2:
        chunk = max(1, len(parts) // n)
        reduced = False
        for start in range(0, len(parts), chunk):
            cand = parts[:start] + parts[start + chunk:]
            if fails(cand):
                parts = cand
                n = max(n - 1, 2)
                reduced = True
                break
        if not reduced:
            if chunk == 1:
                break
            n = min(n * 2, len(parts))
    return parts


if __name__ == "__main__":
    main()
