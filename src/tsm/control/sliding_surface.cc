#include "tsm/control/sliding_surface.h"

#include <string>

#include "tsm/common/error.h"

namespace tsm {

SlidingSurface::SlidingSurface(Vec beta, Vec gamma)
    : beta_(std::move(beta)), gamma_(std::move(gamma)) {
  if (beta_.size() != gamma_.size()) {
    throw InvalidArgument("gamma", "expected " + std::to_string(beta_.size()) +
                                       " values (one per joint), got " +
                                       std::to_string(gamma_.size()));
  }
  for (int i = 0; i < dof(); ++i) {
    const std::string idx = "[" + std::to_string(i) + "]";
    RequireGreater("beta" + idx, beta_(i), 0.0);
    RequireOpenInterval("gamma" + idx, gamma_(i), 1.0, 2.0);
  }
}

Vec SlidingSurface::s(const Vec& e, const Vec& edot) const {
  Vec out(dof());
  for (int i = 0; i < dof(); ++i) out(i) = s(i, e(i), edot(i));
  return out;
}

Vec SlidingSurface::EquivalentTerm(const Vec& edot) const {
  Vec out(dof());
  for (int i = 0; i < dof(); ++i) out(i) = EquivalentTerm(i, edot(i));
  return out;
}

}  // namespace tsm
