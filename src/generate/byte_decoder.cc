#include "generate/byte_decoder.h"

#include <bit>
#include <cfloat>
#include <cmath>
#include <cstring>

#include "generate/kind_generators.h"
#include "kinds/kind_module.h"

namespace polyaudit {
namespace {

constexpr double kSpecial[32] = {0.0,           -0.0,       0.5,      1.0,       -1.0,       12.0,        24.0,
                                 17.3,          8.8,        12.1,     0.1,       1.0 / 3,    1e15,        1e6,
                                 0x1p40,        -0x1p40,    0x1p-500, 0x1p-1074, -0x1p-1074, DBL_MIN,     DBL_MIN / 2,
                                 0x1p-1022 * 3, 0x1p500,    0x1p-26,  0x1p26,    0x1p-53,    1 + 0x1p-52, 1 - 0x1p-53,
                                 0x1p1000,      -0x1p-1000, 0.75,     3.0};

double nudge(double v, int k) {
  for (int i = 0; i < std::abs(k); ++i) v = std::nextafter(v, k > 0 ? INFINITY : -INFINITY);
  return std::isfinite(v) ? v : 0.0;
}

double decode_value(ByteReader& in, const std::vector<double>& earlier) {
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

/// The vertex count of a polygon that is not a triangle: 3 to 128, from one byte.
std::size_t vertices_of(ByteReader& in, Kind kind) {
  return kind_row(kind).layout == Layout::triangle ? 3 : 3 + in.next() % 126;
}

}  // namespace

double ByteReader::value() {
  earlier.push_back(decode_value(*this, earlier));
  return earlier.back();
}

void ByteWriter::value(double v) {
  out.push_back(255);
  std::uint8_t raw[8];
  std::memcpy(raw, &v, 8);
  out.insert(out.end(), raw, raw + 8);
}

void ByteWriter::vertices(const Case& c, std::size_t n) {
  if (kind_row(c.kind).layout != Layout::triangle) byte(std::uint8_t(n - 3));
}

Case decode_case(Kind kind, const std::uint8_t* data, std::size_t size) {
  ByteReader in{data, size, 0, {}};
  Case c;
  c.kind = kind;
  kind_module(kind).decode_bytes(in, c);
  return c;
}

std::vector<std::uint8_t> encode_case(const Case& c) {
  ByteWriter out;
  kind_module(c.kind).encode_bytes(c, out);
  return out.out;
}

namespace kind_bytes {

void decode_polygon2(ByteReader& in, Case& c) {
  const std::size_t n = vertices_of(in, c.kind);
  for (std::size_t i = 0; i < n; ++i) c.polygon2.push_back({in.value(), in.value()});
  c.query2 = {in.value(), in.value()};
}

void decode_rings(ByteReader& in, Case& c) {  // a ring count, then each ring's vertex count and vertices
  const std::size_t rings = 1 + in.next() % 8;
  c.ring_start = {0};
  for (std::size_t k = 0; k < rings; ++k) {
    const std::size_t m = 3 + in.next() % 61;
    for (std::size_t i = 0; i < m; ++i) c.polygon2.push_back({in.value(), in.value()});
    c.ring_start.push_back(c.polygon2.size());
  }
  c.query2 = {in.value(), in.value()};
}

void decode_ray(ByteReader& in, Case& c) {
  const std::size_t n = vertices_of(in, c.kind);
  for (std::size_t i = 0; i < n; ++i) c.polygon3.push_back({in.value(), in.value(), in.value()});
  c.ray.origin = {in.value(), in.value(), in.value()};
  c.ray.direction = {in.value(), in.value(), in.value()};
}

void decode_affine(ByteReader& in, Case& c) {
  const std::size_t n = vertices_of(in, c.kind);
  for (std::size_t i = 0; i < n; ++i) c.polygon3.push_back({in.value(), in.value(), in.value()});
  c.query3 = {in.value(), in.value(), in.value()};
  // the transform: bytes left over perturb the identity, entry by entry
  for (auto& row : c.transform.m)
    for (double& e : row)
      if (in.more()) e = in.value();
}

void encode_polygon2(const Case& c, ByteWriter& out) {
  out.vertices(c, c.polygon2.size());
  for (Point2 p : c.polygon2) out.value(p.x), out.value(p.y);
  out.value(c.query2.x), out.value(c.query2.y);
}

void encode_rings(const Case& c, ByteWriter& out) {
  out.byte(std::uint8_t(ring_count(c) - 1));
  for (std::size_t k = 0; k < ring_count(c); ++k) {
    const auto [first, last] = ring_span(c, k);
    out.byte(std::uint8_t(last - first - 3));
    for (std::size_t i = first; i < last; ++i) out.value(c.polygon2[i].x), out.value(c.polygon2[i].y);
  }
  out.value(c.query2.x), out.value(c.query2.y);
}

void encode_ray(const Case& c, ByteWriter& out) {
  out.vertices(c, c.polygon3.size());
  for (Point3 p : c.polygon3) out.value(p.x), out.value(p.y), out.value(p.z);
  for (Point3 p : {c.ray.origin, c.ray.direction}) out.value(p.x), out.value(p.y), out.value(p.z);
}

void encode_affine(const Case& c, ByteWriter& out) {
  out.vertices(c, c.polygon3.size());
  for (Point3 p : c.polygon3) out.value(p.x), out.value(p.y), out.value(p.z);
  out.value(c.query3.x), out.value(c.query3.y), out.value(c.query3.z);
  for (const auto& row : c.transform.m)
    for (double e : row) out.value(e);
}

}  // namespace kind_bytes

}  // namespace polyaudit
