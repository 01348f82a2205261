// A seeded sweep of small valid shapes through pipeline::run, counting the runs that fail by message
// (numbers replaced by #): polygons with holes, loops of lines and arcs, regular n-gons of 3 to 2000
// sides, rings, slivers of aspect up to 10^3, holes 10^-6 apart, each as it is, scaled by 10^-6 or 10^6
// or shifted 10^5 from the origin, at the default threshold angle or 180°. Shapes that do not validate
// are counted apart (the generators can make touching arcs); every other failure is a bug to shrink.
//
//   mesh_sweep [COUNT [FIRST_SEED]] [-v]     -v prints every failing shape's seed and message
#include <cmath>
#include <cstring>
#include <iostream>
#include <map>
#include <matmesh/pipeline.hpp>
#include <random>
#include <regex>
#include <string>

using namespace matmesh;

namespace {

using Rng = std::mt19937_64;

double uniform(Rng& rng, double lo, double hi) { return std::uniform_real_distribution<double>(lo, hi)(rng); }
double logUniform(Rng& rng, double lo, double hi) { return std::exp(uniform(rng, std::log(lo), std::log(hi))); }

Loop polygon(const std::vector<Vec2>& p) {
  Loop l;
  for (size_t i = 0; i < p.size(); ++i) l.elements.push_back(Line{p[i], p[(i + 1) % p.size()]});
  return l;
}

std::vector<Vec2> regular(Vec2 c, double r, int n, double phase) {
  std::vector<Vec2> p;
  for (int i = 0; i < n; ++i) p.push_back(c + r * Vec2{std::cos(phase + 2 * kPi * i / n), std::sin(phase + 2 * kPi * i / n)});
  return p;
}

// Star-shaped about c (sorted angles), hence simple.
std::vector<Vec2> star(Rng& rng, int n, Vec2 c, double r0, double r1) {
  std::vector<double> a(n);
  for (double& x : a) x = uniform(rng, 0, 2 * kPi);
  std::sort(a.begin(), a.end());
  std::vector<Vec2> p;
  for (int i = 0; i < n; ++i)
    if (i == 0 || a[i] - a[i - 1] > 1e-3) p.push_back(c + uniform(rng, r0, r1) * Vec2{std::cos(a[i]), std::sin(a[i])});
  return p;
}

// Up to four small holes on a row inside a star of radius ≥ 6.
std::vector<Vec2> holeCentre(int h) { return {Vec2{-3.0 + 2.0 * h, 0.4 * (h % 2)}}; }

Shape polygonWithHoles(Rng& rng) {
  Shape s{polygon(star(rng, 5 + static_cast<int>(rng() % 60), {0, 0}, 6, 10)), {}};
  for (int h = 0, holes = static_cast<int>(rng() % 5); h < holes; ++h)
    s.holes.push_back(polygon(star(rng, 3 + static_cast<int>(rng() % 12), holeCentre(h)[0], 0.3, 0.9)));
  return s;
}

// A star whose edges are bent into arcs at random, with round or bent holes.
Shape linesAndArcs(Rng& rng) {
  auto bent = [&rng](const std::vector<Vec2>& p) {
    Loop l;
    for (size_t i = 0; i < p.size(); ++i) {
      const Vec2 a = p[i], b = p[(i + 1) % p.size()];
      if (rng() % 2) l.elements.push_back(Line{a, b});
      else l.elements.push_back(Arc::fromBulge(a, b, (rng() % 2 ? 1 : -1) * uniform(rng, 0.05, 0.4)));
    }
    return l;
  };
  Shape s{bent(star(rng, 3 + static_cast<int>(rng() % 30), {0, 0}, 6, 10)), {}};
  for (int h = 0, holes = static_cast<int>(rng() % 4); h < holes; ++h) {
    const Vec2 c = holeCentre(h)[0];
    if (rng() % 2) s.holes.push_back(Loop{{Arc::circle(c, uniform(rng, 0.2, 0.9))}});
    else s.holes.push_back(bent(star(rng, 3 + static_cast<int>(rng() % 8), c, 0.3, 0.8)));
  }
  return s;
}

Shape regularPolygon(Rng& rng) {
  const int n = static_cast<int>(std::lround(logUniform(rng, 3, 2000)));
  return Shape{polygon(regular({0, 0}, 1, n, uniform(rng, 0, kPi))), {}};
}

// Discs with a round or polygonal hole, concentric or not.
Shape ring(Rng& rng) {
  const double r = uniform(rng, 0.05, 0.95), off = uniform(rng, 0, 0.95) * (1 - r);
  const Vec2 c = off * Vec2{std::cos(uniform(rng, 0, 2 * kPi)), std::sin(uniform(rng, 0, 2 * kPi))};
  if (rng() % 2) return Shape{Loop{{Arc::circle({0, 0}, 1)}}, {Loop{{Arc::circle(c, r)}}}};
  const int n = 3 + static_cast<int>(rng() % 200);
  return Shape{polygon(regular({0, 0}, 1, n, 0)), {polygon(regular(c, r * std::cos(kPi / n), n, uniform(rng, 0, 1)))}};
}

// A rotated thin rectangle, triangle or rhombus of aspect 10 to 10^3.
Shape sliver(Rng& rng) {
  const double aspect = logUniform(rng, 10, 1e3), t = uniform(rng, 0, kPi);
  const Vec2 u{std::cos(t), std::sin(t)}, v{-u.y, u.x};
  const double w = 1.0 / aspect;
  switch (rng() % 3) {
    case 0:
      return Shape{polygon({Vec2{0.0}, u, u + w * v, w * v}), {}};
    case 1:
      return Shape{polygon({Vec2{0.0}, u, uniform(rng, 0, 1) * u + w * v}), {}};
    default:
      return Shape{polygon({Vec2{0.0}, 0.5 * u - w * v, u, 0.5 * u + w * v}), {}};
  }
}

// A plate with two holes (squares, discs or hexagons), or one hole and the outer side, 10^-6 apart.
Shape nearTouching(Rng& rng) {
  // Just above validate's touching tolerance (Tolerances::gap, 10^-6 of the diagonal).
  const double gap = 1e-6 * std::sqrt(52.0) * uniform(rng, 1.5, 3);
  const int kind = static_cast<int>(rng() % 3);
  auto hole = [&](Vec2 c, double r, double phase) {
    if (kind == 0) return polygon({c + Vec2{-r, -r}, c + Vec2{r, -r}, c + Vec2{r, r}, c + Vec2{-r, r}});
    if (kind == 1) return Loop{{Arc::circle(c, r)}};
    return polygon(regular(c, r, 6, phase));
  };
  Shape s{polygon({{-3, -2}, {3, -2}, {3, 2}, {-3, 2}}), {}};
  const double r = uniform(rng, 0.4, 1.0);
  // The hexagons touch along their vertices at phase 0 (vertex to vertex across the gap).
  if (rng() % 3 == 0) {
    s.holes.push_back(hole({3 - r - gap, 0}, r, 0));
  } else {
    s.holes.push_back(hole({-r - gap / 2, uniform(rng, -0.1, 0.1)}, r, 0));
    s.holes.push_back(hole({r + gap / 2, 0}, r, kind == 2 ? kPi : 0));
  }
  return s;
}

Vec2 apply(Vec2 p, double scale, Vec2 shift) { return scale * p + shift; }

Loop transformed(const Loop& l, double scale, Vec2 shift) {
  Loop out;
  for (const Element& e : l.elements) {
    if (const Line* line = std::get_if<Line>(&e)) {
      out.elements.push_back(Line{apply(line->a, scale, shift), apply(line->b, scale, shift)});
    } else if (const Arc* arc = std::get_if<Arc>(&e)) {
      Arc a = *arc;
      a.center = apply(a.center, scale, shift);
      a.start = apply(a.start, scale, shift);
      a.end = apply(a.end, scale, shift);
      a.radius *= scale;
      out.elements.push_back(a);
    }
  }
  return out;
}

constexpr const char* kKinds[] = {"polygon+holes", "lines+arcs", "n-gon", "ring", "sliver", "near-touching"};

// One shape of the sweep, its transform (0 none, 1 scaled 10^-6, 2 scaled 10^6, 3 shifted 10^5) and
// threshold angle, all from the seed.
struct Case {
  Shape shape;
  int kind = 0, transform = 0;
  pipeline::Params params;
};

Case makeCase(long seed) {
  Rng rng(static_cast<uint64_t>(seed));
  Case c;
  c.kind = static_cast<int>(seed % 6);
  Shape s;
  switch (c.kind) {
    case 0: s = polygonWithHoles(rng); break;
    case 1: s = linesAndArcs(rng); break;
    case 2: s = regularPolygon(rng); break;
    case 3: s = ring(rng); break;
    case 4: s = sliver(rng); break;
    default: s = nearTouching(rng); break;
  }
  c.transform = static_cast<int>(rng() % 4);
  const double scale = c.transform == 1 ? 1e-6 : c.transform == 2 ? 1e6 : 1.0;
  const Vec2 shift = c.transform == 3 ? Vec2{1e5, -1e5} : Vec2{0.0};
  c.shape.outer = transformed(s.outer, scale, shift);
  for (const Loop& h : s.holes) c.shape.holes.push_back(transformed(h, scale, shift));
  if (rng() % 2) c.params.mat.threshold_angle_deg = 180.0;
  return c;
}

}  // namespace

#ifndef MESH_SWEEP_NO_MAIN
int main(int argc, char** argv) {
  long count = 600, first = 1;
  bool verbose = false;
  std::vector<long> numbers;
  for (int i = 1; i < argc; ++i) {
    if (!std::strcmp(argv[i], "-v")) verbose = true;
    else numbers.push_back(std::stol(argv[i]));
  }
  if (numbers.size() > 0) count = numbers[0];
  if (numbers.size() > 1) first = numbers[1];
  std::map<std::string, int> failures, invalid_kinds;
  int invalid = 0, ok = 0;
  const std::regex digits("[-+]?[0-9][0-9.e+-]*");
  for (long seed = first; seed < first + count; ++seed) {
    Case c = makeCase(seed);
    io::Drawing drawing;
    drawing.regions.push_back(std::move(c.shape));
    const pipeline::Result r = pipeline::run({"sweep", std::move(drawing)}, c.params);
    if (r.ok()) {
      ++ok;
      continue;
    }
    const std::string what = std::string(kKinds[c.kind]) + " transform " + std::to_string(c.transform) +
                             " TA " + std::to_string(static_cast<int>(c.params.mat.threshold_angle_deg)) +
                             ": " + r.error->what;
    if (r.error->stage == pipeline::Stage::Prepare) {
      ++invalid;
      invalid_kinds[kKinds[c.kind]]++;
      if (verbose) std::cout << "invalid seed " << seed << " " << what << "\n";
      continue;
    }
    failures[std::string(pipeline::stageName(r.error->stage)) + ": " + std::regex_replace(r.error->what, digits, "#")]++;
    if (verbose) std::cout << "seed " << seed << " " << what << "\n";
  }
  std::cout << count << " shapes: " << ok << " meshed, " << invalid << " invalid (prepare), "
            << count - ok - invalid << " failed\n";
  for (const auto& [what, n] : failures) std::cout << "  " << n << "  " << what << "\n";
  std::cout << "invalid by kind:";
  for (const auto& [kind, n] : invalid_kinds) std::cout << " " << kind << " " << n;
  std::cout << "\n";
}
#endif
