#include "report/grid.h"

#include <png.h>

#include <chrono>
#include <cmath>
#include <cstdio>

#include <fmt/format.h>

#include "check/compare.h"
#include "geom/numerics.h"
#include "io/text_file.h"
#include "kinds/kind_module.h"
#include "oracle/oracle.h"
#include "oracle/predicates.h"
#include "report/formats.h"
#include "report/kind_reports.h"

namespace polyaudit {
namespace {

/// v moved by k ulps (k may be negative), in float ulps when `in_float`.
double up(double v, int k, bool in_float = false) { return step_ulps(v, k, in_float); }

constexpr unsigned char kColours[kCellKinds][3] = {
    {120, 170, 230},  // correct positive / inside
    {235, 235, 235},  // correct negative / outside
    {40, 40, 40},     // correct zero / boundary
    {240, 160, 40},   // false zero
    {210, 40, 40},    // wrong side
    {150, 60, 180},   // false nonzero
};
constexpr const char* kCellNames[kCellKinds] = {"correct+",   "correct-",   "correct0",
                                                "false-zero", "wrong-side", "false-nonzero"};

void count(DangerMap& m) {
  m.counts.fill(0);
  for (Cell c : m.cells) ++m.counts[int(c)];
}

Cell classify_sign(int exact, int got) {
  if (exact == got)
    return exact > 0 ? Cell::correct_positive : (exact < 0 ? Cell::correct_negative : Cell::correct_zero);
  if (got == 0) return Cell::false_zero;
  if (exact == 0) return Cell::false_nonzero;
  return Cell::wrong_side;
}

int sign_of(Side s) { return s == Side::inside ? 1 : (s == Side::outside ? -1 : 0); }

/// The case an implementation is mapped on, before stepping.
Case base_case(Kind kind, bool near_vertex) {
  Case c;
  c.kind = kind;
  kind_module(kind).map_case(near_vertex, c);
  return c;
}

std::pair<Side, Side> sides(const Impl& impl, const Case& c, const Truth& t, Scratch& s) {
  const ImplAnswer a = run_impl(impl, c, s);
  const KindModule& m = kind_module(c.kind);
  return {m.truth_side(t, impl.fill_rule, impl.t_range), m.answer_side(a)};
}

/// libpng's output, appended to a string.
extern "C" void append_png_bytes(png_structp png, png_bytep data, png_size_t n) {
  static_cast<std::string*>(png_get_io_ptr(png))->append(reinterpret_cast<const char*>(data), n);
}
extern "C" void flush_nothing(png_structp) {}

/// The map as a PNG, two pixels per grid point, j = 0 at the bottom.
bool encode_png(const DangerMap& m, std::string* out) {
  png_structp png = png_create_write_struct(PNG_LIBPNG_VER_STRING, nullptr, nullptr, nullptr);
  png_infop info = png ? png_create_info_struct(png) : nullptr;
  if (!png || !info || setjmp(png_jmpbuf(png))) {
    png_destroy_write_struct(&png, &info);
    return false;
  }
  const int scale = 2, w = m.size * scale;
  png_set_write_fn(png, out, append_png_bytes, flush_nothing);
  png_set_IHDR(png, info, w, w, 8, PNG_COLOR_TYPE_RGB, PNG_INTERLACE_NONE, PNG_COMPRESSION_TYPE_DEFAULT,
               PNG_FILTER_TYPE_DEFAULT);
  png_write_info(png, info);
  std::vector<unsigned char> row(std::size_t(w) * 3);
  for (int y = w - 1; y >= 0; --y) {  // the first PNG row is the top: j = size - 1
    for (int x = 0; x < w; ++x) {
      const unsigned char* c = kColours[int(m.cells[std::size_t(y / scale) * m.size + x / scale])];
      std::copy(c, c + 3, row.begin() + 3 * x);
    }
    png_write_row(png, row.data());
  }
  png_write_end(png, nullptr);
  png_destroy_write_struct(&png, &info);
  return true;
}

}  // namespace

DangerMap orientation_map(int config, int size) {
  struct Config {
    Point2 p, q, r;
  };
  static const Config kConfigs[] = {
      {{0.5, 0.5}, {12, 12}, {24, 24}},
      {{0.50000000000002531, 0.5000000000000171},
       {17.300000000000001, 17.300000000000001},
       {24.00000000000005, 24.0000000000000517765}},
      {{0.5, 0.5}, {8.8000000000000007, 8.8000000000000007}, {12.1, 12.1}},
  };
  const Config& k = kConfigs[std::clamp(config, 1, 3) - 1];
  DangerMap m;
  m.size = size;
  m.title = fmt::format("orientation, classroom configuration {} (Kettner et al.)", config);
  for (int j = 0; j < size; ++j)
    for (int i = 0; i < size; ++i) {
      const Point2 p{up(k.p.x, i), up(k.p.y, j)};
      m.cells.push_back(
          classify_sign(int(exact_orientation(p, k.q, k.r)), int(orientation(PredicateEngine::naive, p, k.q, k.r))));
    }
  count(m);
  return m;
}

namespace {

/// The kind a danger map asks the implementation: its triangle kind with a
/// side answer, else with a hit, else its first.
Kind triangle_kind(const Impl& impl) {
  for (AnswerType answer : {AnswerType::side, AnswerType::hit})
    for (Kind k : all_kinds())
      if (is_triangle_kind(k) && kind_row(k).answer == answer && applies(impl, k)) return k;
  return impl.kinds.front();
}

}  // namespace

const std::vector<Truth>& MapTruths::of(const std::vector<Case>& cases, bool near_vertex, bool float_steps) {
  std::vector<Truth>& t = truths_[{cases.front().kind, near_vertex, float_steps, cases.size()}];
  if (t.empty())
    for (const Case& c : cases) t.push_back(cgal_truth(c));
  return t;
}

DangerMap implementation_map(const Impl& impl, bool near_vertex, int size, MapTruths* truths) {
  const Kind kind = triangle_kind(impl);
  const Case base = base_case(kind, near_vertex);
  DangerMap m;
  m.size = size;
  m.title = fmt::format("{} on {}, near {}", impl.name, name(kind), near_vertex ? "a vertex" : "an edge");
  Scratch s;
  std::vector<Case> cases;
  for (int j = 0; j < size; ++j)
    for (int i = 0; i < size; ++i)  // the float lane steps in float ulps, so its inputs lose nothing on entry
      cases.push_back(kind_module(base.kind).map_step(base, i - size / 2, j - size / 2, impl.lane == Lane::float32));
  // A plugin is asked the whole map in batches, not a round trip per point
  if (s.external && !impl.plugin.empty())
    s.external->prefetch(impl, cases, std::chrono::steady_clock::time_point::max());
  MapTruths own;
  const std::vector<Truth>& exact_truths = (truths ? *truths : own).of(cases, near_vertex, impl.lane == Lane::float32);
  for (std::size_t k = 0; k < cases.size(); ++k) {
    const auto [exact, got] = sides(impl, cases[k], exact_truths[k], s);
    Cell cell = classify_sign(sign_of(exact), sign_of(got));
    // a boundary point answered as the policy allows is correct
    if (exact == Side::boundary && got != Side::boundary && boundary_answer_allowed(impl.policy, got))
      cell = Cell::correct_zero;
    m.cells.push_back(cell);
  }
  count(m);
  return m;
}

std::string map_counts(const DangerMap& m) {
  const long correct = m.counts[0] + m.counts[1] + m.counts[2];
  return fmt::format("correct={} false-zero={} wrong-side={} false-nonzero={}", correct,
                     m.counts[int(Cell::false_zero)], m.counts[int(Cell::wrong_side)],
                     m.counts[int(Cell::false_nonzero)]);
}

bool write_map_png(const DangerMap& m, const std::string& path, std::string* err) {
  std::string bytes;
  if (!encode_png(m, &bytes)) {
    *err = fmt::format("{}: libpng failed", path);
    return false;
  }
  return write_file_atomically(path, bytes, err);
}

std::string map_svg(const DangerMap& m) {
  // At least 200 px of map, and wide enough for its title (monospace 11 px: under 7 px a character)
  const int px = std::max(2, (200 + m.size - 1) / m.size), top = 40, w = m.size * px;
  const int width = std::max({w, 560, 7 * int(m.title.size())}) + 20, height = w + top + 60;
  std::string s = fmt::format(
      R"~(<svg xmlns="http://www.w3.org/2000/svg" width="{0}" height="{1}" viewBox="0 0 {0} {1}" font-family="monospace" font-size="11">)~",
      width, height);
  s += fmt::format(R"~(<rect width="100%" height="100%" fill="white"/><text x="10" y="16">{}</text>)~",
                   xml_escape(m.title));
  s += fmt::format(R"~(<text x="10" y="32">{}</text>)~", map_counts(m));
  for (int j = 0; j < m.size; ++j)
    for (int i = 0; i < m.size;) {
      const Cell c = m.cells[std::size_t(j) * m.size + i];
      int run = 1;
      while (i + run < m.size && m.cells[std::size_t(j) * m.size + i + run] == c) ++run;
      const unsigned char* rgb = kColours[int(c)];
      s += fmt::format(R"~(<rect x="{}" y="{}" width="{}" height="{}" fill="#{:02x}{:02x}{:02x}"/>)~", 10 + i * px,
                       top + (m.size - 1 - j) * px, run * px, px, rgb[0], rgb[1], rgb[2]);
      i += run;
    }
  for (int k = 0; k < kCellKinds; ++k)
    s += fmt::format(
        R"~(<rect x="{}" y="{}" width="10" height="10" fill="#{:02x}{:02x}{:02x}" stroke="#333"/><text x="{}" y="{}">{}</text>)~",
        10 + k * 95, top + w + 14, kColours[k][0], kColours[k][1], kColours[k][2], 24 + k * 95, top + w + 23,
        kCellNames[k]);
  return s + "</svg>\n";
}

namespace kind_reports {

void planar_map_case(bool near_vertex, Case& c) {
  // The edge (-24,-24)-(24,24) through (0.5, 0.5), or the vertex (0.5, 0.5) of a skew triangle
  c.polygon2 = near_vertex ? Polygon2{{0.5, 0.5}, {12, 13}, {24, 7}} : Polygon2{{-24, -24}, {24, 24}, {24, -24}};
  c.query2 = {0.5, 0.5};
}

void rings_map_case(bool near_vertex, Case& c) {
  planar_map_case(near_vertex, c);
  c.ring_start = {0, 3};  // one ring
}

void ray_map_case(bool near_vertex, Case& c) {
  c.polygon3 = {{0, 0, 0}, {8, 1, 3}, {2, 9, 5}};
  const Point3 target = near_vertex ? Point3{8, 1, 3} : Point3{4, 0.5, 1.5};  // a vertex, or edge 0's midpoint
  c.ray.direction = {-1, -2, -7};
  c.ray.origin = {target.x + 1, target.y + 2, target.z + 7};
}

void affine_map_case(bool near_vertex, Case& c) {
  planar_map_case(near_vertex, c);
  for (Point2 p : c.polygon2) c.polygon3.push_back({p.x, p.y, 0});
  c.query3 = {0.5, 0.5, 0};
  c.transform.m = {{{0.6, -0.8, 0, 1}, {0.8, 0.6, 0, -2}, {0, 0, 1, 0}}};  // rotation by a 3-4-5 triple
}

// A skew tetrahedron (its products round); at a vertex, or an edge's midpoint
void mesh_map_case(bool near_vertex, Case& c) {
  c.polygon3 = {{0.1, 0.7, 0.3}, {2.3, 0.1, 0.2}, {0.4, 2.9, 0.6}, {0.3, 0.5, 3.1}};
  c.faces = {{0, 2, 1}, {0, 1, 3}, {0, 3, 2}, {1, 2, 3}};  // outward: (b - a) x (c - a) away from the fourth vertex
  c.query3 = near_vertex ? c.polygon3[0] : 0.5 * (c.polygon3[0] + c.polygon3[1]);
}

void ray_mesh_map_case(bool near_vertex, Case& c) {
  c.polygon3 = {{0, 0, 0}, {8, 1, 3}, {2, 9, 5}, {9, 8, 1}};
  c.faces = {{0, 1, 2}, {1, 3, 2}};  // two triangles sharing the edge (8,1,3)-(2,9,5)
  const Point3 target = near_vertex ? Point3{8, 1, 3} : Point3{5, 5, 4};  // a shared vertex, or the edge's midpoint
  c.ray.direction = {-1, -2, -7};
  c.ray.origin = {target.x + 1, target.y + 2, target.z + 7};
}

void box_map_case(bool near_vertex, Case& c) {
  c.box = {{0, 0, 0}, {4, 4, 4}};
  const Point3 target = near_vertex ? Point3{4, 4, 4} : Point3{4, 4, 2};  // a corner, or an edge's midpoint
  c.ray.direction = {-1, -2, -7};
  c.ray.origin = {target.x + 1, target.y + 2, target.z + 7};
  c.t_range = {0, true, INFINITY};
}

Case mesh_map_step(const Case& base, int i, int j, bool in_float) {  // across the +x ray's yz
  Case c = base;
  c.query3.y = up(c.query3.y, i, in_float), c.query3.z = up(c.query3.z, j, in_float);
  return c;
}

Case planar_map_step(const Case& base, int i, int j, bool in_float) {
  Case c = base;
  c.query2 = {up(c.query2.x, i, in_float), up(c.query2.y, j, in_float)};
  return c;
}

Case ray_map_step(const Case& base, int i, int j, bool in_float) {
  Case c = base;
  c.ray.origin.x = up(c.ray.origin.x, i, in_float), c.ray.origin.y = up(c.ray.origin.y, j, in_float);
  return c;
}

Case affine_map_step(const Case& base, int i, int j, bool in_float) {
  Case c = base;
  c.query3.x = up(c.query3.x, i, in_float), c.query3.y = up(c.query3.y, j, in_float);
  return c;
}

}  // namespace kind_reports

}  // namespace polyaudit
