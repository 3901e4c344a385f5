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
      {"point-in-polygon", 0x6565544025e1db2eull},   {"point-in-convex-polygon", 0x9f05eef7c210b86eull},
      {"point-in-triangle", 0xc75882fec85f0218ull},  {"point-in-multipolygon", 0xecf3e4c688c49d18ull},
      {"ray-triangle", 0x42e35c25783ef6b3ull},       {"ray-polygon", 0x8b5553a50bc870a2ull},
      {"barycentric", 0x63d2fd52567062b7ull},        {"affine-barycentric", 0x7552847e463b0732ull},
      {"point-in-polyhedron", 0x61d3bb3eea5fb83ull}, {"ray-box", 0x4b0bf15601f25a92ull},
      {"ray-mesh", 0x7c0c066e46dd4385ull},
  };
  return pinned;
}

}  // namespace polyaudit::testing
