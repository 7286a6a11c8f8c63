#pragma once
// The simulator's integrator state and its odeint traits, and the joint
// copies the per-step code makes (internal to the simulator: included by
// tsm/sim/simulator.cc and the files of its run, nothing else).
#include <algorithm>
#include <array>
#include <boost/numeric/odeint.hpp>

#include "tsm/common/copy_entries.h"
#include "tsm/common/types.h"
#include "tsm/reference/reference.h"

namespace tsm::sim_internal {

// The integrator state [q; q̇] of an n-joint loop: 2n doubles in a buffer
// of fixed capacity, so a step allocates nothing. odeint sees a resizable
// range (range_algebra over the 2n entries; see the traits below), so one
// instantiation serves every joint count.
class State {
 public:
  using value_type = double;
  using iterator = double*;
  using const_iterator = const double*;

  State() { v_.fill(0.0); }
  explicit State(int n) : size_(2 * n) { v_.fill(0.0); }
  double& operator[](int i) { return v_[i]; }
  double operator[](int i) const { return v_[i]; }
  double* data() { return v_.data(); }
  const double* data() const { return v_.data(); }
  iterator begin() { return v_.data(); }
  iterator end() { return v_.data() + size_; }
  const_iterator begin() const { return v_.data(); }
  const_iterator end() const { return v_.data() + size_; }
  int size() const { return size_; }
  void resize(int size) { size_ = size; }

 private:
  std::array<double, 2 * kMaxDof + kMaxDof> v_;  ///< + kMaxDof: Joints() reads a whole capacity
  int size_ = 0;
};

}  // namespace tsm::sim_internal

// odeint's resizing of State: its temporaries take the size of the state.
namespace boost::numeric::odeint {
template <>
struct is_resizeable<tsm::sim_internal::State> : boost::true_type {};
template <>
struct same_size_impl<tsm::sim_internal::State, tsm::sim_internal::State> {
  static bool same_size(const tsm::sim_internal::State& a, const tsm::sim_internal::State& b) {
    return a.size() == b.size();
  }
};
template <>
struct resize_impl<tsm::sim_internal::State, tsm::sim_internal::State> {
  static void resize(tsm::sim_internal::State& a, const tsm::sim_internal::State& b) {
    a.resize(b.size());
  }
};
}  // namespace boost::numeric::odeint

namespace tsm::sim_internal {

// The n entries of a state from `offset`, q (offset 0) or q̇ (offset n), in
// place: what the plant reads (q, q̇) and writes (q̈ into dx/dt).
inline ConstVecMap JointsAt(const State& x, int offset, int n) { return {x.data() + offset, n}; }
inline VecMap JointsAt(State& x, int offset, int n) { return {x.data() + offset, n}; }

// The n entries of a state from `offset` copied into v (of size n), or into
// a new vector.
inline void LoadJoints(const State& x, int offset, Vec& v) {
  CopyEntries(x.data() + offset, static_cast<int>(v.size()), v.data());
}
inline Vec Joints(const State& x, int offset, int n) {
  Vec v(n);
  LoadJoints(x, offset, v);
  return v;
}

// to = from for n-joint vectors.
inline void Assign(Vec& to, const Vec& from) {
  to.resize(from.size());
  CopyEntries(from.data(), static_cast<int>(from.size()), to.data());
}
inline void Assign(ReferenceSample& to, const ReferenceSample& from) {
  Assign(to.q, from.q);
  Assign(to.qdot, from.qdot);
  Assign(to.qddot, from.qddot);
}

}  // namespace tsm::sim_internal
