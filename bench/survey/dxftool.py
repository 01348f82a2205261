#!/usr/bin/python3
"""Split an ASCII DXF file into features (one entity, or POLYLINE+VERTEX..+SEQEND) and write subsets.

As a module: read(path) -> (head_lines, features, tail_lines); write(path, head, feats, tail).
"""
import sys


def read(path):
    lines = open(path).read().split("\n")
    if lines and lines[-1] == "":
        lines.pop()
    pairs = [(lines[i].strip(), lines[i + 1]) for i in range(0, len(lines) - 1, 2)]
    # find ENTITIES section
    start = None
    for i in range(len(pairs) - 1):
        if pairs[i] == ("0", "SECTION") and pairs[i + 1][0] == "2" and pairs[i + 1][1].strip() == "ENTITIES":
            start = i + 2
            break
    end = start
    while not (pairs[end][0] == "0" and pairs[end][1].strip() == "ENDSEC"):
        end += 1
    head, body, tail = pairs[:start], pairs[start:end], pairs[end:]
    ents = []
    for code, val in body:
        if code == "0":
            ents.append([(code, val)])
        else:
            ents[-1].append((code, val))
    feats = []
    for e in ents:
        name = e[0][1].strip()
        if name in ("VERTEX", "SEQEND") and feats:
            feats[-1].extend(e)
        else:
            feats.append(list(e))
    return head, feats, tail


def write(path, head, feats, tail):
    out = []
    for part in [head] + feats + [tail]:
        for c, v in part:
            out += [c, v]
    open(path, "w").write("\n".join(out) + "\n")


if __name__ == "__main__":
    # dxftool.py IN OUT i j k ...  : keep only features i, j, k (0-based)
    h, f, t = read(sys.argv[1])
    keep = [int(x) for x in sys.argv[3:]]
    write(sys.argv[2], h, [f[i] for i in keep], t)
    print(len(f), "features in input")
