// The one test binary: the suites registered by BOOST_AUTO_TEST_CASE, plus
// one test case per corpus file, registered at start-up.
#define BOOST_TEST_ALTERNATIVE_INIT_API
#include <boost/test/included/unit_test.hpp>

#include "corpus/corpus_registry.h"
#include "kinds/builtin.h"

bool init_unit_test() {
  boost::unit_test::framework::master_test_suite().p_name.value = "polyaudit";
  polyaudit::register_builtin_kinds();
  polyaudit::testing::register_corpus_tests(POLYAUDIT_SOURCE_DIR "/tests/corpus");
  return true;
}
