#!/usr/bin/env python3
"""The smooth 12-lobed star of issue 19 as a Triangle .poly file, for timing `matmesh mat` as a whole process.

n vertices at angles 2*pi*(i + u_i)/n, u_i uniform in +-0.2, radius 1 + 0.35 cos(12 theta + 0.3) plus
low-frequency random terms sum_{k<=40} (0.12/k) N(0,1) cos(k theta + phi_k) plus a jitter of +-0.15 of the
angular spacing, coordinates rounded to 12 decimals. Star-shaped about the origin with strictly increasing
angles, so simple by construction. Deterministic in n and the seed.

usage: bench/smooth_star.py N [SEED] > star.poly
then:  /usr/bin/time -f %e build/matmesh mat star.poly --threshold-angle 180 -o out.json
"""
import math
import random
import sys


def star(n, seed):
    rng = random.Random(seed)
    terms = [(0.12 / k * rng.gauss(0, 1), k, rng.uniform(0, 2 * math.pi)) for k in range(1, 41)]
    spacing = 2 * math.pi / n
    points = []
    for i in range(n):
        theta = spacing * (i + rng.uniform(-0.2, 0.2))
        radius = 1 + 0.35 * math.cos(12 * theta + 0.3) + sum(a * math.cos(k * theta + phi) for a, k, phi in terms)
        radius += rng.uniform(-0.15, 0.15) * spacing
        points.append((round(radius * math.cos(theta), 12), round(radius * math.sin(theta), 12)))
    return points


def main():
    if len(sys.argv) not in (2, 3):
        sys.exit(__doc__)
    n = int(sys.argv[1])
    points = star(n, int(sys.argv[2]) if len(sys.argv) == 3 else 1)
    out = [f"{n} 2 0 1"]
    out += [f"{i + 1} {x!r} {y!r} 1" for i, (x, y) in enumerate(points)]
    out.append(f"{n} 1")
    out += [f"{i + 1} {i + 1} {(i + 1) % n + 1} 1" for i in range(n)]
    out.append("0")
    print("\n".join(out))


if __name__ == "__main__":
    main()
