#include "generate/byte_decoder.h"

#include <bit>
#include <cfloat>
#include <cmath>
#include <cstring>

namespace polyaudit {
namespace {

constexpr double kSpecial[32] = {0.0,           -0.0,       0.5,      1.0,       -1.0,       12.0,        24.0,
                                 17.3,          8.8,        12.1,     0.1,       1.0 / 3,    1e15,        1e6,
                                 0x1p40,        -0x1p40,    0x1p-500, 0x1p-1074, -0x1p-1074, DBL_MIN,     DBL_MIN / 2,
                                 0x1p-1022 * 3, 0x1p500,    0x1p-26,  0x1p26,    0x1p-53,    1 + 0x1p-52, 1 - 0x1p-53,
                                 0x1p1000,      -0x1p-1000, 0.75,     3.0};

struct Bytes {
  const std::uint8_t* data;
  std::size_t size, pos = 0;
  std::uint8_t next() { return pos < size ? data[pos++] : 0; }
};

double nudge(double v, int k) {
  for (int i = 0; i < std::abs(k); ++i) v = std::nextafter(v, k > 0 ? INFINITY : -INFINITY);
  return std::isfinite(v) ? v : 0.0;
}

double decode_value(Bytes& in, const std::vector<double>& earlier) {
  const std::uint8_t op = in.next();
  if (op < 128) return double(int(op) - 64);
  if (op < 160) return earlier.empty() ? 0.0 : earlier[(op - 128) % earlier.size()];
  if (op < 192) return kSpecial[op - 160];
  if (op < 224) return std::ldexp(double(std::int8_t(in.next())), int(op) - 208);
  if (op < 255) return nudge(earlier.empty() ? 0.0 : earlier.back(), std::int8_t(in.next()));
  std::uint8_t raw[8];
  for (auto& b : raw) b = in.next();
  double d;
  std::memcpy(&d, raw, 8);
  return std::isfinite(d) ? d : 0.0;
}

void encode_value(std::vector<std::uint8_t>& out, double v) {
  out.push_back(255);
  std::uint8_t raw[8];
  std::memcpy(raw, &v, 8);
  out.insert(out.end(), raw, raw + 8);
}

}  // namespace

Case decode_case(Kind kind, const std::uint8_t* data, std::size_t size) {
  Bytes in{data, size};
  Case c;
  c.kind = kind;
  std::vector<double> v;
  auto next = [&] {
    v.push_back(decode_value(in, v));
    return v.back();
  };
  if (is_rings_kind(kind)) {  // a ring count, then each ring's vertex count and vertices
    const std::size_t rings = 1 + in.next() % 8;
    c.ring_start = {0};
    for (std::size_t k = 0; k < rings; ++k) {
      const std::size_t m = 3 + in.next() % 61;
      for (std::size_t i = 0; i < m; ++i) c.polygon2.push_back({next(), next()});
      c.ring_start.push_back(c.polygon2.size());
    }
    c.query2 = {next(), next()};
    return c;
  }
  const std::size_t n = is_triangle_kind(kind) ? 3 : 3 + in.next() % 126;
  if (is_planar_kind(kind)) {
    for (std::size_t i = 0; i < n; ++i) c.polygon2.push_back({next(), next()});
    c.query2 = {next(), next()};
    return c;
  }
  for (std::size_t i = 0; i < n; ++i) c.polygon3.push_back({next(), next(), next()});
  if (is_ray_kind(kind)) {
    c.ray.origin = {next(), next(), next()};
    c.ray.direction = {next(), next(), next()};
    return c;
  }
  c.query3 = {next(), next(), next()};
  // the transform: bytes left over perturb the identity, entry by entry
  for (auto& row : c.transform.m)
    for (double& e : row)
      if (in.pos < in.size) e = next();
  return c;
}

std::vector<std::uint8_t> encode_case(const Case& c) {
  std::vector<std::uint8_t> out;
  if (is_rings_kind(c.kind)) {
    out.push_back(std::uint8_t(ring_count(c) - 1));
    for (std::size_t k = 0; k < ring_count(c); ++k) {
      const auto [first, last] = ring_span(c, k);
      out.push_back(std::uint8_t(last - first - 3));
      for (std::size_t i = first; i < last; ++i) encode_value(out, c.polygon2[i].x), encode_value(out, c.polygon2[i].y);
    }
    encode_value(out, c.query2.x), encode_value(out, c.query2.y);
    return out;
  }
  if (!is_triangle_kind(c.kind))
    out.push_back(std::uint8_t((is_planar_kind(c.kind) ? c.polygon2.size() : c.polygon3.size()) - 3));
  if (is_planar_kind(c.kind)) {
    for (Point2 p : c.polygon2) encode_value(out, p.x), encode_value(out, p.y);
    encode_value(out, c.query2.x), encode_value(out, c.query2.y);
    return out;
  }
  for (Point3 p : c.polygon3) encode_value(out, p.x), encode_value(out, p.y), encode_value(out, p.z);
  const Point3 tail[2] = {is_ray_kind(c.kind) ? c.ray.origin : c.query3, c.ray.direction};
  for (int k = 0; k < (is_ray_kind(c.kind) ? 2 : 1); ++k)
    encode_value(out, tail[k].x), encode_value(out, tail[k].y), encode_value(out, tail[k].z);
  if (is_transform_kind(c.kind))
    for (const auto& row : c.transform.m)
      for (double e : row) encode_value(out, e);
  return out;
}

}  // namespace polyaudit
