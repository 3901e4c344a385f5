#pragma once
// Structure-aware decoding for coverage-guided fuzzers: bytes become grid
// coordinates, reused coordinates (so vertices and queries coincide), ulp
// nudges and special values, never uniform float ranges (which almost never
// hit an exact degeneracy).
#include <cstddef>
#include <cstdint>
#include <vector>

#include "cases/case.h"

namespace polyaudit {

/// Decodes bytes into a case of `kind`. Total: any bytes give a valid case
/// (missing bytes read as 0; NaN and Inf become 0).
/// Per coordinate, one opcode byte:
///   0..127    the integer op - 64
///   128..159  a copy of an earlier coordinate (op - 128, modulo how many there are)
///   160..191  a special value (zero, -0, powers of two near the extremes, 0.1, 1e15, ...)
///   192..223  (next byte as int8) * 2^(op - 208)
///   224..254  the previous coordinate nudged by (next byte as int8) ulps
///   255       the next 8 bytes as a raw double
Case decode_case(Kind kind, const std::uint8_t* data, std::size_t size);

/// Bytes that decode_case turns back into c, bit for bit (raw doubles): seeds
/// for a fuzzer's corpus from the regression corpus.
std::vector<std::uint8_t> encode_case(const Case& c);

}  // namespace polyaudit
