#pragma once
// The CI regression suite: corpus/<kind>/<signature>, one test case per file.
#include <string>

namespace polyaudit::testing {

/// Registers suite "corpus" with a sub-suite per kind and a test case per
/// corpus file, so `--run_test=corpus/<kind>/<signature>` runs one file.
void register_corpus_tests(const std::string& dir);

}  // namespace polyaudit::testing
