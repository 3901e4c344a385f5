#pragma once
// The table of built-in implementations under test: one row per (algorithm,
// lane), each with the kinds it answers, its declared policy and fill rule.
#include <array>
#include <chrono>
#include <cstdint>
#include <deque>
#include <memory>
#include <span>
#include <string>
#include <string_view>
#include <vector>

#include "cases/case.h"
#include "geom/answer.h"
#include "geom/contract.h"
#include "geom/types.h"

namespace polyaudit {

/// The floating-point lane an implementation runs in.
enum class Lane { float32, float64, float64_fma };
std::string_view name(Lane l);

struct Impl;
struct ImplAnswer;

/// Runs implementations that live outside this process (plugins), one
/// isolated child per instance.
class ExternalCaller {
 public:
  virtual ~ExternalCaller() = default;
  virtual ImplAnswer call(const Impl& impl, const Case& c) = 0;
  /// Answers these cases ahead, in as few round trips as possible, until
  /// `deadline`; a later call() on a bitwise-equal case returns a stored
  /// answer, each once (a case given twice, as the repeat rewrite is, gets
  /// two answers; asked more often, it is asked anew). Optional.
  virtual void prefetch(const Impl& impl, std::span<const Case> cases, std::chrono::steady_clock::time_point deadline) {
    (void)impl, (void)cases, (void)deadline;
  }
};

/// Makes an ExternalCaller for each Scratch; set once by the driver when a plugin is loaded.
using ExternalCallerFactory = std::unique_ptr<ExternalCaller> (*)();
void set_external_caller_factory(ExternalCallerFactory f);

/// Per-thread reusable buffers, so implementations allocate nothing per case,
/// and this thread's connection to out-of-process implementations.
struct Scratch {
  Scratch();
  std::vector<Vec2<float>> f2, f2b;
  std::vector<Vec2<double>> d2, d2b;
  std::vector<Vec3<float>> f3;
  std::vector<Vec3<double>> d3;
  std::unique_ptr<ExternalCaller> external;
};

/// What a ray test answered; t is meaningful on hit or boundary. A box
/// test's t is where the ray enters the box within its t range, t_exit where
/// it leaves it.
struct RayAnswer {
  Hit hit = Hit::miss;
  double t = 0;
  double t_exit = 0;
  std::int64_t face = -1;  ///< a mesh's: the face hit (ray-mesh)
};

/// What a barycentric implementation answered.
struct BarycentricAnswer {
  bool degenerate = false;  ///< the implementation reported "degenerate triangle"
  std::array<double, 3> lambda{};
};

/// Whether the implementation returned an answer at all. Only an answer is
/// ever compared with the truth or with another answer; a crash, a timeout
/// and a refusal are classes of their own.
enum class Outcome {
  answered,
  crashed,
  timed_out,
  refused,      ///< the implementation said "I refuse this input" (plugin.h: POLYAUDIT_REFUSED)
  host_failed,  ///< polyaudit itself could not make the call (out of descriptors or processes): no finding
};

/// An implementation's answer to a case; only the member of the case's kind is set.
/// ImplAnswer::exit_status of a process plugin that replied to another request than the one due.
inline constexpr int kBrokeProtocol = -2;

struct ImplAnswer {
  Outcome outcome = Outcome::answered;
  int exit_status = -1;  ///< crashed plugins: the child's wait status (-1: unknown; kBrokeProtocol)
  Side side = Side::outside;
  RayAnswer ray;
  BarycentricAnswer bary;
};

/// True when `a` holds an answer to compare (not a crash, timeout or refusal).
inline bool answered(const ImplAnswer& a) { return a.outcome == Outcome::answered; }

using PointTestFn = Side (*)(const Polygon2& poly, Point2 q, Scratch& s);
/// A multipolygon: every ring's vertices in xy, ring k from ring_start[k] to ring_start[k+1].
using MultipolygonTestFn = Side (*)(const Polygon2& xy, const std::vector<std::size_t>& ring_start, Point2 q,
                                    Scratch& s);
using RayTestFn = RayAnswer (*)(const Polygon3& poly, const Ray3& ray, Scratch& s);
using BarycentricFn = BarycentricAnswer (*)(const Polygon2& tri, Point2 p, Scratch& s);
using AffineBarycentricFn = BarycentricAnswer (*)(const Polygon3& tri, Point3 p, const Affine3& f, Scratch& s);
/// A closed triangle mesh (case.h): its vertices, its faces, the query.
using PolyhedronTestFn = Side (*)(const Polygon3& vertices, const std::vector<Face>& faces, Point3 q, Scratch& s);
/// A triangle mesh (its vertices and faces) and a ray: the nearest hit, its t and face. A spawn case's
/// ray leaves face spawn_face (-1: a primary ray), which only an Impl with spawn_face set is told.
using RayMeshFn = RayAnswer (*)(const Polygon3& vertices, const std::vector<Face>& faces, const Ray3& ray,
                                std::int64_t spawn_face, Scratch& s);
/// An axis-aligned box and a ray, asked within [t_min, t_max] (range.min, range.max).
using RayBoxFn = RayAnswer (*)(const Box3& box, const Ray3& ray, const RayRange& range);
/// The transform stage of an affine pipeline alone, in the lane's arithmetic.
using AffineTransformFn = Point3 (*)(const Affine3& f, Point3 p);

/// One implementation under test.
struct Impl {
  std::string name;       ///< unique, e.g. "crossing-parity/double/fma"
  std::string algorithm;  ///< the name without the lane, e.g. "crossing-parity"
  std::string summary;    ///< one line: algorithm and source
  std::vector<Kind> kinds;
  Policy policy = Policy::any;
  FillRule fill_rule = FillRule::evenodd;
  Lane lane = Lane::float64;
  RayRange t_range;           ///< ray kinds: the t counted as hits (the default is a renderer's, t > 0)
  Domain domain;              ///< the inputs it is documented for; cases outside are not asked
  bool available = true;      ///< false for the FMA lane on a CPU without FMA
  bool spawn_face = false;    ///< ray-mesh: told the face a spawn case's ray leaves (a plugin: the spawn signature)
  std::string plugin;         ///< a plugin's library path; run by Scratch::external
  std::string plugin_entry;   ///< its symbol, or "polyaudit_plugins[K]"
  std::string plugin_output;  ///< a plugin's captured stdout and stderr (bounded, never parsed)
  /// A process plugin's command (docs/protocol.md): its argv; empty for a library
  std::vector<std::string> plugin_command;
  PointTestFn point = nullptr;
  MultipolygonTestFn multipolygon = nullptr;
  RayTestFn ray = nullptr;
  BarycentricFn barycentric = nullptr;
  AffineBarycentricFn affine_barycentric = nullptr;
  AffineTransformFn affine_transform = nullptr;  ///< with affine_barycentric: its first stage
  PolyhedronTestFn polyhedron = nullptr;
  RayBoxFn ray_box = nullptr;
  RayMeshFn ray_mesh = nullptr;
};

/// Every implementation: the built-ins in a stable order, then the registered
/// ones (a custom audit binary's own, and plugins).
const std::deque<Impl>& registered_impls();

/// Adds an implementation (a custom audit binary's own, or a plugin) to the
/// table. Call before any audit starts; the name must be unique.
const Impl& register_implementation(Impl impl);

/// Removes `impl`, which must be the last one registered (so that every
/// other reference stays valid): a run's plugins leave with the run.
void unregister_implementation(const Impl& impl);

/// The implementation named `name`, or nullptr.
const Impl* find_impl(std::string_view name);

/// True when `glob` (fnmatch) matches impl's name, or its algorithm: a name
/// without a lane means every lane.
bool impl_matches(const Impl& impl, const std::string& glob);

/// The n names (algorithms and implementations) nearest `wanted`, nearest first.
std::vector<std::string> nearest_impl_names(std::string_view wanted, std::size_t n);

/// True when `impl` answers cases of kind `k`.
bool applies(const Impl& impl, Kind k);

/// Runs `impl` on `c` (whose kind it must apply to).
ImplAnswer run_impl(const Impl& impl, const Case& c, Scratch& s);

/// True when this CPU executes FMA instructions (the FMA lane needs it).
bool cpu_has_fma();

}  // namespace polyaudit
