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
#include <string>
#include <string_view>
#include <vector>

#include <nlohmann/json_fwd.hpp>

#include "geom/contract.h"

namespace polyaudit {

struct Case;
struct CaseReader;
struct Truth;
struct QuickTruth;
class Rng;
struct GenOptions;
struct Generated;
struct ImplAnswer;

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

  // oracle/: the primary truth (CGAL), the second truth (GMP alone), and the
  // lazy truth, which returns false where its filters cannot decide.
  Truth (*cgal_truth)(const Case& c);
  Truth (*gmp_truth)(const Case& c);
  bool (*quick_truth)(const Case& c, QuickTruth& q);

  // generate/: one targeted case into g (its fields reset); a trivial case,
  // inside or outside, into c (c.kind set), and a trivial case in words.
  void (*generate)(Kind kind, Rng& rng, const GenOptions& opt, Generated& g);
  void (*trivial_case)(bool inside, const RayRange& range, Case& c);
  std::string (*describe_trivial)(const Case& c);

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
};

/// The module of kind k's row. Aborts with a message when no module is
/// attached (register_builtin_kinds was not called: a caller's bug).
const KindModule& kind_module(Kind k);

/// Attaches module m to kind k's row (m must live for the program).
void attach_module(Kind k, const KindModule* m);

}  // namespace polyaudit
