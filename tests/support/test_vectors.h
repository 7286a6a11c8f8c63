#pragma once
// Small joint vectors for tests.
#include "tsm/common/types.h"

namespace tsm::test {

/// The 2-vector (a, b).
inline Vec Vec2(double a, double b) {
  Vec v(2);
  v << a, b;
  return v;
}

}  // namespace tsm::test
