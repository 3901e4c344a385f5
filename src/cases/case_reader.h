#pragma once
// Private to src/cases and the kind modules' case layouts: a reader of a
// case's JSON that stops at the first error, naming the field path it was at
// ("field 'ray.origin[1]': ...").
#include <string>
#include <vector>

#include <fmt/format.h>
#include <nlohmann/json.hpp>

#include "cases/case.h"

namespace polyaudit {

/// The most vertices a case (all of its rings or cells) may have.
inline constexpr std::size_t kMaxCaseVertices = 100000;

struct CaseReader {
  std::string* err;

  bool fail(const std::string& path, const std::string& what) const;
  /// A hexfloat or decimal string, or a JSON number that is exactly a double.
  bool number(const nlohmann::json& j, const std::string& path, double* out) const;
  bool coords(const nlohmann::json& j, const std::string& path, std::size_t dim, double* out) const;
  bool point2(const nlohmann::json& j, const std::string& path, Point2* p) const;
  bool point3(const nlohmann::json& j, const std::string& path, Point3* p) const;
  /// obj[key], or nullptr with the error "missing".
  const nlohmann::json* member(const nlohmann::json& obj, const std::string& key) const;
  /// A ring of kind's at j (the value of `field`): 3 or more vertices, exactly 3 for a triangle kind.
  template <class P>
  bool vertices(const nlohmann::json& j, const std::string& field, Kind kind, std::vector<P>* out,
                bool (CaseReader::*read_point)(const nlohmann::json&, const std::string&, P*) const) const {
    if (!j.is_array()) return fail(field, fmt::format("expected an array of vertices, got {}", j.type_name()));
    if (is_triangle_kind(kind) && j.size() != 3)
      return fail(field, fmt::format("a triangle must have exactly 3 vertices, got {}", j.size()));
    if (j.size() < 3) return fail(field, fmt::format("need at least 3 vertices, got {}", j.size()));
    if (j.size() > kMaxCaseVertices)
      return fail(field, fmt::format("{} vertices: more than the limit of {}", j.size(), kMaxCaseVertices));
    out->resize(j.size());
    for (std::size_t i = 0; i < j.size(); ++i)
      if (!(this->*read_point)(j[i], fmt::format("{}[{}]", field, i), &(*out)[i])) return false;
    return true;
  }
};

}  // namespace polyaudit
