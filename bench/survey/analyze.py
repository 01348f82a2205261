#!/usr/bin/python3
"""Summarise a survey run: counts per family, times, rejections judged, engine failures by pattern.

usage: analyze.py RESULTS_DIR INPUTS_DIR  -> writes RESULTS_DIR/summary.txt and RESULTS_DIR/judged.tsv
"""
import csv
import os
import statistics
import sys
from collections import Counter, defaultdict

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))

TOL_TOUCH = 1e-6  # matmesh: loops closer than 1e-6 of the diagonal count as touching


def load(path):
    with open(path) as fh:
        return list(csv.DictReader(fh, delimiter="\t"))


def judge_glyph(row, man):
    import check_glyph
    m = man[row["file"]]
    scale = 1.0 if m["scale"] == "1" else float(m["scale"])
    try:
        c = check_glyph.check(m["font"], m["glyph"], scale)
    except Exception as e:  # noqa: BLE001
        return "unchecked", f"checker failed: {e}"
    facts = (f"contours={c['contours']} crossing={c['crossing']} min_pair/diag={c['min_pair_rel']} "
             f"simple={c['self_simple']} min_self/diag={c['min_self_rel']}")
    bad = []
    if c["crossing"]:
        bad.append("contours cross or share a point")
    elif c["min_pair_rel"] is not None and c["min_pair_rel"] < TOL_TOUCH:
        bad.append("contours closer than 1e-6 diag")
    if not c["self_simple"]:
        bad.append("a contour self-intersects")
    elif c["min_self_rel"] is not None and c["min_self_rel"] < TOL_TOUCH:
        bad.append("a contour comes within 1e-6 diag of itself")
    return ("invalid" if bad else "valid"), ("; ".join(bad) + " | " if bad else "") + facts


def judge_plate(row, man):
    m = man[row["file"]]
    gap = float(m["min_gap_rel"]) if m["min_gap_rel"] != "nan" else float("inf")
    el = float(m["min_elem_rel"])
    facts = f"min_gap/diag={gap:.3g} min_element/diag={el:.3g} kind={m['kind']} style={m['style']} {m['features']}"
    if gap < TOL_TOUCH:
        return "invalid", "loops closer than 1e-6 diag | " + facts
    if el < 1e-9:
        return "valid-tiny-dropped", "valid; an element < 1e-9 diag (dropped by the reader) | " + facts
    if el < TOL_TOUCH:
        return "valid-tolerance-zone", "valid; an element between 1e-9 and 1e-6 diag (below the join tolerance) | " + facts
    return "valid", facts


def main():
    res_dir, in_dir = sys.argv[1], sys.argv[2]
    gman = {r["file"]: r for r in load(os.path.join(in_dir, "glyphs", "manifest.tsv"))}
    pman = {r["file"]: r for r in load(os.path.join(in_dir, "plates", "manifest.tsv"))}
    rows = []
    for name in ("glyphs.tsv", "plates.tsv"):
        p = os.path.join(res_dir, name)
        if os.path.exists(p):
            rows += load(p)
    judged = []
    for r in rows:
        if r["class"] == "ok":
            continue
        if r["file"] in gman:
            v, why = judge_glyph(r, gman)
        else:
            v, why = judge_plate(r, pman)
        judged.append((r, v, why))
    out = []
    fams = sorted({r["family"] for r in rows})
    out.append("== counts per family")
    for f in fams:
        rs = [r for r in rows if r["family"] == f]
        c = Counter(r["class"] for r in rs)
        ts = sorted(float(r["seconds"]) for r in rs)
        mem = max(int(r["maxrss_kb"]) for r in rs)
        out.append(f"{f}: total={len(rs)} " + " ".join(f"{k}={c[k]}" for k in
                   ("ok", "rejected", "engine", "internal", "crash", "timeout", "badjson") if c[k]) +
                   f" | time median={statistics.median(ts):.3f}s p90={ts[int(0.9 * (len(ts) - 1))]:.3f}s "
                   f"max={ts[-1]:.3f}s | max RSS={mem // 1024} MB")
        slow = sorted(rs, key=lambda r: -float(r["seconds"]))[:3]
        out.append("   slowest: " + ", ".join(f"{os.path.basename(r['file'])} {float(r['seconds']):.2f}s" for r in slow))
    out.append("")
    out.append("== rejections (reader/validator), judged by an independent check")
    groups = defaultdict(list)
    for r, v, why in judged:
        if r["class"] == "rejected":
            groups[(r["family"], r["pattern"], v)].append((r, why))
    for (f, pat, v), items in sorted(groups.items()):
        out.append(f"[{f}] {len(items)} x {pat}  ->  input {v}")
        for r, why in items[:3]:
            out.append(f"     e.g. {r['file']}: {why}")
    out.append("")
    out.append("== engine failures by pattern (shape accepted by the reader/validator)")
    groups = defaultdict(list)
    for r, v, why in judged:
        if r["class"] in ("engine", "internal"):
            groups[r["pattern"]].append((r, v, why))
    for pat, items in sorted(groups.items(), key=lambda kv: -len(kv[1])):
        fam = Counter(r["family"] for r, _, _ in items)
        val = Counter(v for _, v, _ in items)
        out.append(f"{len(items)} x {pat}   families={dict(fam)} inputs={dict(val)}")
        for r, v, why in items:
            out.append(f"     {r['file']} ({float(r['seconds']):.2f}s): {r['stderr'].split(': ', 2)[-1]}  [{why}]")
    out.append("")
    out.append("== crashes / timeouts / bad output")
    for r, v, why in judged:
        if r["class"] in ("crash", "timeout", "badjson"):
            out.append(f"  {r['class']} rc={r['rc']} {r['file']}: {r['stderr']}  [{why}]")
    text = "\n".join(out) + "\n"
    open(os.path.join(res_dir, "summary.txt"), "w").write(text)
    with open(os.path.join(res_dir, "judged.tsv"), "w") as fh:
        fh.write("family\tfile\tclass\tpattern\tinput\twhy\tstderr\n")
        for r, v, why in judged:
            fh.write("\t".join([r["family"], r["file"], r["class"], r["pattern"], v, why, r["stderr"]]) + "\n")
    print(text)


if __name__ == "__main__":
    main()
