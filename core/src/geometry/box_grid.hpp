// A uniform grid of boxes and segments for finding nearby pairs and answering box queries in about
// linear time on boundary-like inputs (many small elements, a few long ones). Private to the core.
#pragma once

#include <matmesh/geometry.hpp>

#include "huge_pages.hpp"

#include <algorithm>
#include <cstdint>
#include <limits>
#include <utility>
#include <vector>

namespace matmesh {

class BoxGrid {
 public:
  /// A grid over `bounds` sized for about `count` boxes (about one box per cell on even input). Boxes
  /// are stored grown by `eps`, so "overlap" below means "within eps of each other".
  BoxGrid(const Box& bounds, size_t count, double eps = 0.0) : bounds_(bounds), eps_(eps) {
    bounds_.min -= Vec2{eps};
    bounds_.max += Vec2{eps};
    const Vec2 size = bounds_.size();
    const double area = std::max(size.x * size.y, 1e-300);
    double cell = std::sqrt(area / std::max<size_t>(count, 1));
    cell = std::max({cell, size.x / 4096.0, size.y / 4096.0, 1e-300});
    nx_ = std::clamp<long>(static_cast<long>(size.x / cell) + 1, 1, 4096);
    ny_ = std::clamp<long>(static_cast<long>(size.y / cell) + 1, 1, 4096);
    inv_x_ = size.x > 0 ? nx_ / size.x : 0;
    inv_y_ = size.y > 0 ? ny_ / size.y : 0;
    boxes_.reserve(count);
    entries_.reserve(2 * count);
  }

  /// Adds box `b` under `id` (ids are small dense integers, 0..count-1).
  void insert(int id, Box b) {
    long x0, y0, x1, y1;
    range(store(id, b), x0, y0, x1, y1);
    for (long y = y0; y <= y1; ++y) registerRow(id, y, x0, x1);
  }

  /// Adds the segment [a, b] under `id`, registered only in the cells it passes within eps of (a long
  /// diagonal segment would otherwise fill every cell of its box).
  void insertSegment(int id, Vec2 a, Vec2 b) {
    Box box;
    box.add(a), box.add(b);
    long x0, y0, x1, y1;
    range(store(id, box), x0, y0, x1, y1);
    // Row by row, the cells its part in the row's strip meets (cells taken eps larger).
    for (long y = y0; y <= y1; ++y) {
      long ca, cb;
      if (rowSpan(a, b, y, eps_, x0, x1, ca, cb)) registerRow(id, y, ca, cb);
    }
  }

  /// Ends insertion; the queries below need it. Lays the cells out contiguously (a counting sort).
  void finish() {
    offsets_.assign(static_cast<size_t>(nx_ * ny_) + 1, 0);
    for (const auto& [cell, id] : entries_) ++offsets_[cell + 1];
    for (size_t c = 1; c < offsets_.size(); ++c) offsets_[c] += offsets_[c - 1];
    ids_.resize(entries_.size());
    HugeVector<uint32_t> fill(offsets_.begin(), offsets_.end() - 1);
    for (const auto& [cell, id] : entries_) ids_[fill[cell]++] = id;
    entries_.clear();
    entries_.shrink_to_fit();
  }

  /// Calls f(i, j) once for each pair of inserted items within eps of each other (boxes overlapping and
  /// sharing a cell); stops early when f returns false.
  template <class F> void forEachOverlappingPair(F&& f) const {
    std::vector<uint64_t> pairs;
    for (size_t c = 0; c + 1 < offsets_.size(); ++c)
      for (uint32_t a = offsets_[c]; a < offsets_[c + 1]; ++a)
        for (uint32_t b = a + 1; b < offsets_[c + 1]; ++b) {
          if (!boxes_[ids_[a]].overlaps(boxes_[ids_[b]])) continue;
          const uint32_t i = std::min(ids_[a], ids_[b]), j = std::max(ids_[a], ids_[b]);
          pairs.push_back(uint64_t(i) << 32 | j);
        }
    std::sort(pairs.begin(), pairs.end());
    pairs.erase(std::unique(pairs.begin(), pairs.end()), pairs.end());
    for (uint64_t p : pairs)
      if (!f(static_cast<int>(p >> 32), static_cast<int>(p & 0xffffffffu))) return;
  }

  /// Calls f(id) once for each inserted item registered in a cell that may meet the capsule of the
  /// points within `radius` of the segment [a, b], its box meeting the capsule's box; stops early when
  /// f returns false. Row by row, only the cells about the segment: a long diagonal capsule's box holds
  /// far more cells than the capsule.
  template <class F> void queryCapsule(Vec2 a, Vec2 b, double radius, F&& f) const {
    Box cap;
    cap.add(a), cap.add(b);
    cap.min -= Vec2{radius}, cap.max += Vec2{radius};
    queryRows(cap, [&](long y, long x0, long x1, long& ca, long& cb) {
      return rowSpan(a, b, y, radius, x0, x1, ca, cb);
    }, f);
  }

  /// Calls f(id) once for each inserted item registered in a cell that meets the disc about c (its box
  /// meeting the disc's box); stops early when f returns false. Row by row, only the cells about the
  /// disc: a wide disc's box corners can hold many times the elements near the disc.
  template <class F> void queryDisc(Vec2 c, double radius, F&& f) const {
    Box box;
    box.add(c - Vec2{radius});
    box.add(c + Vec2{radius});
    const double h = bounds_.size().y / ny_;
    queryRows(box, [&](long y, long x0, long x1, long& ca, long& cb) {
      // The disc's widest chord within the row's strip.
      const double lo = bounds_.min.y + h * y, hi = lo + h;
      const double dy = c.y < lo ? lo - c.y : c.y > hi ? c.y - hi : 0.0;
      const double half = std::sqrt(std::max(radius * radius - dy * dy, 0.0));
      ca = std::max(x0, cellX(c.x - half)), cb = std::min(x1, cellX(c.x + half));
      return ca <= cb;
    }, f);
  }

  /// Calls f(id, box) once for each item registered in the (2k + 1)² cells about p's cell (fewer at
  /// the grid's sides), with its stored box, and returns a distance from p within which every item lies
  /// in those cells: an item not visited is at least that far from p (infinite where the cells reach
  /// all sides). When f returns false, the visit stops and the distance is 0.
  template <class F> double queryRing(Vec2 p, long k, F&& f) const {
    const long cx = cellX(p.x), cy = cellY(p.y);
    const long x0 = std::max(cx - k, 0L), x1 = std::min(cx + k, nx_ - 1);
    const long y0 = std::max(cy - k, 0L), y1 = std::min(cy + k, ny_ - 1);
    const bool all = visitRows(
        y0, y1, [&](long, long& ca, long& cb) { return ca = x0, cb = x1, true; },
        [&](uint32_t id) { return f(static_cast<int>(id), boxes_[id]); });
    if (!all) return 0.0;
    // The block's sides inside the grid; a cell's side is taken a little inward, as the cell of a
    // coordinate is computed by a rounded product.
    const double w = bounds_.size().x / nx_, h = bounds_.size().y / ny_;
    double reach = std::numeric_limits<double>::infinity();
    if (x0 > 0) reach = std::min(reach, p.x - (bounds_.min.x + (x0 + 0.001) * w));
    if (x1 < nx_ - 1) reach = std::min(reach, bounds_.min.x + (x1 + 0.999) * w - p.x);
    if (y0 > 0) reach = std::min(reach, p.y - (bounds_.min.y + (y0 + 0.001) * h));
    if (y1 < ny_ - 1) reach = std::min(reach, bounds_.min.y + (y1 + 0.999) * h - p.y);
    return std::max(reach, 0.0);
  }

  /// Calls f(id) once for each inserted box overlapping `b`; stops early when f returns false.
  template <class F> void query(const Box& b, F&& f) const {
    queryRows(b, [](long, long x0, long x1, long& ca, long& cb) {
      ca = x0, cb = x1;
      return true;
    }, f);
  }

 private:
  long cellX(double v) const {
    return std::clamp<long>(static_cast<long>((v - bounds_.min.x) * inv_x_), 0, nx_ - 1);
  }
  long cellY(double v) const {
    return std::clamp<long>(static_cast<long>((v - bounds_.min.y) * inv_y_), 0, ny_ - 1);
  }
  // The box queries: f(id) once for each item registered in the cells ca..cb of each row y of `box`'s
  // cells that span(y, x0, x1, ca, cb) gives (false: none), its stored box meeting `box`; until f is
  // false.
  template <class Span, class F> void queryRows(const Box& box, Span&& span, F& f) const {
    long x0, y0, x1, y1;
    range(box, x0, y0, x1, y1);
    visitRows(
        y0, y1, [&](long y, long& ca, long& cb) { return span(y, x0, x1, ca, cb); },
        [&](uint32_t id) { return !boxes_[id].overlaps(box) || f(static_cast<int>(id)); });
  }

  // visit(id) once for each item registered in the cells ca..cb that cells(y, ca, cb) gives for each
  // row y0..y1 (false: none); false as soon as visit is.
  template <class Cells, class Visit> bool visitRows(long y0, long y1, Cells&& cells, Visit&& visit) const {
    ++stamp_;
    if (seen_.size() < boxes_.size()) seen_.resize(boxes_.size(), 0);
    for (long y = y0; y <= y1; ++y) {
      long ca, cb;
      if (!cells(y, ca, cb)) continue;
      // A row's cells lie one after another in ids_.
      for (uint32_t k = offsets_[y * nx_ + ca]; k < offsets_[y * nx_ + cb + 1]; ++k) {
        const uint32_t id = ids_[k];
        if (seen_[id] == stamp_) continue;
        seen_[id] = stamp_;
        if (!visit(id)) return false;
      }
    }
    return true;
  }

  void registerRow(int id, long y, long ca, long cb) {
    for (long x = ca; x <= cb; ++x) entries_.emplace_back(static_cast<uint32_t>(y * nx_ + x), static_cast<uint32_t>(id));
  }

  // Keeps box b of `id`, grown by eps / 2 (so that boxes within eps overlap), and returns it.
  Box store(int id, Box b) {
    b.min -= Vec2{eps_ / 2};
    b.max += Vec2{eps_ / 2};
    if (static_cast<size_t>(id) >= boxes_.size()) boxes_.resize(id + 1);
    boxes_[id] = b;
    return b;
  }

  // The cells ca..cb (within x0..x1) of row y that the points within `pad` of the segment [a, b] may
  // meet: those about its part within `pad` of the row's strip; false when there is no such part.
  bool rowSpan(Vec2 a, Vec2 b, long y, double pad, long x0, long x1, long& ca, long& cb) const {
    const double h = bounds_.size().y / ny_;
    const double lo = bounds_.min.y + h * y - pad, hi = bounds_.min.y + h * (y + 1) + pad;
    double s0 = 0, s1 = 1;
    const double dy = b.y - a.y;
    if (dy != 0) {
      double u = (lo - a.y) / dy, v = (hi - a.y) / dy;
      if (u > v) std::swap(u, v);
      s0 = std::max(s0, u), s1 = std::min(s1, v);
      if (s0 > s1) return false;
    } else if (a.y < lo || a.y > hi) {
      return false;
    }
    const double xa = a.x + s0 * (b.x - a.x), xb = a.x + s1 * (b.x - a.x);
    ca = std::max(x0, cellX(std::min(xa, xb) - pad));
    cb = std::min(x1, cellX(std::max(xa, xb) + pad));
    return ca <= cb;
  }

  void range(const Box& b, long& x0, long& y0, long& x1, long& y1) const {
    x0 = cellX(b.min.x), x1 = cellX(b.max.x), y0 = cellY(b.min.y), y1 = cellY(b.max.y);
  }

  Box bounds_;
  double eps_;
  long nx_ = 1, ny_ = 1;
  double inv_x_ = 0, inv_y_ = 0;
  std::vector<std::pair<uint32_t, uint32_t>> entries_;  // (cell, id) until finish(), in order: 4 KiB pages
  HugeVector<uint32_t> offsets_, ids_;                   // cell c holds ids_[offsets_[c] .. offsets_[c+1])
  HugeVector<Box> boxes_;
  mutable HugeVector<uint32_t> seen_;
  mutable uint32_t stamp_ = 0;
};

}  // namespace matmesh
