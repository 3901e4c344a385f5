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

#include "generate/generators.h"
#include "generate/stream_digest.h"

namespace polyaudit::testing {

BOOST_AUTO_TEST_SUITE(generators)

BOOST_AUTO_TEST_CASE(every_kind_has_its_own_stream_fixed_by_its_name) {
  std::set<std::uint64_t> streams;
  for (Kind k : all_kinds()) BOOST_TEST(streams.insert(kind_stream(k)).second, name(k) << " shares a stream");
}

BOOST_AUTO_TEST_CASE(the_first_cases_of_every_kind_are_pinned) {
  const std::map<std::string, std::uint64_t>& pinned = pinned_stream_digests();
  for (Kind k : all_kinds()) {
    const std::uint64_t d = digest(k);
    BOOST_TEST_MESSAGE(name(k) << ": 0x" << std::hex << d);
    const auto it = pinned.find(std::string(name(k)));
    BOOST_TEST((it != pinned.end() && it->second == d), name(k) << ": its cases changed (digest 0x" << std::hex << d
                                                                << "): bump kGeneratorVersion and pin the new digest");
  }
}

BOOST_AUTO_TEST_SUITE_END()

}  // namespace polyaudit::testing
