#pragma once
// The two-link plant of the paper's Section 5 (after Hong et al., 2002):
// M = diag(m1 + m2, m2), C = 0, G = g [0, m2 q2]ᵀ.
#include "tsm/model/manipulator.h"

namespace tsm {

struct Hong2002Parameters {
  double m1 = 18.8;  ///< [kg]
  double m2 = 13.2;  ///< [kg]
  double g = 9.8;    ///< [m/s²] (the paper does not state g)
};

class Hong2002TwoLink final : public Manipulator {
 public:
  /// Throws InvalidArgument unless m1, m2 > 0 and g >= 0.
  explicit Hong2002TwoLink(const Hong2002Parameters& p);

  int dof() const override { return 2; }
  std::string name() const override { return "hong2002_two_link"; }
  Mat M(const Vec& q) const override;
  Mat C(const Vec& q, const Vec& qdot) const override;
  Vec G(const Vec& q) const override;
  double PotentialEnergy(const Vec& q) const override;
  Vec CoriolisTorque(const Vec& q, const Vec& qdot) const override;
  std::unique_ptr<Manipulator> WithScaledLinks(const Vec& factors) const override;
  /// Bit for bit the generic M⁻¹(τ − C q̇ − G), without forming M (constant)
  /// or C q̇ (zero) at every call.
  Vec ForwardDynamics(const Vec& q, const Vec& qdot, const Vec& tau,
                      SpdSolver& solver) const override;
  using Manipulator::ForwardDynamics;

  const Hong2002Parameters& parameters() const { return p_; }

 private:
  Hong2002Parameters p_;
  Mat m_;  ///< M, formed once
};

}  // namespace tsm
