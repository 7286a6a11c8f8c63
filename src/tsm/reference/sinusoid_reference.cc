#include "tsm/reference/sinusoid_reference.h"

#include <cmath>
#include <string>

#include "tsm/common/error.h"

namespace tsm {

SinusoidReference::SinusoidReference(Vec offset, std::vector<SinusoidTerm> terms)
    : offset_(std::move(offset)), terms_(std::move(terms)) {
  const int n = dof();
  for (size_t k = 0; k < terms_.size(); ++k) {
    const SinusoidTerm& term = terms_[k];
    if (term.amplitude.size() != n || term.omega.size() != n || term.phase.size() != n) {
      throw InvalidArgument("reference.terms[" + std::to_string(k) + "]",
                            "expected " + std::to_string(n) + " values per field");
    }
    for (int i = 0; i < n; ++i) {
      RequireAtLeast("reference.omega[" + std::to_string(i) + "]", term.omega(i), 0.0);
    }
  }
}

void SinusoidReference::DoEvaluate(double t, ReferenceSample& r) const {
  const int n = dof();
  for (int i = 0; i < n; ++i) {  // not a copy of runtime length (a memcpy call)
    r.q(i) = offset_(i);
    r.qdot(i) = 0.0;
    r.qddot(i) = 0.0;
  }
  for (const SinusoidTerm& term : terms_) {
    for (int i = 0; i < n; ++i) {
      const double a = term.amplitude(i), w = term.omega(i);
      const double arg = w * t + term.phase(i);
      const double sn = std::sin(arg), cs = std::cos(arg);
      r.q(i) += a * sn;
      r.qdot(i) += a * w * cs;
      r.qddot(i) -= a * w * w * sn;
    }
  }
}

}  // namespace tsm
