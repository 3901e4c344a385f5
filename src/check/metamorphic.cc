#include "check/metamorphic.h"

#include <algorithm>
#include <array>
#include <cmath>

#include "check/domain.h"
#include "check/kind_comparisons.h"
#include "kinds/kind_module.h"
#include "oracle/oracle.h"

namespace polyaudit {
namespace {

/// A scale by 2^k: the power of two and its inverse (|k| <= 8: both exact).
struct Scale {
  double by, back;
};

/// Scales v; false unless exact and finite (no overflow, or precision lost to underflow).
bool scale_exact(double& v, Scale k) {
  const double s = v * k.by;
  if (!std::isfinite(s) || s * k.back != v) return false;
  v = s;
  return true;
}

template <class P>
void rotate_reverse(std::vector<P>& poly, Rewrite r, std::uint64_t salt) {
  if (r == Rewrite::reverse)
    std::reverse(poly.begin(), poly.end());
  else
    std::rotate(poly.begin(), poly.begin() + 1 + salt % (poly.size() - 1), poly.end());
}

/// A 3D point, and every point of a list, scaled by 2^k; false unless exact.
bool scale_point3(Point3& p, Scale k) { return scale_exact(p.x, k) && scale_exact(p.y, k) && scale_exact(p.z, k); }
bool scale_points3(std::vector<Point3>& points, Scale k) {
  for (Point3& p : points)
    if (!scale_point3(p, k)) return false;
  return true;
}

/// The power of two a scale rewrite multiplies by: 2^1 .. 2^8 or their inverses.
Scale scale_of(std::uint64_t salt) {
  const int k = int(1 + salt % 8) * (salt & 8 ? -1 : 1);
  return {std::ldexp(1.0, k), std::ldexp(1.0, -k)};
}

/// A 2D case scaled by 2^k: every vertex and the query.
bool scale_points2(Case& c, std::uint64_t salt) {
  const Scale k = scale_of(salt);
  bool ok = true;
  for (Point2& p : c.polygon2) ok = ok && scale_exact(p.x, k) && scale_exact(p.y, k);
  return ok && scale_exact(c.query2.x, k) && scale_exact(c.query2.y, k);
}

}  // namespace

std::string_view name(Rewrite r) {
  switch (r) {
    case Rewrite::rotate: return "rotate";
    case Rewrite::reverse: return "reverse";
    case Rewrite::scale: return "scale";
    case Rewrite::repeat: return "repeat";
  }
  return "?";
}

bool rewrite_case(const Case& c, Rewrite r, std::uint64_t salt, Case* out) {
  const auto rewrite = kind_module(c.kind).rewrite;
  return rewrite && rewrite(c, r, salt, out);
}

namespace kind_rewrites {

bool polygon2(const Case& c, Rewrite r, std::uint64_t salt, Case* out) {
  if (r == Rewrite::repeat) return false;
  *out = c;
  if (r != Rewrite::scale) return rotate_reverse(out->polygon2, r, salt), true;
  return scale_points2(*out, salt);
}

bool rings(const Case& c, Rewrite r, std::uint64_t salt, Case* out) {
  if (r == Rewrite::repeat) return false;
  *out = c;
  if (r == Rewrite::scale) return scale_points2(*out, salt);
  for (std::size_t k = 0; k < ring_count(c); ++k) {  // each ring on its own (reversing all keeps both rules' answers)
    const auto [first, last] = ring_span(c, k);
    Polygon2 ring(c.polygon2.begin() + std::ptrdiff_t(first), c.polygon2.begin() + std::ptrdiff_t(last));
    rotate_reverse(ring, r, salt + k);
    std::copy(ring.begin(), ring.end(), out->polygon2.begin() + std::ptrdiff_t(first));
  }
  return true;
}

bool ray(const Case& c, Rewrite r, std::uint64_t salt, Case* out) {
  if (r == Rewrite::repeat) return false;
  *out = c;
  if (r != Rewrite::scale) return rotate_reverse(out->polygon3, r, salt), true;
  const Scale k = scale_of(salt);
  // the direction too, so that t is unchanged: a declared t range keeps the exact answer
  return scale_points3(out->polygon3, k) && scale_point3(out->ray.origin, k) && scale_point3(out->ray.direction, k);
}

bool mesh(const Case& c, Rewrite r, std::uint64_t salt, Case* out) {
  *out = c;
  std::vector<Face>& f = out->faces;
  switch (r) {
    case Rewrite::repeat: return true;
    case Rewrite::rotate:  // each face's corners, and the order of the faces
      for (Face& g : f) std::rotate(g.begin(), g.begin() + std::ptrdiff_t(1 + salt % 2), g.end());
      std::rotate(f.begin(), f.begin() + std::ptrdiff_t(salt % f.size()), f.end());
      return true;
    case Rewrite::reverse:  // every face turned inward (winding -w: the same side under both rules), in reverse order
      for (Face& g : f) std::swap(g[1], g[2]);
      std::reverse(f.begin(), f.end());
      return true;
    case Rewrite::scale: {
      const Scale k = scale_of(salt);
      return scale_points3(out->polygon3, k) && scale_point3(out->query3, k);
    }
  }
  return false;
}

bool ray_mesh(const Case& c, Rewrite r, std::uint64_t salt, Case* out) {
  if (r == Rewrite::repeat) return false;
  if (r != Rewrite::scale) {  // faces' corners and order turned, or every face reversed
    if (!mesh(c, r, salt, out)) return false;
    const auto n = std::int64_t(c.faces.size()), rotation = std::int64_t(salt % c.faces.size());
    if (c.spawn_face >= 0)  // the face a spawn case leaves, where it went
      out->spawn_face = r == Rewrite::rotate ? (c.spawn_face - rotation + n) % n : n - 1 - c.spawn_face;
    return true;
  }
  *out = c;
  const Scale k = scale_of(salt);  // the direction too: every t stays
  return scale_points3(out->polygon3, k) && scale_point3(out->ray.origin, k) && scale_point3(out->ray.direction, k);
}

bool box(const Case& c, Rewrite r, std::uint64_t salt, Case* out) {
  *out = c;
  std::array<Point3*, 4> points{&out->box.lo, &out->box.hi, &out->ray.origin, &out->ray.direction};
  switch (r) {
    case Rewrite::rotate:  // (x, y, z) -> (y, z, x), once or twice
      for (Point3* p : points)
        for (std::uint64_t k = 0; k <= salt % 2; ++k) *p = {p->y, p->z, p->x};
      return true;
    case Rewrite::reverse: {  // axis a mirrored: the box's corners swap there
      const int a = int(salt % 3);
      const auto axis = [a](Point3& p) -> double& { return a == 0 ? p.x : (a == 1 ? p.y : p.z); };
      std::swap(axis(out->box.lo), axis(out->box.hi));
      for (Point3* p : points) axis(*p) = -axis(*p);
      return true;
    }
    case Rewrite::scale: {
      const Scale k = scale_of(salt);
      for (Point3* p : points)
        if (!scale_point3(*p, k)) return false;
      return true;
    }
    case Rewrite::repeat: return false;
  }
  return false;
}

}  // namespace kind_rewrites

void CaseRewrites::build(const Case& c, std::uint64_t salt) {
  original = &c;
  for (std::size_t k = 0; k < std::size(kAllRewrites); ++k)
    built[k] = rewrite_case(c, kAllRewrites[k], salt, &value[k]);
}

bool asks_rewrites(const Case& c, std::uint64_t index) {
  if (index % kRewriteEvery != 0) return false;
  if (index % kRewriteSampleEvery == 0) return true;
  const auto near = kind_module(c.kind).near_boundary;
  return !near || near(c);
}

std::vector<Inconsistency> find_inconsistencies(const Impl& impl, const Case& c, LazyTruth& truth,
                                                const ImplAnswer& got, std::uint64_t salt, Scratch& s,
                                                std::vector<Inconsistency>* broken) {
  thread_local CaseRewrites rewrites;  // reused: their cases keep their storage
  rewrites.build(c, salt);
  return find_inconsistencies(impl, rewrites, truth, got, s, broken);
}

std::vector<Inconsistency> find_inconsistencies(const Impl& impl, const CaseRewrites& rewrites, LazyTruth& truth,
                                                const ImplAnswer& got, Scratch& s, std::vector<Inconsistency>* broken) {
  std::vector<Inconsistency> out;
  const Case& c = *rewrites.original;
  const KindModule& m = kind_module(c.kind);
  if (!m.rewrite) return out;
  if (!answered(got)) return out;  // a non-answer is never compared, not even with itself
  const auto exact = [&](const Truth& t) { return m.truth_side(t, impl.fill_rule, impl.t_range); };
  // Rays in the plane and degenerate polygons accept any answer, and so do
  // boundary points under policy any: nothing to compare there
  const auto comparable = [&](const Truth& t) {
    if (m.accepts_any_answer(t)) return false;
    // and a conservative test's answer where the exact one is a miss (a hit or a miss, both allowed)
    return !(exact(t) == Side::boundary && impl.policy == Policy::any) &&
           !(exact(t) == Side::outside && impl.policy == Policy::conservative);
  };
  for (std::size_t k = 0; k < std::size(kAllRewrites); ++k) {
    const Rewrite r = kAllRewrites[k];
    const Case& rc = rewrites.value[k];
    if (!rewrites.built[k] || !in_contract(impl, rc)) continue;
    const ImplAnswer again = run_impl(impl, rc, s);
    if (!answered(again)) continue;  // a non-answer: nothing to compare
    if (m.same_answer(again, got)) continue;
    // The same case again must get the same answer, even where any answer would do
    if (r != Rewrite::repeat && !comparable(truth.full())) continue;
    Truth rt = cgal_truth(rc);
    if (exact(rt) != exact(truth.full())) {
      if (broken) broken->push_back({r, rc, std::move(rt), again});
      continue;
    }
    out.push_back({r, rc, std::move(rt), again});
  }
  return out;
}

}  // namespace polyaudit
