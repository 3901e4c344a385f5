#include "cases/case.h"

#include <algorithm>
#include <bit>
#include <cassert>
#include <cmath>
#include <cstdint>
#include <cstdlib>
#include <map>

#include <fmt/format.h>

#include "cases/case_layouts.h"
#include "kinds/kind_module.h"

namespace polyaudit {

std::string mesh_defect(const std::vector<Face>& faces, std::size_t vertices) {
  std::map<std::pair<unsigned, unsigned>, long> balance;  // edge (a < b): uses a -> b less uses b -> a
  for (std::size_t i = 0; i < faces.size(); ++i) {
    const Face& f = faces[i];
    for (unsigned v : f)
      if (v >= vertices) return fmt::format("face {} has vertex index {}, past the {} vertices", i, v, vertices);
    if (f[0] == f[1] || f[1] == f[2] || f[2] == f[0]) return fmt::format("face {} repeats a vertex", i);
    for (int k = 0; k < 3; ++k) {
      const unsigned a = f[k], b = f[(k + 1) % 3];
      balance[std::minmax(a, b)] += a < b ? 1 : -1;
    }
  }
  for (const auto& [edge, b] : balance)
    if (b != 0)
      return fmt::format("the mesh is not closed: edge {}-{} is used {} more time(s) from {} than back", edge.first,
                         edge.second, b > 0 ? b : -b, b > 0 ? edge.first : edge.second);
  return "";
}

std::size_t ring_count(const Case& c) {
  if (!is_rings_kind(c.kind)) return 1;
  return c.ring_start.empty() ? 0 : c.ring_start.size() - 1;  // a cells case's rings are its cells'
}

std::pair<std::size_t, std::size_t> ring_span(const Case& c, std::size_t k) {
  if (is_rings_kind(c.kind)) {
    assert(k + 1 < c.ring_start.size() && c.ring_start[k] <= c.ring_start[k + 1] &&
           c.ring_start[k + 1] <= c.polygon2.size());
    return {c.ring_start[k], c.ring_start[k + 1]};
  }
  assert(k == 0);
  return {0, kind_module(c.kind).vertices(c)};
}

namespace {
std::pair<std::size_t, std::size_t> ring_of(const Case& c, std::size_t i) {
  for (std::size_t k = 0; k + 1 < ring_count(c); ++k)
    if (i < c.ring_start[k + 1]) return ring_span(c, k);
  return ring_span(c, ring_count(c) - 1);
}
}  // namespace

std::size_t ring_next(const Case& c, std::size_t i) {
  const auto [first, last] = ring_of(c, i);
  return i + 1 == last ? first : i + 1;
}

std::size_t ring_prev(const Case& c, std::size_t i) {
  const auto [first, last] = ring_of(c, i);
  return i == first ? last - 1 : i - 1;
}

Case ring_case(const Case& c, std::size_t k) {
  Case r;
  r.kind = kind_row(c.kind).one_ring;
  const auto [first, last] = ring_span(c, k);
  r.polygon2.assign(c.polygon2.begin() + std::ptrdiff_t(first), c.polygon2.begin() + std::ptrdiff_t(last));
  r.query2 = c.query2;
  return r;
}

Case cell_case(const Case& c, std::size_t k) {
  assert(k < c.cells.size() && c.cells[k].cells.empty());  // cells hold polygons, never cells of their own
  Case cell = c.cells[k];
  cell.kind = c.kind;
  cell.query2 = c.query2;
  cell.query3 = c.query3;
  cell.ray = c.ray;
  cell.t_range = c.t_range;
  return cell;
}

void append_coordinates(const Case& c, std::vector<double>& out) {
  for (const Case& cell : c.cells) {
    for (Point2 p : cell.polygon2) out.insert(out.end(), {p.x, p.y});
    for (Point3 p : cell.polygon3) out.insert(out.end(), {p.x, p.y, p.z});
  }
  kind_module(c.kind).coordinates(c, out);
}

std::vector<double> case_coordinates(const Case& c) {
  std::vector<double> v;
  append_coordinates(c, v);
  return v;
}

std::size_t vertex_count(const Case& c) {
  std::size_t n = kind_module(c.kind).vertices(c);
  for (const Case& cell : c.cells) n += vertex_count(cell);
  return n;
}

CaseMeasure measure_case(const Case& c) {
  CaseMeasure m;
  m.vertices = vertex_count(c);
  auto add = [&m](double v, long& bits, int& max_bits) {
    const int b = significant_bits(v);
    bits += b, max_bits = std::max(max_bits, b);
    if (v != 0) m.total_exponent += std::abs(std::ilogb(v));
  };
  for (double v : case_coordinates(c)) add(v, m.bits, m.max_bits);
  if (is_transform_kind(c.kind))
    for (const auto& row : c.transform.m)
      for (double v : row) add(v, m.transform_bits, m.transform_max_bits);
  return m;
}

bool bitwise_equal(const Case& a, const Case& b) {
  if (a.kind != b.kind || a.cells.size() != b.cells.size() || a.ring_start != b.ring_start) return false;
  for (std::size_t k = 0; k < a.cells.size(); ++k)
    if (!case_layouts::same_polygon(a.cells[k].polygon2, b.cells[k].polygon2) ||
        !case_layouts::same_polygon(a.cells[k].polygon3, b.cells[k].polygon3) ||
        a.cells[k].ring_start != b.cells[k].ring_start || !case_layouts::same_box(a.cells[k].box, b.cells[k].box))
      return false;
  return kind_module(a.kind).same_inputs(a, b);
}

int significant_bits(double d) {
  if (d == 0 || !std::isfinite(d)) return 0;
  const std::uint64_t bits = std::bit_cast<std::uint64_t>(d);
  std::uint64_t mant = bits & ((std::uint64_t(1) << 52) - 1);
  if ((bits >> 52 & 0x7ff) != 0) mant |= std::uint64_t(1) << 52;
  return 64 - std::countl_zero(mant) - std::countr_zero(mant);
}

}  // namespace polyaudit
