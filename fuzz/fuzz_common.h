#pragma once
// Shared by every libFuzzer target: decode the bytes, run every built-in that
// applies, compare with the exact oracle, re-check with the second oracle.
#include <cstddef>
#include <cstdint>

#include "geom/answer.h"
#include "geom/contract.h"

namespace polyaudit::fuzz {

/// The body of LLVMFuzzerTestOneInput for one kind. A verified mismatch calls
/// a distinct noinline function per (implementation, class) and aborts, so
/// crash deduplication by stack works; with POLYAUDIT_FUZZ_CONTINUE=1 in the
/// environment it prints the mismatch line and goes on. POLYAUDIT_FUZZ_IMPL
/// (a glob) restricts the implementations.
int run_input(Kind kind, const std::uint8_t* data, std::size_t size);

}  // namespace polyaudit::fuzz
