// Replay tokens last: every kind's cases are frozen by its name. A digest
// of each kind's first 1000 cases (targeted, float, uniform, cells) is
// pinned here; adding or reordering kinds must not change one. A change to
// a generator changes its digest: then bump kGeneratorVersion (so that old
// checkpoints are refused) and pin the new digest.
#include <boost/test/unit_test.hpp>
#include <cstdint>
#include <map>
#include <set>
#include <string>

#include "polyaudit/cases/case_json.h"
#include "polyaudit/generate/generators.h"

namespace polyaudit::testing {
namespace {

/// FNV-1a over the cases' JSON (every double as a hexfloat: bit for bit).
std::uint64_t digest(Kind kind) {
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

}  // namespace

BOOST_AUTO_TEST_SUITE(generators)

BOOST_AUTO_TEST_CASE(every_kind_has_its_own_stream_fixed_by_its_name) {
  std::set<std::uint64_t> streams;
  for (Kind k : kAllKinds) BOOST_TEST(streams.insert(kind_stream(k)).second, name(k) << " shares a stream");
}

BOOST_AUTO_TEST_CASE(the_first_cases_of_every_kind_are_pinned) {
  const std::map<std::string, std::uint64_t> pinned = {
      {"point-in-polygon", 0x6565544025e1db2eull},  {"point-in-convex-polygon", 0x9f05eef7c210b86eull},
      {"point-in-triangle", 0xc75882fec85f0218ull}, {"point-in-multipolygon", 0xecf3e4c688c49d18ull},
      {"ray-triangle", 0x42e35c25783ef6b3ull},      {"ray-polygon", 0x8b5553a50bc870a2ull},
      {"barycentric", 0x63d2fd52567062b7ull},       {"affine-barycentric", 0x7552847e463b0732ull},
  };
  for (Kind k : kAllKinds) {
    const std::uint64_t d = digest(k);
    BOOST_TEST_MESSAGE(name(k) << ": 0x" << std::hex << d);
    const auto it = pinned.find(std::string(name(k)));
    BOOST_TEST((it != pinned.end() && it->second == d), name(k) << ": its cases changed (digest 0x" << std::hex << d
                                                                << "): bump kGeneratorVersion and pin the new digest");
  }
}

BOOST_AUTO_TEST_SUITE_END()

}  // namespace polyaudit::testing
