#pragma once
// Bit-for-bit equality of doubles and joint vectors: NaN equals the same NaN,
// 0 differs from −0. Two computations on bit-equal inputs give bit-equal
// results, which is what reusing a result needs (== would mix up ±0).
#include <cstdint>
#include <cstring>

#include "tsm/common/types.h"

namespace tsm {

inline std::uint64_t Bits(double v) {
  std::uint64_t u;
  std::memcpy(&u, &v, sizeof u);
  return u;
}

inline bool BitEqual(double a, double b) { return Bits(a) == Bits(b); }

inline bool BitEqual(const Vec& a, const Vec& b) {
  if (a.size() != b.size()) return false;
  for (int i = 0; i < a.size(); ++i) {
    if (!BitEqual(a(i), b(i))) return false;
  }
  return true;
}

}  // namespace tsm
