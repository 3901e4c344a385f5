#include "polyaudit/check/metamorphic.h"

#include <algorithm>
#include <cmath>

namespace polyaudit {
namespace {

/// Scales v by 2^k; false unless exact and finite (no overflow or precision lost).
bool scale_exact(double& v, int k) {
  const double s = std::ldexp(v, k);
  if (!std::isfinite(s) || std::ldexp(s, -k) != v) return false;
  v = s;
  return true;
}

template <class P>
void rotate_reverse(std::vector<P>& poly, Rewrite r, std::uint64_t salt) {
  if (r == Rewrite::reverse) std::reverse(poly.begin(), poly.end());
  else std::rotate(poly.begin(), poly.begin() + 1 + salt % (poly.size() - 1), poly.end());
}

}  // namespace

std::string_view name(Rewrite r) {
  switch (r) {
    case Rewrite::rotate: return "rotate";
    case Rewrite::reverse: return "reverse";
    case Rewrite::scale: return "scale";
  }
  return "?";
}

bool rewrite_case(const Case& c, Rewrite r, std::uint64_t salt, Case* out) {
  if (!is_point_kind(c.kind) && !is_ray_kind(c.kind)) return false;
  *out = c;
  if (r != Rewrite::scale) {
    if (is_point_kind(c.kind)) rotate_reverse(out->polygon2, r, salt);
    else rotate_reverse(out->polygon3, r, salt);
    return true;
  }
  const int k = int(1 + salt % 8) * (salt & 8 ? -1 : 1);
  bool ok = true;
  for (Point2& p : out->polygon2) ok = ok && scale_exact(p.x, k) && scale_exact(p.y, k);
  for (Point3& p : out->polygon3) ok = ok && scale_exact(p.x, k) && scale_exact(p.y, k) && scale_exact(p.z, k);
  if (is_point_kind(c.kind)) ok = ok && scale_exact(out->query2.x, k) && scale_exact(out->query2.y, k);
  else
    ok = ok && scale_exact(out->ray.origin.x, k) && scale_exact(out->ray.origin.y, k) &&
         scale_exact(out->ray.origin.z, k);
  return ok;
}

}  // namespace polyaudit
