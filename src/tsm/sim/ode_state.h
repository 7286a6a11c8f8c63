#pragma once
// The integrator state x = [q; q̇] of a closed-loop simulation, as a
// Boost.Odeint state type: 2n doubles in a fixed-capacity buffer.
//
// It lives on the stack (a step allocates nothing, so concurrent runs share
// no heap) and is a Boost range over the 2n entries in use, so odeint's
// range_algebra loops over exactly those, as it would for a
// std::vector<double> of size 2n: same operations, same results. It is
// declared resizeable so that odeint sizes its stage buffers from the
// initial state.
#include <array>
#include <boost/numeric/odeint/util/is_resizeable.hpp>
#include <cstddef>

#include "tsm/common/types.h"

namespace tsm {

class OdeState {
 public:
  using value_type = double;
  using iterator = double*;
  using const_iterator = const double*;
  using size_type = std::size_t;

  OdeState() = default;
  explicit OdeState(std::size_t size) { resize(size); }

  std::size_t size() const { return size_; }
  /// size <= 2 kMaxDof. New entries are left unset: odeint writes every entry
  /// of a stage buffer before it reads it.
  void resize(std::size_t size) { size_ = size; }

  double* data() { return data_.data(); }
  const double* data() const { return data_.data(); }
  iterator begin() { return data(); }
  iterator end() { return data() + size_; }
  const_iterator begin() const { return data(); }
  const_iterator end() const { return data() + size_; }
  double& operator[](std::size_t i) { return data_[i]; }
  double operator[](std::size_t i) const { return data_[i]; }

 private:
  std::array<double, 2 * kMaxDof> data_;
  std::size_t size_ = 0;
};

}  // namespace tsm

namespace boost::numeric::odeint {

template <>
struct is_resizeable<tsm::OdeState> : boost::true_type {};

}  // namespace boost::numeric::odeint
