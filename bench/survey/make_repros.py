#!/usr/bin/python3
"""Reduce every engine failure / crash / timeout of a survey run and keep 1-3 smallest per pattern.

usage: make_repros.py MATMESH RESULTS_DIR REPRO_DIR
Reads RESULTS_DIR/judged.tsv (analyze.py). For each failing input: reduce.py (contours/features
deleted while the same error pattern persists; SVG also segment-reduced). Keeps per pattern the 3
smallest distinct reductions in REPRO_DIR/<slug>/ and writes REPRO_DIR/README.md (engine part; the
hand-made cases of REPRO_DIR/handmade/ are described in REPRO_DIR/handmade/README.md).
"""
import csv
import os
import re
import shutil
import subprocess
import sys
from collections import defaultdict

HERE = os.path.dirname(os.path.abspath(__file__))
sys.path.insert(0, HERE)
import check_glyph  # noqa: E402


def slug(p):
    s = re.sub(r"[^a-z0-9]+", "-", p.lower()).strip("-")
    return s[:60]


def msg_of(binary, path):
    p = subprocess.run([binary, "mat", path, "-o", "/tmp/matmesh-repro-out.json"], capture_output=True, text=True,
                       timeout=120)
    lines = [l for l in p.stderr.splitlines() if l.startswith("error:")]
    return p.returncode, (lines[0] if lines else p.stderr.strip())


def size_of(path):
    if path.endswith(".svg"):
        from reduce import parse_path
        d = re.search(r' d="([^"]*)"', open(path).read()).group(1)
        subs = parse_path(d)
        return len(subs), sum(len(s) - 1 for s in subs)
    import dxftool
    _, feats, _ = dxftool.read(path)
    return len(feats), len(feats)


def main():
    binary, res, repro = sys.argv[1:4]
    binary = os.path.abspath(binary)
    work = os.path.join(res, "reduced")
    os.makedirs(work, exist_ok=True)
    rows = list(csv.DictReader(open(os.path.join(res, "judged.tsv")), delimiter="\t"))
    bad = [r for r in rows if r["class"] in ("engine", "internal", "crash", "timeout", "badjson")]
    by = defaultdict(list)
    for r in bad:
        src = r["file"]
        base = os.path.basename(src)
        stem, ext = os.path.splitext(base)
        if r["class"] in ("timeout", "crash", "badjson"):
            by[r["class"] + ": " + r["pattern"]].append(dict(src=src, files=[src], why=r["why"], size=size_of(src)))
            continue
        c_out = os.path.join(work, stem + ".contours" + ext)
        s_out = os.path.join(work, stem + ".min" + ext)
        args = [sys.executable, os.path.join(HERE, "reduce.py"), binary, src, c_out]
        if ext == ".svg":
            args.append(s_out)
        subprocess.run(args, capture_output=True, text=True, timeout=1800)
        files = [c_out] + ([s_out] if ext == ".svg" and os.path.exists(s_out) else [])
        by[r["pattern"]].append(dict(src=src, files=files, why=r["why"], size=size_of(files[-1])))
    if os.path.exists(repro):
        for name in os.listdir(repro):
            if name != "handmade":
                p = os.path.join(repro, name)
                shutil.rmtree(p) if os.path.isdir(p) else os.unlink(p)
    os.makedirs(repro, exist_ok=True)
    lines = ["# matmesh medial-axis engine failures: reduced reproducers", "",
             "Each input is accepted by `matmesh info` (reader and validator) and checked valid independently "
             "(shapely/numpy on the flattened outline for SVG: simple contours, no two closer than 1e-6 of the "
             "diagonal; DXF plates: valid by construction, clearances computed exactly by the generator). "
             "`*.contours.*` = the original glyph/plate with contours/holes deleted while the same error persists; "
             "`*.min.svg` = additionally with path segments deleted (the subpath stays closed by Z).", "",
             "Run: `matmesh mat FILE -o out.json` (exit 1, the message below).", ""]
    for pat, items in sorted(by.items(), key=lambda kv: -len(kv[1])):
        d = os.path.join(repro, slug(pat))
        os.makedirs(d, exist_ok=True)
        items.sort(key=lambda it: (it["size"][1], it["size"][0]))
        chosen, seen = [], set()
        fams = {}
        for it in items:  # the smallest of each family (glyphs, plates) first
            fams.setdefault("plates" if it["src"].endswith(".dxf") else "glyphs", it)
        for it in list(fams.values()):
            chosen.append(it)
            seen.add(os.path.basename(it["src"]).split("_U")[-1])
        for it in items:
            if it in chosen or len(chosen) >= 3:
                continue
            key = os.path.basename(it["src"]).split("_U")[-1]  # same glyph in another font: skip
            if key in seen and len(items) > 3:
                continue
            seen.add(key)
            chosen.append(it)
            if len(chosen) == 3:
                break
        lines.append(f"## `{pat}` ({len(items)} inputs in the survey)")
        lines.append("")
        for it in chosen:
            for f in it["files"]:
                dst = os.path.join(d, os.path.basename(f))
                shutil.copy(f, dst)
                rc, m = msg_of(binary, dst)
                extra = ""
                if dst.endswith(".svg"):
                    c = check_glyph.check_svg(dst)
                    extra = (f"; independent check: {c['contours']} contour(s), simple={c['self_simple']}, "
                             f"crossing={c['crossing']}, min gap/diag={c['min_pair_rel']}")
                n, segs = size_of(dst)
                rel = os.path.relpath(dst, repro)
                lines.append(f"- `{rel}` (from `{it['src']}`; {n} contour(s)/feature(s), {segs} segment(s)/entities{extra})")
                lines.append(f"  - `matmesh mat {rel} -o out.json` -> exit {rc}: `{m.replace(dst, rel)}`")
        lines.append("")
    lines.append("See handmade/README.md for hand-written minimal cases (JSON/DXF) of the plate failures and "
                 "for validator false positives found by the survey.")
    open(os.path.join(repro, "README.md"), "w").write("\n".join(lines) + "\n")
    print("\n".join(lines))


if __name__ == "__main__":
    main()
