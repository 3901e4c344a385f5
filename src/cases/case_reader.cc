#include "cases/case_reader.h"

#include <cmath>
#include <cstdint>

#include "cases/hexfloat.h"

namespace polyaudit {

using nlohmann::json;

bool CaseReader::fail(const std::string& path, const std::string& what) const {
  *err = fmt::format("field '{}': {}", path, what);
  return false;
}

bool CaseReader::number(const json& j, const std::string& path, double* out) const {
  std::string why;
  if (j.is_string()) {
    if (!parse_double(j.get_ref<const std::string&>(), out, &why)) return fail(path, why);
    return true;
  }
  if (j.is_number_float()) {
    *out = j.get<double>();
    if (!std::isfinite(*out)) return fail(path, "not a finite number");
    return true;
  }
  if (j.is_number_unsigned()) {  // JSON's positive integers
    const auto u = j.get<std::uint64_t>();
    const double d = static_cast<double>(u);
    if (d >= 18446744073709551616.0 || static_cast<std::uint64_t>(d) != u)
      return fail(path, fmt::format("integer {} is not exactly representable as a double", u));
    *out = d;
    return true;
  }
  if (j.is_number_integer()) {
    // Integers beyond 2^53 would round silently: insist on exact ones.
    const auto i = j.get<std::int64_t>();
    const double d = static_cast<double>(i);
    if (d >= 9223372036854775808.0 || static_cast<std::int64_t>(d) != i)
      return fail(path, fmt::format("integer {} is not exactly representable as a double", i));
    *out = d;
    return true;
  }
  return fail(path, fmt::format("expected a number (hexfloat string or decimal), got {}", j.type_name()));
}

bool CaseReader::coords(const json& j, const std::string& path, std::size_t dim, double* out) const {
  if (!j.is_array()) return fail(path, fmt::format("expected an array of {} numbers, got {}", dim, j.type_name()));
  if (j.size() != dim) return fail(path, fmt::format("expected {} coordinates, got {}", dim, j.size()));
  for (std::size_t i = 0; i < dim; ++i)
    if (!number(j[i], fmt::format("{}[{}]", path, i), &out[i])) return false;
  return true;
}

bool CaseReader::point2(const json& j, const std::string& path, Point2* p) const {
  double c[2];
  if (!coords(j, path, 2, c)) return false;
  *p = {c[0], c[1]};
  return true;
}

bool CaseReader::point3(const json& j, const std::string& path, Point3* p) const {
  double c[3];
  if (!coords(j, path, 3, c)) return false;
  *p = {c[0], c[1], c[2]};
  return true;
}

const json* CaseReader::member(const json& obj, const std::string& key) const {
  auto it = obj.find(key);
  if (it == obj.end()) {
    fail(key, "missing");
    return nullptr;
  }
  return &*it;
}

}  // namespace polyaudit
