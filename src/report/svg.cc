#include "report/svg.h"

#include <cmath>

#include <fmt/format.h>

#include "cases/hexfloat.h"
#include "check/cells.h"
#include "geom/affine.h"
#include "geom/numerics.h"
#include "geom/project.h"
#include "kinds/kind_module.h"
#include "oracle/oracle.h"
#include "oracle/rational.h"
#include "report/formats.h"
#include "report/kind_reports.h"

namespace polyaudit {
namespace {

double ulp_at(double v, double fallback, bool in_float) { return ulp(std::fabs(v) > 0 ? v : fallback, in_float); }

/// One panel: a triangle in 3D, projected along its dominant normal axis, and a point.
std::string triangle_panel(const Polygon3& tri, Point3 q, double x0, const std::string& title, const char* colour) {
  const int axis = triangle_axis(tri[0], tri[1], tri[2]);
  Polygon2 p;
  project_polygon<double>(tri, axis, p);
  const Point2 f = drop_axis(q, axis);
  double lo_x = f.x, hi_x = f.x, lo_y = f.y, hi_y = f.y;
  for (Point2 v : p)
    lo_x = std::min(lo_x, v.x), hi_x = std::max(hi_x, v.x), lo_y = std::min(lo_y, v.y), hi_y = std::max(hi_y, v.y);
  const double span = std::max({hi_x - lo_x, hi_y - lo_y, 1e-300});
  auto X = [&](double x) { return x0 + 20 + 360 * (x - lo_x) / span; };
  auto Y = [&](double y) { return 420 - 360 * (y - lo_y) / span; };
  std::string pts;
  for (Point2 v : p) pts += fmt::format("{:.3f},{:.3f} ", X(v.x), Y(v.y));
  std::string s = fmt::format(R"~(<polygon points="{}" fill="#cfe0f5" stroke="#1f3b73" stroke-width="1.5"/>)~", pts);
  for (std::size_t i = 0; i < 3; ++i)
    s += fmt::format(R"~(<text x="{:.3f}" y="{:.3f}">{}</text>)~", X(p[i].x) + 5, Y(p[i].y) - 5, "ABC"[i]);
  s += fmt::format(R"~(<circle cx="{:.3f}" cy="{:.3f}" r="6" fill="none" stroke="{}" stroke-width="2.5"/>)~", X(f.x),
                   Y(f.y), colour);
  s += fmt::format(R"~(<text x="{}" y="36" font-size="13">{}</text>)~", x0 + 10, title);
  return s;
}

/// The bounding box of a planar view: its polygon and its focus.
struct Box {
  double lo_x, hi_x, lo_y, hi_y;
};

Box bounds(const PlaneView& p) {
  Box b{p.focus.x, p.focus.x, p.focus.y, p.focus.y};
  for (Point2 v : p.poly)
    b.lo_x = std::min(b.lo_x, v.x), b.hi_x = std::max(b.hi_x, v.x), b.lo_y = std::min(b.lo_y, v.y),
    b.hi_y = std::max(b.hi_y, v.y);
  return b;
}

/// Left: the polygon, fitted to a 400 x 400 box, the focus ringed.
std::string overview_panel(const Case& c, const PlaneView& p, const Truth& truth, const Box& b) {
  const double span = std::max({b.hi_x - b.lo_x, b.hi_y - b.lo_y, 1e-300});
  auto X = [&](double x) { return 30 + 400 * (x - b.lo_x) / span; };
  auto Y = [&](double y) { return 450 - 400 * (y - b.lo_y) / span; };
  std::string path;  // every ring a subpath: holes show as holes under even-odd
  for (const auto& [first, last] : p.rings())
    for (std::size_t i = first; i < last; ++i)
      path += fmt::format("{}{:.3f},{:.3f}{}", i == first ? "M" : "L", X(p.poly[i].x), Y(p.poly[i].y),
                          i + 1 == last ? "Z " : " ");
  std::string s =
      fmt::format(R"~(<path d="{}" fill="#cfe0f5" fill-rule="evenodd" stroke="#1f3b73" stroke-width="1.5"/>)~", path);
  for (std::size_t i = 0; i < p.poly.size(); ++i)
    s +=
        fmt::format(R"~(<circle cx="{:.3f}" cy="{:.3f}" r="3" fill="#1f3b73"/><text x="{:.3f}" y="{:.3f}">v{}</text>)~",
                    X(p.poly[i].x), Y(p.poly[i].y), X(p.poly[i].x) + 5, Y(p.poly[i].y) - 5,
                    p.labels.empty() ? unsigned(i) : p.labels[i]);
  s += fmt::format(R"~(<circle cx="{:.3f}" cy="{:.3f}" r="5" fill="none" stroke="#c0392b" stroke-width="2"/>)~",
                   X(p.focus.x), Y(p.focus.y));
  s += fmt::format(R"~(<text x="20" y="20" font-size="13">{}: exact {}{}</text>)~", name(c.kind),
                   location_name(truth, FillRule::evenodd),
                   p.ray_origins ? fmt::format(" (ray projected along axis {})", "xyz"[p.axis]) : "");
  return s;
}

/// Right: the inset of the doubles around the focus, +-g ulps on each axis.
struct Inset {
  int g = 8;
  bool in_float = false;
  double box = 380, x0 = 460, y0 = 60, cell = 0;
  double ix(double i) const { return x0 + (i + g) * cell; }
  double iy(double j) const { return y0 + box - (j + g) * cell; }
};

/// The polygon's edges in the inset, exactly through the actual doubles: ulps
/// are not uniform across a power of two, so positions are found between the
/// neighbouring rows and columns.
std::string inset_edges(const PlaneView& p, const Inset& in) {
  const int g = in.g;
  std::vector<mpq_class> xs, ys;
  for (int i = -g - 1; i <= g + 1; ++i) xs.emplace_back(step_ulps(p.focus.x, i, in.in_float));
  for (int j = -g - 1; j <= g + 1; ++j) ys.emplace_back(step_ulps(p.focus.y, j, in.in_float));
  auto index_of = [&](const std::vector<mpq_class>& grid, const mpq_class& v) {
    if (v <= grid.front()) return double(-g - 2);
    for (std::size_t k = 1; k < grid.size(); ++k)
      if (v <= grid[k]) return double(k) - g - 2 + exact::fraction(grid[k - 1], grid[k], v);
    return double(g + 2);
  };
  std::string s;
  for (const auto& [first, last] : p.rings())
    for (std::size_t k = first; k < last; ++k) {
      const Point2 a = p.poly[k], b = p.poly[k + 1 == last ? first : k + 1];
      if (a == b) continue;
      std::string line;
      if (a.x == b.x) {
        const double col = index_of(xs, mpq_class(a.x));
        line = fmt::format("{:.3f},{:.3f} {:.3f},{:.3f}", in.ix(col), in.iy(-g - 2), in.ix(col), in.iy(g + 2));
      } else {
        for (std::size_t i = 0; i < xs.size(); ++i) {
          const mpq_class y = exact::line_y_at(exact::q2(a), exact::q2(b), xs[i]);
          line += fmt::format("{:.3f},{:.3f} ", in.ix(double(i) - g - 1), in.iy(index_of(ys, y)));
        }
      }
      s += fmt::format(
          R"~(<polyline points="{}" fill="none" stroke="#1f3b73" stroke-width="1.5" clip-path="url(#inset)"/>)~", line);
    }
  return s;
}

/// A dot per moved case, coloured by its exact side, ringed red where the
/// implementation is wrong; *wrong counts the rings.
std::string inset_dots(const Case& c, const PlaneView& p, const Inset& in, const SvgOptions& opt, int* wrong) {
  std::string s;
  Scratch scratch;
  for (int i = -in.g; i <= in.g; ++i)
    for (int j = -in.g; j <= in.g; ++j) {
      const Case m = kind_module(c.kind).move_focus(c, p, i, j, in.in_float);
      const Truth t = cgal_truth(m);
      const Side side = kind_module(m.kind).truth_side(t, FillRule::evenodd, RayRange{0, true});
      const char* fill = side == Side::inside ? "#2e6fd0" : (side == Side::boundary ? "#111" : "#fff");
      s += fmt::format(R"~(<circle cx="{:.2f}" cy="{:.2f}" r="{:.2f}" fill="{}" stroke="#555" stroke-width="0.6"/>)~",
                       in.ix(i), in.iy(j), in.cell * 0.22, fill);
      if (opt.impl && applies(*opt.impl, c.kind) &&
          compare(*opt.impl, m, t, run_impl(*opt.impl, m, scratch), CompareOptions{}) != 0) {
        ++*wrong;
        s += fmt::format(
            R"~(<circle cx="{:.2f}" cy="{:.2f}" r="{:.2f}" fill="none" stroke="#c0392b" stroke-width="1.6"/>)~",
            in.ix(i), in.iy(j), in.cell * 0.4);
      }
    }
  return s;
}

/// The inset with its frame, labels and the focus marked.
std::string inset_panel(const Case& c, const PlaneView& p, const Box& b, const SvgOptions& opt) {
  Inset in;
  in.g = opt.half_width;
  in.in_float = opt.impl && opt.impl->lane == Lane::float32;
  in.cell = in.box / (2 * in.g);
  const bool ray = p.ray_origins;
  const Point2 grid_at = p.grid_at;
  const double ux = ulp_at(grid_at.x, std::max(std::fabs(b.lo_x), std::fabs(b.hi_x)) * 0x1p-52, in.in_float);
  const double uy = ulp_at(grid_at.y, std::max(std::fabs(b.lo_y), std::fabs(b.hi_y)) * 0x1p-52, in.in_float);
  std::string s =
      fmt::format(R"~(<defs><clipPath id="inset"><rect x="{}" y="{}" width="{}" height="{}"/></clipPath></defs>)~",
                  in.x0, in.y0, in.box, in.box);
  s += fmt::format(R"~(<rect x="{}" y="{}" width="{}" height="{}" fill="#fafafa" stroke="#999"/>)~", in.x0, in.y0,
                   in.box, in.box);
  if (!ray) s += inset_edges(p, in);
  int wrong = 0;
  s += inset_dots(c, p, in, opt, &wrong);
  s += fmt::format(
      R"~(<rect x="{:.2f}" y="{:.2f}" width="{:.2f}" height="{:.2f}" fill="none" stroke="#e67e22" stroke-width="1.5"/>)~",
      in.ix(-0.5), in.iy(0.5), in.cell, in.cell);
  s += fmt::format(R"~(<text x="{}" y="{}">{} around it, +-{} ulps: x ulp {}, y ulp {}</text>)~", in.x0, in.y0 - 28,
                   ray ? "ray origins" : (in.in_float ? "floats" : "doubles"), in.g, hexfloat(ux), hexfloat(uy));
  s += fmt::format(R"~(<text x="{}" y="{}">blue: exact inside, black: boundary, white: outside</text>)~", in.x0,
                   in.y0 - 14);
  if (opt.impl)
    s += fmt::format(R"~(<text x="{}" y="{}" fill="#c0392b">red rings: {} wrong ({} of {})</text>)~", in.x0,
                     in.y0 + in.box + 18, xml_escape(opt.impl->name), wrong, (2 * in.g + 1) * (2 * in.g + 1));
  return s;
}

/// A cells case: every cell (rays: projected along one axis), filled by
/// whether the implementation claims the point in it (or, without one, by
/// whether the point is on its boundary), each labelled with its answer.
std::string cells_svg(const Case& c, const SvgOptions& opt) {
  const CellsTruth truth = cells_truth(c, CellsOracles::primary);
  std::vector<PlaneView> views;
  for (std::size_t k = 0; k < c.cells.size(); ++k)
    views.push_back(kind_module(c.kind).plane_view(cell_case(c, k), truth.cells[k]));
  if (views[0].projected)  // one projection for all: the first cell's
    for (std::size_t k = 0; k < views.size(); ++k) {
      project_polygon<double>(c.cells[k].polygon3, views[0].axis, views[k].poly);
      views[k].focus = views[0].focus, views[k].axis = views[0].axis;
    }
  Box b = bounds(views[0]);
  for (const PlaneView& v : views) {
    const Box o = bounds(v);
    b = {std::min(b.lo_x, o.lo_x), std::max(b.hi_x, o.hi_x), std::min(b.lo_y, o.lo_y), std::max(b.hi_y, o.hi_y)};
  }
  const double span = std::max({b.hi_x - b.lo_x, b.hi_y - b.lo_y, 1e-300});
  auto X = [&](double x) { return 40 + 440 * (x - b.lo_x) / span; };
  auto Y = [&](double y) { return 490 - 440 * (y - b.lo_y) / span; };
  Scratch scratch;
  const CellsVerdict verdict = opt.impl ? check_cells(*opt.impl, c, truth, scratch) : CellsVerdict{};
  std::string s =
      R"~(<svg xmlns="http://www.w3.org/2000/svg" width="860" height="520" viewBox="0 0 860 520" font-family="monospace" font-size="11">)~";
  s += R"~(<rect width="860" height="520" fill="white"/>)~";
  std::string labels;
  for (std::size_t k = 0; k < views.size(); ++k) {
    std::string pts;
    double cx = 0, cy = 0;
    for (Point2 v : views[k].poly) pts += fmt::format("{:.3f},{:.3f} ", X(v.x), Y(v.y)), cx += v.x, cy += v.y;
    cx /= double(views[k].poly.size()), cy /= double(views[k].poly.size());
    const bool touches = truth.cells[k].boundary != Boundary::none;
    std::string answer = location_name(truth.cells[k], FillRule::evenodd);
    const char* fill = touches ? "#f5deb3" : "#eef2f7";
    if (k < verdict.answers.size()) {
      const ImplAnswer& a = verdict.answers[k];
      fill = claims(c.kind, a) ? "#b7e4c7" : "#eef2f7";
      answer = fmt::format("{} (exact {})", kind_module(c.kind).answer_name(a), answer);
    }
    s += fmt::format(R"~(<polygon points="{}" fill="{}" stroke="#1f3b73" stroke-width="1.2"/>)~", pts, fill);
    s += fmt::format(R"~(<text x="{:.3f}" y="{:.3f}" font-size="12">c{}</text>)~", X(cx) - 6, Y(cy) + 4, k);
    labels += fmt::format(R"~(<text x="500" y="{}">c{}: {}</text>)~", 60 + 16 * k, k, answer);
  }
  const Point2 f = views[0].focus;
  s += fmt::format(R"~(<circle cx="{:.3f}" cy="{:.3f}" r="6" fill="none" stroke="#c0392b" stroke-width="2"/>)~", X(f.x),
                   Y(f.y));
  const std::string premise = truth.premise != Premise::holds ? "premise fails"
                              : truth.shared                  ? "point shared by the cells"
                                                              : "point inside one cell";
  std::string title = fmt::format("{} cells case, {} cells: {}", name(c.kind), c.cells.size(), premise);
  if (opt.impl)
    title += fmt::format("; {} {} ({} claim{})", opt.impl->name,
                         !verdict.judged    ? "promises nothing here"
                         : verdict.mismatch ? fmt::format("breaks {}", name(Mismatch(verdict.mismatch)))
                                            : "keeps its promise",
                         verdict.claims, verdict.claims == 1 ? "" : "s");
  s += fmt::format(R"~(<text x="20" y="24" font-size="13">{}</text>)~", xml_escape(title));
  s += labels;
  s += fmt::format(R"~(<text x="500" y="478">point x = {}</text><text x="500" y="494">point y = {}</text>)~",
                   hexfloat(f.x), hexfloat(f.y));
  return s + "</svg>\n";
}

/// A 3D point moved by (i, j) ulps in the two axes a view keeps.
void step_in_view(Point3& o, const PlaneView& p, long i, long j, bool in_float) {
  double* at[3] = {&o.x, &o.y, &o.z};
  const int u = (p.axis + 1) % 3, w = (p.axis + 2) % 3;
  *at[u] = step_ulps(*at[u], i, in_float), *at[w] = step_ulps(*at[w], j, in_float);
}

/// A view along the ray's dominant axis, focused on the ray's point at the
/// exact t where it meets (its origin where it does not); the inset's dots
/// move the origin.
PlaneView along_ray(const Ray3& ray, const Truth& t) {
  PlaneView p;
  const Point3 o = ray.origin, d = ray.direction;
  p.axis = std::fabs(d.x) >= std::fabs(d.y) && std::fabs(d.x) >= std::fabs(d.z) ? 0
           : std::fabs(d.y) >= std::fabs(d.z)                                   ? 1
                                                                                : 2;
  p.projected = p.ray_origins = true;
  p.ring_start = {0};
  const Point3 at = t.meet == PlaneMeet::crosses
                        ? Point3{mpq_class(o.x + t.t * d.x).get_d(), mpq_class(o.y + t.t * d.y).get_d(),
                                 mpq_class(o.z + t.t * d.z).get_d()}
                        : o;
  p.focus = drop_axis(at, p.axis);
  p.grid_at = drop_axis(o, p.axis);
  return p;
}

}  // namespace

std::string case_svg(const Case& c, const SvgOptions& opt) {
  if (is_cells_case(c)) return cells_svg(c, opt);
  return kind_module(c.kind).draw(c, opt);
}

std::vector<std::pair<std::size_t, std::size_t>> PlaneView::rings() const {
  if (ring_start.size() < 2) return {{0, poly.size()}};
  std::vector<std::pair<std::size_t, std::size_t>> out;
  for (std::size_t k = 0; k + 1 < ring_start.size(); ++k) out.push_back({ring_start[k], ring_start[k + 1]});
  return out;
}

namespace kind_reports {

std::string plane(const Case& c, const SvgOptions& opt) {
  const Truth truth = cgal_truth(c);
  const PlaneView p = kind_module(c.kind).plane_view(c, truth);
  const Box b = bounds(p);
  std::string s =
      R"~(<svg xmlns="http://www.w3.org/2000/svg" width="860" height="520" viewBox="0 0 860 520" font-family="monospace" font-size="11">)~";
  s += R"~(<rect width="860" height="520" fill="white"/>)~";
  s += overview_panel(c, p, truth, b);
  s += inset_panel(c, p, b, opt);
  s += fmt::format(R"~(<text x="20" y="478">focus x = {} ({})</text>)~", hexfloat(p.focus.x), decimal17(p.focus.x));
  s += fmt::format(R"~(<text x="20" y="494">focus y = {} ({})</text>)~", hexfloat(p.focus.y), decimal17(p.focus.y));
  s += "</svg>\n";
  return s;
}

PlaneView planar_view(const Case& c, const Truth&) {
  PlaneView p;
  p.poly = c.polygon2;
  p.focus = p.grid_at = c.query2;
  p.ring_start = c.ring_start;
  return p;
}

PlaneView ray_view(const Case& c, const Truth& t) {
  PlaneView p;
  // Drop the dominant axis of the first non-degenerate normal
  p.axis = polygon_axis<double>(c.polygon3);
  p.projected = p.ray_origins = true;
  project_polygon<double>(c.polygon3, p.axis, p.poly);
  const bool meets = t.meet != PlaneMeet::parallel && t.meet != PlaneMeet::in_plane && t.meet != PlaneMeet::undefined;
  const Point3 hit =
      meets ? Point3{t.hit_point[0].get_d(), t.hit_point[1].get_d(), t.hit_point[2].get_d()} : c.ray.origin;
  p.focus = drop_axis(hit, p.axis);
  p.grid_at = drop_axis(c.ray.origin, p.axis);  // the dots are rays whose origin moved in the plane's two axes
  return p;
}

PlaneView mesh_view(const Case& c, const Truth& t) {
  PlaneView p;
  p.projected = true;
  p.axis = 0;  // along +x, the crossing tests' ray: the faces drawn are those it meets
  if (t.boundary == Boundary::face) {
    const Face& f = c.faces[std::size_t(t.index)];
    p.axis = triangle_axis(c.polygon3[f[0]], c.polygon3[f[1]], c.polygon3[f[2]]);
  }
  const Point2 q = drop_axis(c.query3, p.axis);
  auto add_face = [&](const Face& f) {
    for (unsigned v : f) p.poly.push_back(drop_axis(c.polygon3[v], p.axis)), p.labels.push_back(v);
    p.ring_start.push_back(p.poly.size());
  };
  p.ring_start = {0};
  for (const Face& f : c.faces) {  // in doubles: which faces to draw, not a proof
    const Point2 a = drop_axis(c.polygon3[f[0]], p.axis), b = drop_axis(c.polygon3[f[1]], p.axis),
                 d = drop_axis(c.polygon3[f[2]], p.axis);
    const double s0 = cross(b - a, q - a), s1 = cross(d - b, q - b), s2 = cross(a - d, q - d);
    if ((s0 >= 0 && s1 >= 0 && s2 >= 0) || (s0 <= 0 && s1 <= 0 && s2 <= 0)) add_face(f);
  }
  if (p.poly.empty())
    for (const Face& f : c.faces) add_face(f);
  p.focus = p.grid_at = q;
  return p;
}

PlaneView box_view(const Case& c, const Truth& t) {
  PlaneView p = along_ray(c.ray, t);
  const auto add_box = [&p](const Box3& b) {
    const Point2 lo = drop_axis(b.lo, p.axis), hi = drop_axis(b.hi, p.axis);
    for (Point2 q : {lo, Point2{hi.x, lo.y}, hi, Point2{lo.x, hi.y}}) p.poly.push_back(q);
    p.ring_start.push_back(p.poly.size());
  };
  if (is_cells_case(c)) {  // every nested box, then the triangle they hold
    for (const Case& cell : c.cells) add_box(cell.box);
    for (Point3 v : c.polygon3) p.poly.push_back(drop_axis(v, p.axis));
    p.ring_start.push_back(p.poly.size());
  } else {
    add_box(c.box);
  }
  return p;
}

PlaneView ray_mesh_view(const Case& c, const Truth& t) {
  PlaneView p = along_ray(c.ray, t);
  const auto add_face = [&](std::size_t f) {
    for (unsigned v : c.faces[f]) p.poly.push_back(drop_axis(c.polygon3[v], p.axis)), p.labels.push_back(v);
    p.ring_start.push_back(p.poly.size());
  };
  if (c.spawn_face >= 0) add_face(std::size_t(c.spawn_face));     // a spawn case: the face the ray leaves, first
  for (const FaceHit& h : t.hits) add_face(std::size_t(h.face));  // the faces met, nearest first
  if (p.poly.empty())
    for (std::size_t f = 0; f < c.faces.size(); ++f) add_face(f);
  return p;
}

Case mesh_moved(const Case& c, const PlaneView& p, long i, long j, bool in_float) {
  Case m = c;
  step_in_view(m.query3, p, i, j, in_float);
  return m;
}

Case planar_moved(const Case& c, const PlaneView&, long i, long j, bool in_float) {
  Case m = c;
  m.query2 = {step_ulps(c.query2.x, i, in_float), step_ulps(c.query2.y, j, in_float)};
  return m;
}

Case ray_moved(const Case& c, const PlaneView& p, long i, long j, bool in_float) {
  Case m = c;
  step_in_view(m.ray.origin, p, i, j, in_float);
  return m;
}

/// Before and after an affine map: the flipped point marked.
std::string affine(const Case& c, const SvgOptions& opt) {
  const Truth truth = cgal_truth(c);
  auto map = [&](Point3 v) {
    if (opt.impl && opt.impl->affine_transform) return opt.impl->affine_transform(c.transform, v);
    return apply_affine(c.transform, v);
  };
  Polygon3 image;
  for (Point3 v : c.polygon3) image.push_back(map(v));
  const Point3 q = map(c.query3);
  std::string verdict = "no implementation given";
  const char* colour = "#1f3b73";
  if (opt.impl) {
    Scratch s;
    const ImplAnswer a = run_impl(*opt.impl, c, s);
    const Mismatches m = compare(*opt.impl, c, truth, a, CompareOptions{1e300});
    const bool flip = has(m, Mismatch::affine_flip);
    colour = flip ? "#c0392b" : "#1f3b73";
    verdict = fmt::format("{}: lambda = [{:.6g}, {:.6g}, {:.6g}]{}", opt.impl->name, a.bary.lambda[0], a.bary.lambda[1],
                          a.bary.lambda[2],
                          flip ? fmt::format(" - FLIP, cause: {}", name(flip_cause(*opt.impl, c, truth))) : "");
  }
  Case rounded;
  rounded.kind = c.kind;
  rounded.polygon3 = image;
  rounded.query3 = q;
  std::string s =
      R"~(<svg xmlns="http://www.w3.org/2000/svg" width="860" height="500" viewBox="0 0 860 500" font-family="monospace" font-size="11"><rect width="860" height="500" fill="white"/>)~";
  s += fmt::format(
      R"~(<text x="10" y="16" font-size="13">affine-barycentric: before and after f(p) = A p + d, rounded in double</text>)~");
  s += triangle_panel(c.polygon3, c.query3, 0, "before: exact " + location_name(truth, FillRule::evenodd), "#1f3b73");
  s += triangle_panel(image, q, 430, "after (rounded): exact " + location_name(cgal_truth(rounded), FillRule::evenodd),
                      colour);
  s += fmt::format(R"~(<text x="10" y="460">{}</text>)~", xml_escape(verdict));
  s += fmt::format(R"~(<text x="10" y="478">P = ({}, {}, {})</text>)~", hexfloat(c.query3.x), hexfloat(c.query3.y),
                   hexfloat(c.query3.z));
  return s + "</svg>\n";
}

}  // namespace kind_reports

}  // namespace polyaudit
