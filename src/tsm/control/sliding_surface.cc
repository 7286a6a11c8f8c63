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
  const std::vector<LawParameter>& p = Parameters();
  for (int i = 0; i < dof(); ++i) {
    const std::string idx = "[" + std::to_string(i) + "]";
    p[0].Check("beta" + idx, beta_(i));
    p[1].Check("gamma" + idx, gamma_(i));
  }
}

const std::vector<LawParameter>& SlidingSurface::Parameters() {
  static const std::vector<LawParameter> p = {
      OpenRange("beta", "s^gamma rad^(1-gamma)", 0.0, kInfinity, {0.12, 2.0}),
      OpenRange("gamma", "1", 1.0, 2.0, {1.05, 1.95})};  // 1 < γ < 2, eq. (13)
  return p;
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
