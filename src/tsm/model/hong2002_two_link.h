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
  std::optional<Mat> CoriolisMatrix(const Vec& q, const Vec& qdot) const override;
  std::optional<double> PotentialEnergy(const Vec& q) const override;
  std::unique_ptr<Manipulator> WithScaledLinks(const Vec& factors) const override;

  const Hong2002Parameters& parameters() const { return p_; }

 protected:
  Mat DoM(const Vec& q, ManipulatorData& data) const override;
  Vec DoG(const Vec& q, ManipulatorData& data) const override;
  Vec DoCoriolisTorque(const Vec& q, const Vec& qdot, ManipulatorData& data) const override;
  /// (τ − G) / diag(M): the generic M⁻¹(τ − C q̇ − G) up to rounding, with
  /// neither a factorisation of the diagonal M nor C q̇ (zero).
  void DoForwardDynamics(const double* q, const double* qdot, const Vec& tau, ManipulatorData& data,
                         double* qddot) const override;
  /// M q̈ + G without forming M and C q̇ (equal to the generic formula up to
  /// the sign of a zero).
  Vec DoInverseDynamics(const Vec& q, const Vec& qdot, const Vec& qddot,
                        ManipulatorData& data) const override;

 private:
  Hong2002Parameters p_;
  Mat m_;  ///< M, formed once
};

}  // namespace tsm
