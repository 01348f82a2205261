#!/usr/bin/python3
"""Export DejaVu glyph outlines as SVG files (one <path>, font units, y flipped to SVG y-down).

usage: gen_glyphs.py OUTDIR
Writes OUTDIR/<font>/<font>_U<hex>.svg for each glyph with contours, plus OUTDIR/scaled/ with a few
dozen glyphs at em = 1e-3 and em = 1e6. Also writes OUTDIR/manifest.tsv (file, font, codepoint, glyph,
scale, contours). Deterministic.
"""
import os
import sys

from fontTools.pens.svgPathPen import SVGPathPen
from fontTools.pens.transformPen import TransformPen
from fontTools.pens.recordingPen import DecomposingRecordingPen
from fontTools.ttLib import TTFont

FONTDIR = "/usr/share/fonts/truetype/dejavu"
FONTS = ["DejaVuSans.ttf", "DejaVuSerif.ttf", "DejaVuSans-Bold.ttf", "DejaVuSansMono.ttf",
         "DejaVuSerif-Italic.ttf", "DejaVuSans-Oblique.ttf",
         "DejaVuSerif-Bold.ttf"]


def codepoints():
    cps = list(range(0x21, 0x7F))                      # printable ASCII
    cps += list(range(0xA1, 0x100))                    # Latin-1 supplement (letters and signs)
    cps += list(range(0x100, 0x150))                   # a part of Latin Extended-A
    cps += [c for c in range(0x391, 0x3CA) if c != 0x3A2]  # Greek
    cps += list(range(0x410, 0x450))                   # Cyrillic basic
    cps += [0x2020, 0x2021, 0x2030, 0x20AC, 0x2122, 0x221E, 0x2248, 0x2260, 0x25CF, 0x2605, 0x263A,
            0x2660, 0x2663, 0x2665, 0x2666, 0x266A, 0x2318, 0x2766]  # assorted symbols
    return cps


def fmt(v):
    v = float(v)
    if v == int(v) and abs(v) < 1e15:
        return str(int(v))
    return repr(v)


def glyph_path(glyphset, name, scale):
    # y flip: SVG y-down; scale the whole glyph (em = unitsPerEm * scale)
    pen = SVGPathPen(glyphset, ntos=fmt)
    tpen = TransformPen(pen, (scale, 0, 0, -scale, 0, 0))
    glyphset[name].draw(tpen)
    return pen.getCommands()


def count_contours(glyphset, name):
    rp = DecomposingRecordingPen(glyphset)
    glyphset[name].draw(rp)
    return sum(1 for op, _ in rp.value if op in ("closePath", "endPath"))


def write_svg(path, d):
    with open(path, "w") as f:
        f.write('<svg xmlns="http://www.w3.org/2000/svg">\n'
                f'<path fill-rule="nonzero" d="{d}"/>\n</svg>\n')


def main():
    out = sys.argv[1]
    os.makedirs(out, exist_ok=True)
    man = open(os.path.join(out, "manifest.tsv"), "w")
    man.write("file\tfont\tcodepoint\tglyph\tscale\tcontours\n")
    total = 0
    for fontfile in FONTS:
        font = TTFont(os.path.join(FONTDIR, fontfile))
        cmap = font.getBestCmap()
        gs = font.getGlyphSet()
        stem = fontfile[:-4]
        d_out = os.path.join(out, stem)
        os.makedirs(d_out, exist_ok=True)
        for cp in codepoints():
            name = cmap.get(cp)
            if name is None:
                continue
            n = count_contours(gs, name)
            if n == 0:
                continue
            d = glyph_path(gs, name, 1.0)
            fn = os.path.join(d_out, f"{stem}_U{cp:04X}.svg")
            write_svg(fn, d)
            man.write(f"{fn}\t{stem}\t{cp:04X}\t{name}\t1\t{n}\n")
            total += 1
    # scaled copies: em = 1e-3 and em = 1e6
    s_out = os.path.join(out, "scaled")
    os.makedirs(s_out, exist_ok=True)
    picks = "AaBbegOo08@&%$QRS" + "\u00e9\u00df\u03a9\u0416\u0444"
    for fontfile in ["DejaVuSans.ttf", "DejaVuSerif-Italic.ttf"]:
        font = TTFont(os.path.join(FONTDIR, fontfile))
        upem = font["head"].unitsPerEm
        cmap = font.getBestCmap()
        gs = font.getGlyphSet()
        stem = fontfile[:-4]
        for em, tag in ((1e-3, "tiny"), (1e6, "huge")):
            for ch in picks:
                cp = ord(ch)
                name = cmap[cp]
                d = glyph_path(gs, name, em / upem)
                fn = os.path.join(s_out, f"{stem}_{tag}_U{cp:04X}.svg")
                write_svg(fn, d)
                man.write(f"{fn}\t{stem}\t{cp:04X}\t{name}\t{em / upem!r}\t{count_contours(gs, name)}\n")
                total += 1
    man.close()
    print(f"{total} glyph files in {out}")


if __name__ == "__main__":
    main()
