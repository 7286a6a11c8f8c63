#include "tsm/reference/tabulated_reference.h"

#include <algorithm>
#include <cmath>
#include <limits>

#include "tsm/common/bit_equal.h"
#include "tsm/common/error.h"

namespace tsm {
namespace {

// The grid point nearest t, or -1 when t is off the grid's range.
long Slot(double t, double inv_spacing, size_t slots) {
  if (!(t >= 0.0)) return -1;
  const double g = std::nearbyint(t * inv_spacing);
  return g < static_cast<double>(slots) ? static_cast<long>(g) : -1;
}

}  // namespace

TabulatedReference::TabulatedReference(std::shared_ptr<const Reference> inner,
                                       const std::vector<double>& instants, double spacing)
    : inner_(std::move(inner)), n_(inner_->dof()), inv_spacing_(1.0 / spacing) {
  RequireGreater("spacing", spacing, 0.0);
  double last = 0.0;
  for (double t : instants) last = std::max(last, t);
  const size_t slots = static_cast<size_t>(std::nearbyint(last * inv_spacing_)) + 1;
  t_.assign(slots * kPerSlot, std::numeric_limits<double>::quiet_NaN());
  values_.assign(t_.size() * 3 * n_, 0.0);
  for (double t : instants) {
    const long slot = Slot(t, inv_spacing_, slots);
    if (slot < 0 || Find(t) >= 0) continue;
    for (long e = slot * kPerSlot; e < (slot + 1) * kPerSlot; ++e) {
      if (!std::isnan(t_[e])) continue;
      const ReferenceSample r = inner_->Evaluate(t);
      double* v = &values_[e * 3 * n_];
      for (int i = 0; i < n_; ++i) {
        v[i] = r.q(i);
        v[n_ + i] = r.qdot(i);
        v[2 * n_ + i] = r.qddot(i);
      }
      t_[e] = t;
      break;
    }
  }
}

long TabulatedReference::Find(double t) const {
  const long slot = Slot(t, inv_spacing_, t_.size() / kPerSlot);
  if (slot < 0) return -1;
  for (long e = slot * kPerSlot; e < (slot + 1) * kPerSlot; ++e) {
    if (BitEqual(t_[e], t)) return e;
  }
  return -1;
}

void TabulatedReference::DoEvaluate(double t, ReferenceSample& out) const {
  const long e = Find(t);
  if (e < 0) {
    inner_->EvaluateInto(t, out);
    return;
  }
  const double* v = &values_[e * 3 * n_];
  for (int i = 0; i < n_; ++i) {
    out.q(i) = v[i];
    out.qdot(i) = v[n_ + i];
    out.qddot(i) = v[2 * n_ + i];
  }
}

}  // namespace tsm
