#pragma once
// A digest of a kind's first 1000 cases (targeted, float, uniform, and
// cells), and the pinned digests of the kinds' streams (ray-mesh's since
// generator version 3, the spawn cases; the others' since version 2):
// shared by the streams test and the dummy-kind test.
#include <cstdint>
#include <map>
#include <string>

#include "cases/case_json.h"
#include "generate/generators.h"

namespace polyaudit::testing {

/// FNV-1a over the cases' JSON (every double as a hexfloat: bit for bit).
inline std::uint64_t digest(Kind kind) {
  std::uint64_t h = 0xcbf29ce484222325ull;
  auto mix = [&](const std::string& s) {
    for (unsigned char c : s) h = (h ^ c) * 0x100000001b3ull;
  };
  for (std::uint64_t i = 0; i < 1000; ++i) {
    mix(case_to_json(generate(kind, 1, i).value).dump());
    mix(case_to_json(generate(kind, 7, i, GenOptions{true, false}).value).dump());
    mix(case_to_json(generate(kind, 1, i, GenOptions{false, true}).value).dump());
    if (has_cells_checks(kind) && i < 200) mix(case_to_json(generate_cells(kind, 1, i, false).value).dump());
  }
  return h;
}

inline const std::map<std::string, std::uint64_t>& pinned_stream_digests() {
  static const std::map<std::string, std::uint64_t> pinned = {
      {"point-in-polygon", 0xce7877f71424d02bull},   {"point-in-convex-polygon", 0x9f05eef7c210b86eull},
      {"point-in-triangle", 0x9728e6fdd21c84a6ull},  {"point-in-multipolygon", 0xdd8106ce753f4a97ull},
      {"ray-triangle", 0x9c1d465501aa73aaull},       {"ray-polygon", 0xbcbaffd5c078cf62ull},
      {"barycentric", 0xba527f483f2fe904ull},        {"affine-barycentric", 0x5c77b60dfb96bc2bull},
      {"point-in-polyhedron", 0x61d3bb3eea5fb83ull}, {"ray-box", 0x4b0bf15601f25a92ull},
      {"ray-mesh", 0x7c0c066e46dd4385ull},
  };
  return pinned;
}

}  // namespace polyaudit::testing
