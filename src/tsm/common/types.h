#pragma once
// Linear-algebra types shared by every module.
//
// Vectors and matrices have a run-time size (n joints) but a compile-time
// maximum, so Eigen keeps them on the stack: a simulation step allocates
// nothing, and threads share no heap state.
#include <Eigen/Cholesky>
#include <Eigen/Core>

namespace tsm {

/// Largest number of joints a model may have.
inline constexpr int kMaxDof = 7;

/// Joint-space vector (n entries, n <= kMaxDof).
using Vec = Eigen::Matrix<double, Eigen::Dynamic, 1, 0, kMaxDof, 1>;
/// Joint-space matrix (n x n).
using Mat = Eigen::Matrix<double, Eigen::Dynamic, Eigen::Dynamic, 0, kMaxDof, kMaxDof>;

/// n joint values stored elsewhere, read or written in place: the
/// simulator's state [q; q̇] and its derivative, without a copy into a Vec.
using VecMap = Eigen::Map<Vec>;
using ConstVecMap = Eigen::Map<const Vec>;
inline VecMap MapOf(Vec& v) { return {v.data(), v.size()}; }
inline ConstVecMap MapOf(const Vec& v) { return {v.data(), v.size()}; }

}  // namespace tsm
