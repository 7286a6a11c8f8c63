#pragma once
// A copy of a few joint entries for the per-sample paths (the simulation's
// stages, the law's output).
#include "tsm/common/types.h"

namespace tsm {

// n <= kMaxDof entries copied one by one, as a jump into a run of scalar
// copies: a vector load of entries just stored one by one (by the
// integrator, the plant or the law) waits for the stores to reach the cache
// (they are not forwarded), a copy of runtime length becomes a call to
// memcpy, and a loop over the fixed bound tests every entry.
inline void CopyEntries(const double* from, int n, double* to) {
  static_assert(kMaxDof == 7);
  switch (n) {
    case 7:
      to[6] = from[6];
      [[fallthrough]];
    case 6:
      to[5] = from[5];
      [[fallthrough]];
    case 5:
      to[4] = from[4];
      [[fallthrough]];
    case 4:
      to[3] = from[3];
      [[fallthrough]];
    case 3:
      to[2] = from[2];
      [[fallthrough]];
    case 2:
      to[1] = from[1];
      [[fallthrough]];
    case 1:
      to[0] = from[0];
      [[fallthrough]];
    default:
      break;
  }
}

}  // namespace tsm
