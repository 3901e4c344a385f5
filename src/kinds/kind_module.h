#pragma once
// A kind module: the functions of one case layout and answer type, one per
// stage that would otherwise branch on them. Every stage calls its entry
// here for the case's kind (kind_module) and never asks which layout it is.
// The row's module is attached by register_builtin_kinds() (kinds/builtin.h),
// since the functions live in later stages than the kind table; a module is
// written in src/kinds/<module>.cc from the stages' per-layout functions.
//
// The types below are each stage's own; a stage that calls an entry includes
// its header, so this header names them only.
#include <cstddef>
#include <cstdint>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include <nlohmann/json_fwd.hpp>

#include "geom/answer.h"
#include "geom/contract.h"

namespace polyaudit {

struct Case;
struct CaseReader;
struct Truth;
struct QuickTruth;
class Rng;
struct GenOptions;
struct Generated;
struct GeneratedCells;
struct ByteReader;
struct ByteWriter;
struct ImplAnswer;
struct Impl;
struct Scratch;
struct CompareOptions;
struct SvgOptions;
struct PlaneView;
struct CoordinateSlots;
enum class Rewrite;
enum class LocationClass;

struct KindModule {
  const char* name;  ///< the module's, for messages ("polygon", "ray", ...)

  // cases/: the case's fields in JSON (case_json.cc writes the kind, a note
  // and a cells case's cells). The polygon's field name, its value written
  // and read (c->kind set; into a cell of a cells case too); the query's
  // fields written into and read from the case object, and their names.
  std::string_view (*polygon_field)(Kind kind);
  nlohmann::json (*write_polygon)(const Case& c);
  bool (*read_polygon)(const CaseReader& r, const nlohmann::json& j, const std::string& field, Case* c);
  void (*write_query)(const Case& c, nlohmann::json& j);
  bool (*read_query)(const CaseReader& r, const nlohmann::json& j, Case* c);
  const std::vector<std::string>* query_fields;
  /// Every coordinate of the polygon, then of the query (not a transform),
  /// appended to v; the polygon's vertices; bitwise equality but for cells.
  void (*coordinates)(const Case& c, std::vector<double>& v);
  std::size_t (*vertices)(const Case& c);
  bool (*same_inputs)(const Case& a, const Case& b);
  /// Why a case built in memory (a minimizer's candidate) breaks a rule the
  /// reader enforces on the layout ("" when it breaks none); nullptr: the
  /// layout has no rule its stages cannot take.
  std::string (*defect)(const Case& c);

  // impl/: a built-in implementation's call on the case (its answer into a).
  void (*call_builtin)(const Impl& impl, const Case& c, Scratch& s, ImplAnswer& a);

  // oracle/: the primary truth (CGAL), the second truth (GMP alone), and the
  // lazy truth, which returns false where its filters cannot decide.
  Truth (*cgal_truth)(const Case& c);
  Truth (*gmp_truth)(const Case& c);
  bool (*quick_truth)(const Case& c, QuickTruth& q);
  /// A truth's location in words, its answer's fields in JSON (into j), and
  /// what differs between two truths (appended to d).
  std::string (*truth_location)(const Truth& t, FillRule rule);
  void (*truth_json)(const Truth& t, FillRule rule, nlohmann::json& j);
  void (*truth_difference)(const Truth& a, const Truth& b, std::string& d);

  // generate/: one targeted case into g (its fields reset); a trivial case,
  // inside or outside, into c (c.kind set), and a trivial case in words.
  void (*generate)(Kind kind, Rng& rng, const GenOptions& opt, Generated& g);
  /// One case of the uniform baseline into c (c.kind set); a cells case
  /// (nullptr for a kind without a cells check).
  void (*generate_uniform)(Rng& rng, bool float_inputs, Case& c);
  GeneratedCells (*generate_cells)(Kind kind, Rng& rng, bool float_inputs);
  void (*trivial_case)(bool inside, const RayRange& range, Case& c);
  std::string (*describe_trivial)(const Case& c);
  /// A fuzzer's bytes as a case (c.kind set), and a case as such bytes.
  void (*decode_bytes)(ByteReader& in, Case& c);
  void (*encode_bytes)(const Case& c, ByteWriter& out);

  // plugin_host/: the child's call of the kind's plugin signature, double
  // and float, on a request's doubles d (n vertices), writing t or lambda to
  // values; the answer of its return code and values; why an answer cannot
  // come from the signature; how an answer on a trivial case is wrong.
  std::int32_t (*call_double)(void* fn, std::vector<double>& d, std::size_t n, double* values);
  std::int32_t (*call_float)(void* fn, std::vector<float>& f, const std::vector<double>& d, std::size_t n,
                             float* values);
  void (*answer_of_reply)(std::int32_t ret, const double* values, ImplAnswer& a);
  std::string (*out_of_range)(const ImplAnswer& a);
  std::string (*wrong_on_trivial)(bool inside, double t, const ImplAnswer& a);

  // check/: an answer (never a non-answer) against the full truth, and
  // against the lazy truth's bounds (nullopt where they cannot decide), as
  // mismatch classes (check/compare.h).
  std::uint32_t (*compare)(const Impl& impl, const Case& c, const Truth& truth, const ImplAnswer& got,
                           const CompareOptions& opt);
  std::optional<std::uint32_t> (*compare_quick)(const Impl& impl, const Case& c, const QuickTruth& q,
                                                const ImplAnswer& got, const CompareOptions& opt);
  /// An answer as a side (a hit as inside; what a cell claims), the truth's
  /// side likewise (a ray's within the t range), and the answer's name.
  Side (*answer_side)(const ImplAnswer& a);
  Side (*truth_side)(const Truth& t, FillRule rule, const RayRange& range);
  std::string_view (*answer_name)(const ImplAnswer& a);
  /// The truth accepts any answer (nothing to compare there); two answers
  /// are the same (a rewrite's and the original's).
  bool (*accepts_any_answer)(const Truth& t);
  bool (*same_answer)(const ImplAnswer& a, const ImplAnswer& b);
  /// An exact rewrite that keeps the answer (check/metamorphic.h); nullptr
  /// for a kind with none (its inconsistent class is never checked).
  bool (*rewrite)(const Case& c, Rewrite r, std::uint64_t salt, Case* out);
  /// Whether a case is near a boundary, where a rewrite may change a rounded
  /// answer (metamorphic.h's sample); nullptr: every case counts as near.
  bool (*near_boundary)(const Case& c);
  /// A bucket's location class for a case on no vertex or edge (near one, or
  /// strict), and the layout's traits of a case (check/bucket.h).
  LocationClass (*near_location)(const Case& c, const Truth& t, bool in_float);
  std::uint32_t (*traits)(const Case& c, const Truth& t);
  /// Whether the case (not everything is declared) lies in a plugin's declared domain.
  bool (*in_domain)(const Domain& d, const Case& c);
  /// The layout's part of a cells case's premise (check/cells.h), given its
  /// cells' truths: `sharing` of them have the point on their boundary and
  /// `covering` inside; sets *shared for a point shared by several cells
  /// (nullptr for a kind without a cells check).
  bool (*cells_premise)(const Case& c, const std::vector<Truth>& cells, int sharing, int covering, bool* shared);

  // minimize/: where the case's own coordinates are (appended to k, not a
  // cells case's cells'), and the erasing of vertices [start, start + chunk)
  // (false where the layout cannot).
  void (*coordinate_slots)(Case& c, CoordinateSlots& k);
  bool (*erase_vertices)(Case& c, std::size_t start, std::size_t chunk);

  // report/: an answer in JSON and in words; the case's picture, and for a
  // polygon seen in 2D its view and the case with the view's focus moved by
  // (i, j) ulps; the danger map's case (c.kind set) and its steps.
  nlohmann::json (*answer_json)(const ImplAnswer& a);
  std::string (*answer_text)(const ImplAnswer& a);
  std::string (*draw)(const Case& c, const SvgOptions& opt);
  PlaneView (*plane_view)(const Case& c, const Truth& t);
  Case (*move_focus)(const Case& c, const PlaneView& p, long i, long j, bool in_float);
  void (*map_case)(bool near_vertex, Case& c);
  Case (*map_step)(const Case& base, int i, int j, bool in_float);
};

/// The module of kind k's row. Aborts with a message when no module is
/// attached (register_builtin_kinds was not called: a caller's bug).
const KindModule& kind_module(Kind k);

/// Attaches module m to kind k's row (m must live for the program).
void attach_module(Kind k, const KindModule* m);

}  // namespace polyaudit
