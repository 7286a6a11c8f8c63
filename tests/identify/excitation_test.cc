// Excitation design (src/tsm/identify/excitation.h): the Fourier series'
// analytic derivatives against central differences and its sinusoid form
// against SinusoidReference; designs for the PUMA 560 and the Panda that keep
// every limit on a grid ten times finer than the design points, lower the
// condition number of the random start, and are the same for the same seed;
// bad inputs named.
#include "tsm/identify/excitation.h"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <limits>

#include "support/random_chain.h"
#include "tsm/common/error.h"
#include "tsm/common/random.h"
#include "tsm/reference/sinusoid_reference.h"

namespace tsm {
namespace {

FourierTrajectory RandomSeries(Rng& rng, int n, int harmonics, double period) {
  FourierTrajectory f;
  f.omega = 2.0 * M_PI / period;
  f.q0 = Vec(n);
  f.a.resize(n, harmonics);
  f.b.resize(n, harmonics);
  for (int j = 0; j < n; ++j) {
    f.q0(j) = rng.Uniform(-1.0, 1.0);
    for (int l = 0; l < harmonics; ++l) {
      f.a(j, l) = rng.Uniform(-0.5, 0.5);
      f.b(j, l) = rng.Uniform(-0.5, 0.5);
    }
  }
  return f;
}

TEST(FourierTrajectoryTest, DerivativesMatchCentralDifferences) {
  Rng rng(3);
  const FourierTrajectory f = RandomSeries(rng, 4, 5, 8.0);
  EXPECT_DOUBLE_EQ(f.period(), 8.0);
  const double h = 1e-5;
  Vec q, qd, qdd, qp, qdp, qddp, qm, qdm, qddm;
  for (double t : {0.0, 0.37, 2.5, 7.9}) {
    f.Evaluate(t, q, qd, qdd);
    f.Evaluate(t + h, qp, qdp, qddp);
    f.Evaluate(t - h, qm, qdm, qddm);
    for (int j = 0; j < 4; ++j) {
      EXPECT_NEAR((qp(j) - qm(j)) / (2 * h), qd(j), 1e-7 * (1 + std::abs(qd(j)))) << t;
      EXPECT_NEAR((qdp(j) - qdm(j)) / (2 * h), qdd(j), 1e-7 * (1 + std::abs(qdd(j)))) << t;
    }
    // Periodic.
    f.Evaluate(t + f.period(), qp, qdp, qddp);
    EXPECT_LT((qp - q).norm(), 1e-12);
    EXPECT_LT((qdp - qd).norm(), 1e-12);
  }
}

TEST(FourierTrajectoryTest, SinusoidTermsAreTheSameMotion) {
  Rng rng(4);
  const FourierTrajectory f = RandomSeries(rng, 3, 4, 5.0);
  const SinusoidReference reference(f.q0, f.SinusoidTerms());
  Vec q, qd, qdd;
  for (double t : {0.0, 0.8, 3.3}) {
    f.Evaluate(t, q, qd, qdd);
    const ReferenceSample r = reference.Evaluate(t);
    EXPECT_LT((r.q - q).norm(), 1e-12);
    EXPECT_LT((r.qdot - qd).norm(), 1e-12);
    EXPECT_LT((r.qddot - qdd).norm(), 1e-11);
  }
}

struct Robot {
  const char* name;
  RigidBodyChain chain;
  ExcitationLimits limits;
};

// Position limits as robots/puma560.urdf declares them; velocity limits its
// <limit velocity>, accelerations 10 rad/s².
Robot Puma() {
  Robot r{"PUMA 560", test::Puma560Chain(), {}};
  r.limits.lower =
      (Vec(6) << -2.792526803, -0.785398163, -3.926990817, -1.919862177, -1.745329252, -4.64257581)
          .finished();
  r.limits.upper =
      (Vec(6) << 2.792526803, 3.926990817, 0.785398163, 2.967059728, 1.745329252, 4.64257581)
          .finished();
  r.limits.velocity = (Vec(6) << 8, 10, 10, 5, 5, 5).finished();
  r.limits.acceleration = Vec::Constant(6, 10.0);
  return r;
}

// Position and velocity limits as robots/panda.urdf declares them,
// accelerations those of Franka's datasheet.
Robot Panda() {
  Robot r{"Panda", test::PandaChain(), {}};
  r.limits.lower =
      (Vec(7) << -2.8973, -1.7628, -2.8973, -3.0718, -2.8973, -0.0175, -2.8973).finished();
  r.limits.upper = (Vec(7) << 2.8973, 1.7628, 2.8973, -0.0698, 2.8973, 3.7525, 2.8973).finished();
  r.limits.velocity = (Vec(7) << 2.175, 2.175, 2.175, 2.175, 2.61, 2.61, 2.61).finished();
  r.limits.acceleration = (Vec(7) << 15, 7.5, 10, 12.5, 15, 20, 20).finished();
  return r;
}

// A small search: the test is about the limits and the improvement, not the
// optimum. q0 empty: optimised.
ExcitationOptions SmallSearch() {
  ExcitationOptions o;
  o.period = 10.0;
  o.harmonics = 3;
  o.design_points = 40;
  o.evaluations = 500;
  o.seed = 7;
  return o;
}

// Every limit on 10× the design points, computed here from Evaluate.
void ExpectWithinLimits(const Robot& r, const ExcitationOptions& o, const FourierTrajectory& f) {
  const int n = r.chain.n, points = 10 * o.design_points;
  const double m = r.limits.position_margin;
  Vec q, qd, qdd;
  for (int k = 0; k <= points; ++k) {
    const double t = f.period() * k / points;
    f.Evaluate(t, q, qd, qdd);
    for (int j = 0; j < n; ++j) {
      ASSERT_GE(q(j), r.limits.lower(j) + m) << r.name << " joint " << j + 1 << " t " << t;
      ASSERT_LE(q(j), r.limits.upper(j) - m) << r.name << " joint " << j + 1 << " t " << t;
      ASSERT_LE(std::abs(qd(j)), r.limits.velocity(j)) << r.name << " joint " << j + 1;
      ASSERT_LE(std::abs(qdd(j)), r.limits.acceleration(j)) << r.name << " joint " << j + 1;
    }
  }
}

void ExpectGoodDesign(const Robot& r, const ExcitationOptions& o) {
  const ExcitationResult res = DesignExcitation(r.chain, r.limits, o);
  std::printf("%s: condition number %.1f (random start %.1f), %d base parameters, %d evaluations\n",
              r.name, res.condition_number, res.start_condition_number, res.rank, res.evaluations);
  EXPECT_FALSE(res.interrupted);
  EXPECT_EQ(res.evaluations, o.evaluations);
  EXPECT_LT(res.condition_number, res.start_condition_number) << r.name;
  EXPECT_TRUE(std::isfinite(res.condition_number));
  ExpectWithinLimits(r, o, res.start);
  ExpectWithinLimits(r, o, res.trajectory);
  // The reported condition number is the design's, on the design points and the fixed base.
  std::vector<int> base;
  const RegressorLayout layout{r.chain.n, o.rotor_inertia, o.friction, Vec()};
  for (int c = 0; c < layout.Columns(); ++c) {
    for (const std::string& name : res.base_parameters) {
      if (name == layout.ColumnName(c)) base.push_back(c);
    }
  }
  ASSERT_EQ(static_cast<int>(base.size()), res.rank);
  EXPECT_DOUBLE_EQ(
      ExcitationConditionNumber(r.chain, layout, res.trajectory, o.design_points, base),
      res.condition_number);
  // Fewer base parameters than columns: some never show in the joint torques.
  EXPECT_LT(res.rank, layout.Columns());
  EXPECT_GT(res.rank, 0);
}

TEST(DesignExcitationTest, PumaAboutItsMidpointsKeepsItsLimitsAndImprovesOnTheStart) {
  const Robot r = Puma();
  ExcitationOptions o = SmallSearch();
  o.q0 = 0.5 * (r.limits.lower + r.limits.upper);
  ExpectGoodDesign(r, o);
}

TEST(DesignExcitationTest, PandaWithOptimisedOffsetsKeepsItsLimitsAndImproves) {
  ExcitationOptions o = SmallSearch();
  o.q0 = Vec();  // optimised
  o.rotor_inertia = true;
  ExpectGoodDesign(Panda(), o);
}

TEST(DesignExcitationTest, AnUnlimitedJointHasNoPositionConstraint) {
  Robot r = Puma();
  r.limits.lower(5) = -std::numeric_limits<double>::infinity();
  r.limits.upper(5) = std::numeric_limits<double>::infinity();
  r.name = "PUMA 560, joint 6 unlimited";
  ExcitationOptions o = SmallSearch();
  o.evaluations = 150;
  o.q0 = Vec();
  const ExcitationResult res = DesignExcitation(r.chain, r.limits, o);
  EXPECT_LE(res.condition_number, res.start_condition_number);
  r.limits.lower(5) = -1e300;  // the check below then skips joint 6's position
  r.limits.upper(5) = 1e300;
  ExpectWithinLimits(r, o, res.trajectory);
}

TEST(DesignExcitationTest, SameSeedSameDesign) {
  const Robot r = Puma();
  ExcitationOptions o = SmallSearch();
  o.evaluations = 200;
  const ExcitationResult a = DesignExcitation(r.chain, r.limits, o);
  const ExcitationResult b = DesignExcitation(r.chain, r.limits, o);
  EXPECT_EQ(a.trajectory.a, b.trajectory.a);
  EXPECT_EQ(a.trajectory.b, b.trajectory.b);
  EXPECT_EQ(a.trajectory.q0, b.trajectory.q0);
  EXPECT_EQ(a.condition_number, b.condition_number);
  o.seed = 8;
  const ExcitationResult c = DesignExcitation(r.chain, r.limits, o);
  EXPECT_NE(a.trajectory.a, c.trajectory.a);
}

TEST(DesignExcitationTest, StopsWhenAsked) {
  const Robot r = Puma();
  ExcitationOptions o = SmallSearch();
  std::atomic<bool> stop{false};
  int calls = 0;
  o.stop = &stop;
  o.progress = [&](int done, int total) {
    ++calls;
    EXPECT_EQ(total, o.evaluations);
    if (done == 20) stop.store(true);
  };
  const ExcitationResult res = DesignExcitation(r.chain, r.limits, o);
  EXPECT_TRUE(res.interrupted);
  EXPECT_EQ(res.evaluations, 20);
  EXPECT_EQ(calls, 20);
}

TEST(DesignExcitationTest, BadInputsAreNamed) {
  const Robot r = Puma();
  const auto field_of = [&](ExcitationLimits limits, ExcitationOptions o) -> std::string {
    try {
      CheckExcitationInputs(r.chain, limits, o);
    } catch (const InvalidArgument& e) {
      return e.field();
    }
    return "";
  };
  const ExcitationOptions o = SmallSearch();
  EXPECT_EQ(field_of(r.limits, o), "");
  ExcitationLimits l = r.limits;
  l.velocity(1) = -1.0;
  EXPECT_EQ(field_of(l, o), "velocity_limit[1]");
  l = r.limits;
  l.acceleration = Vec::Constant(5, 1.0);
  EXPECT_EQ(field_of(l, o), "acceleration_limit");
  l = r.limits;
  l.position_margin = 1.0;  // joint 5's range is 3.49 rad: 1.49 rad left
  EXPECT_EQ(field_of(l, o), "");
  l.position_margin = 2.0;
  EXPECT_EQ(field_of(l, o), "position_margin");
  ExcitationOptions p = o;
  p.q0 = Vec::Zero(6);
  p.q0(4) = 1.7;  // joint 5 reaches 1.745 rad; with the margin 1.695
  EXPECT_EQ(field_of(r.limits, p), "q0[4]");
  p = o;
  p.design_points = 4 * p.harmonics - 1;
  EXPECT_EQ(field_of(r.limits, p), "design_points");
  EXPECT_THROW(DesignExcitation(r.chain, l, o), InvalidArgument);
}

}  // namespace
}  // namespace tsm
