#pragma once
// Random linear systems for the SPD-solve tests, and bit-for-bit comparison.
#include <Eigen/Cholesky>
#include <cmath>
#include <cstring>

#include "tsm/common/random.h"
#include "tsm/common/types.h"

namespace tsm::test {

/// True when a and b hold the same doubles, bit for bit (NaN == NaN, 0 != −0).
inline bool SameBits(const Vec& a, const Vec& b) {
  if (a.size() != b.size()) return false;
  return std::memcmp(a.data(), b.data(), sizeof(double) * a.size()) == 0;
}

/// Eigen's LLT solution, the reference of both solvers.
inline Vec LltSolve(const Mat& a, const Vec& b) { return a.llt().solve(b); }

/// A random SPD matrix B Bᵀ + εI, with entries spread over several decades.
inline Mat RandomSpd(Rng& rng, int n) {
  Mat b(n, n);
  for (int i = 0; i < n; ++i)
    for (int j = 0; j < n; ++j)
      b(i, j) = rng.Uniform(-1.0, 1.0) * std::pow(10.0, rng.Uniform(-3, 3));
  Mat a = b * b.transpose();
  a.diagonal().array() += 1e-6;
  return a;
}

/// A random vector with entries spread over several decades.
inline Vec RandomVec(Rng& rng, int n) {
  Vec v(n);
  for (int i = 0; i < n; ++i) v(i) = rng.Uniform(-1.0, 1.0) * std::pow(10.0, rng.Uniform(-4, 4));
  return v;
}

}  // namespace tsm::test
