#pragma once
// Planar two-link revolute arm moving in a vertical plane. q1 is measured
// from the horizontal, q2 relative to link 1; gravity acts along −y.
// Standard Lagrangian model (e.g. Spong, Hutchinson & Vidyasagar, §7.4).
#include "tsm/model/manipulator.h"

namespace tsm {

struct Planar2RParameters {
  double l1 = 1.0;   ///< length of link 1 [m]
  double l2 = 0.8;   ///< length of link 2 [m] (kinematics only)
  double m1 = 10.0;  ///< mass of link 1 [kg]
  double m2 = 6.0;   ///< mass of link 2 [kg]
  double lc1 = 0.5;  ///< joint 1 to centre of mass of link 1 [m]
  double lc2 = 0.4;  ///< joint 2 to centre of mass of link 2 [m]
  double I1 = 0.83;  ///< inertia of link 1 about its centre of mass [kg·m²]
  double I2 = 0.32;  ///< inertia of link 2 about its centre of mass [kg·m²]
  double g = 9.81;   ///< [m/s²]
};

class Planar2R final : public Manipulator {
 public:
  /// Throws InvalidArgument on non-positive lengths, masses or inertias,
  /// a centre of mass outside its link, or g < 0.
  explicit Planar2R(const Planar2RParameters& p);

  int dof() const override { return 2; }
  std::string name() const override { return "planar_2r"; }
  std::optional<Mat> CoriolisMatrix(const Vec& q, const Vec& qdot) const override;
  std::optional<double> PotentialEnergy(const Vec& q) const override;
  std::unique_ptr<Manipulator> WithScaledLinks(const Vec& factors) const override;

  const Planar2RParameters& parameters() const { return p_; }

 protected:
  Mat DoM(const Vec& q, ManipulatorData& data) const override;
  Vec DoG(const Vec& q, ManipulatorData& data) const override;
  Vec DoCoriolisTorque(const Vec& q, const Vec& qdot, ManipulatorData& data) const override;
  /// M⁻¹(τ − C q̇ − G) with the closed-form 2 x 2 Cholesky solve (bit for
  /// bit Eigen's LLT, at a fraction of its cost).
  void DoForwardDynamics(const double* q, const double* qdot, const Vec& tau, ManipulatorData& data,
                         double* qddot) const override;

 private:
  Planar2RParameters p_;
};

}  // namespace tsm
