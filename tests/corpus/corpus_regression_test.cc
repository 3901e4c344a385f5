// Each corpus file replays: the oracles' recorded answer and every recorded
// implementation answer must be what this build computes.
#include <filesystem>
#include <map>

#include <boost/test/unit_test.hpp>

#include "corpus/corpus.h"
#include "corpus/corpus_registry.h"

namespace polyaudit::testing {
namespace {

namespace fs = std::filesystem;
namespace utf = boost::unit_test;

void replay_file(const std::string& path) {
  CorpusEntry e;
  std::string err;
  BOOST_TEST_REQUIRE(read_entry_file(path, &e, &err), err);
  BOOST_TEST_REQUIRE(!e.answers.empty(), path << ": no recorded answers");
  for (const Difference& d : replay_entry(e))
    BOOST_ERROR(path << ": " << d.field << ": recorded " << d.recorded << ", received " << d.received);
}

}  // namespace

void register_corpus_tests(const std::string& dir) {
  std::map<std::string, utf::test_suite*> kinds;
  utf::test_suite* corpus = BOOST_TEST_SUITE("corpus");
  for (const std::string& path : corpus_files(dir)) {
    const fs::path p(path);
    const std::string kind = p.parent_path().filename().string();
    utf::test_suite*& suite = kinds[kind];
    if (!suite) {
      suite = BOOST_TEST_SUITE(kind);
      corpus->add(suite);
    }
    suite->add(utf::make_test_case([path] { replay_file(path); }, p.stem().string(), __FILE__, __LINE__));
  }
  utf::framework::master_test_suite().add(corpus);
}

}  // namespace polyaudit::testing
