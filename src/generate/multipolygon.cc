// Multipolygons on the integer grid: an outer ring with holes and islands,
// placed to touch, share edges and nest exactly, then the magnitude maps.
#include <algorithm>
#include <cmath>

#include "shapes.h"

namespace polyaudit::gen {
namespace {

using Ring = std::vector<IPoint>;

Ring rectangle(std::int64_t x0, std::int64_t y0, std::int64_t x1, std::int64_t y1) {
  return {{x0, y0}, {x1, y0}, {x1, y1}, {x0, y1}};  // anticlockwise
}

Ring reversed(Ring r) {
  std::reverse(r.begin(), r.end());
  return r;
}

/// The holes, islands and odd rings inside the outer rectangle [0, w] x [0, h].
struct Layout {
  Ring outer;
  std::vector<Ring> inner;  ///< holes clockwise, islands anticlockwise (GeoJSON)
  CaseClasses classes = 0;
};

Layout layout(Rng& rng) {
  const std::int64_t w = 8 * rng.range(2, 8), h = 8 * rng.range(2, 8);
  Layout l;
  l.outer = rectangle(0, 0, w, h);
  const std::int64_t x0 = rng.range(1, w / 4), x1 = rng.range(w / 2, w - 1), y0 = rng.range(1, h / 4),
                     y1 = rng.range(h / 2, h - 1);
  switch (rng.below(7)) {
    case 0:  // one plain hole
      l.inner.push_back(reversed(rectangle(x0, y0, x1, y1)));
      break;
    case 1:  // a triangular hole touching the outer ring at its corner
      l.inner.push_back(reversed(Ring{{0, 0}, {x1, y0}, {x0, y1}}));
      add(l.classes, CaseClass::hole_touching);
      break;
    case 2: {  // a hole on the bottom edge: sharing an edge (outer gets its vertices) or only collinear
      const bool shared = rng.chance(1, 2);
      if (shared) l.outer = {{0, 0}, {x0, 0}, {x1, 0}, {w, 0}, {w, h}, {0, h}};
      l.inner.push_back(reversed(rectangle(x0, 0, x1, y1)));
      add(l.classes, CaseClass::hole_on_outer);
      break;
    }
    case 3:  // a hole with an island, and sometimes a hole in the island
      l.inner.push_back(reversed(rectangle(x0, y0, x1, y1)));
      l.inner.push_back(rectangle(x0 + 1, y0 + 1, x1 - 1, y1 - 1));
      if (x1 - x0 > 4 && y1 - y0 > 4 && rng.chance(1, 2))
        l.inner.push_back(reversed(rectangle(x0 + 2, y0 + 2, x1 - 2, y1 - 2)));
      add(l.classes, CaseClass::island);
      break;
    case 4:  // two holes side by side, sharing an edge with each other
      l.inner.push_back(reversed(rectangle(x0, y0, (x0 + x1) / 2, y1)));
      l.inner.push_back(reversed(rectangle((x0 + x1) / 2, y0, x1, y1)));
      break;
    case 5:  // the same hole twice: even-odd and non-zero both count it twice
      l.inner.push_back(reversed(rectangle(x0, y0, x1, y1)));
      l.inner.push_back(l.inner.back());
      add(l.classes, CaseClass::repeated_ring);
      break;
    default: {  // a ring of zero area: collinear, or a repeated vertex
      const IPoint a{x0, y0}, b{x1, y1};
      l.inner.push_back(Ring{a, b, {2 * b.first - a.first, 2 * b.second - a.second}});
      if (rng.chance(1, 2)) l.inner.back() = Ring{a, b, a};
      l.inner.push_back(reversed(rectangle(x0, y1, x1, h - 1)));
      add(l.classes, CaseClass::zero_area_ring);
      break;
    }
  }
  return l;
}

}  // namespace

MultipolygonShape make_multipolygon(Rng& rng) {
  Layout l = layout(rng);
  // A random exact integer map of determinant +-1 or +-2, so the rings are not always axis-aligned
  std::int64_t m[2][2] = {{1, 0}, {0, 1}};
  if (rng.chance(2, 3)) m[0][1] = rng.range(-2, 2), m[1][0] = rng.chance(1, 2) ? 0 : rng.range(-1, 1);
  if (m[0][0] * m[1][1] - m[0][1] * m[1][0] == 0) m[1][0] = 0;
  const bool flip = rng.chance(1, 4);    // against GeoJSON's orientation: the non-zero rule sees winding -1
  const bool closed = rng.chance(1, 6);  // GeoJSON's closed rings: a zero-length closing edge
  MultipolygonShape s;
  s.classes = l.classes;
  if (flip) add(s.classes, CaseClass::clockwise);
  if (closed) add(s.classes, CaseClass::closed_ring);
  auto emit = [&](const Ring& r) {
    Ring ring = flip ? reversed(r) : r;
    std::rotate(ring.begin(), ring.begin() + std::ptrdiff_t(rng.below(ring.size())), ring.end());
    if (closed) ring.push_back(ring.front());
    for (auto [x, y] : ring) s.xy.push_back({double(m[0][0] * x + m[0][1] * y), double(m[1][0] * x + m[1][1] * y)});
    s.ring_start.push_back(s.xy.size());
  };
  s.ring_start = {0};
  emit(l.outer);
  for (const Ring& r : l.inner) emit(r);
  if (m[0][0] * m[1][1] - m[0][1] * m[1][0] < 0) add(s.classes, CaseClass::clockwise);
  return s;
}

}  // namespace polyaudit::gen
