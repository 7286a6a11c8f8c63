// The instants at which a simulation asks the reference
// (ReferenceInstants, src/tsm/sim/simulator.h), and a run against the
// reference tabulated there.
#include <gtest/gtest.h>

#include <algorithm>
#include <memory>
#include <vector>

#include "paper_example.h"
#include "tsm/reference/tabulated_reference.h"
#include "tsm/sim/simulator.h"
#include "tsm/sim/trajectory.h"

// ------------------------------------------------------- tabulated reference

namespace tsm {
namespace {

// Records the instants at which the reference is evaluated.
class RecordingReference final : public Reference {
 public:
  explicit RecordingReference(std::shared_ptr<const Reference> inner) : inner_(std::move(inner)) {}
  int dof() const override { return inner_->dof(); }
  mutable std::vector<double> instants;

 protected:
  void DoEvaluate(double t, ReferenceSample& out) const override {
    instants.push_back(t);
    inner_->EvaluateInto(t, out);
  }

 private:
  std::shared_ptr<const Reference> inner_;
};

// Every instant at which a run with `o` asks the reference is listed. The
// law switches (sign), so no continuous step is taken again in halves, which
// ask between the listed instants (a tabulated reference forwards those).
void ExpectReferenceAskedOnlyAtListedInstants(const SimulationOptions& o) {
  ClosedLoop loop = test::PaperLoop(test::Fig1Law());
  auto recording = std::make_shared<RecordingReference>(loop.reference);
  loop.reference = recording;
  Simulate(loop, o, {});
  const TimeGrid grid = ReferenceInstants(o);
  EXPECT_GT(grid.spacing, 0.0);
  ASSERT_FALSE(recording->instants.empty());
  for (double t : recording->instants) {
    EXPECT_NE(std::find(grid.instants.begin(), grid.instants.end(), t), grid.instants.end()) << t;
  }
}

// A sampled run with 3 substeps per sample and a horizon that is not a
// whole number of periods (a shorter last sample).
SimulationOptions AwkwardSampledOptions() {
  SimulationOptions o = test::SampledOptions(250.0, 1.5e-3);
  o.horizon = 1.0023;
  return o;
}

TEST(SimulatorReferenceInstantsTest, ContinuousRk4AsksTheReferenceOnlyAtTheListedInstants) {
  SimulationOptions o = test::ContinuousOptions(6.0 / 4999);  // an awkward step
  o.horizon = 1.0;
  ExpectReferenceAskedOnlyAtListedInstants(o);
}

TEST(SimulatorReferenceInstantsTest, SampledAsksTheReferenceOnlyAtTheListedInstants) {
  SimulationOptions noisy = AwkwardSampledOptions();
  noisy.noise_sigma_q = test::V2(1e-5, 1e-5);
  ExpectReferenceAskedOnlyAtListedInstants(AwkwardSampledOptions());
  ExpectReferenceAskedOnlyAtListedInstants(noisy);
}

TEST(SimulatorReferenceInstantsTest, AdaptiveHasNoListedInstants) {
  EXPECT_TRUE(
      ReferenceInstants(test::ContinuousOptions(1e-4, IntegratorMethod::kDopri5)).instants.empty());
}

// The run against the reference tabulated at ReferenceInstants(o) is bit for
// bit the run against the reference itself.
void ExpectTabulatedReferenceGivesTheSameRun(const SimulationOptions& o) {
  const ClosedLoop loop = test::Fig4Loop();
  ClosedLoop tabulated = loop;
  const TimeGrid grid = ReferenceInstants(o);
  tabulated.reference =
      std::make_shared<TabulatedReference>(loop.reference, grid.instants, grid.spacing);
  TrajectoryRecorder a, b;
  Simulate(loop, o, {&a});
  Simulate(tabulated, o, {&b});
  ASSERT_EQ(a.records().size(), b.records().size());
  for (size_t k = 0; k < a.records().size(); ++k) {
    const StepRecord &x = a.records()[k], &y = b.records()[k];
    ASSERT_EQ(x.t, y.t);
    ASSERT_EQ(x.q, y.q);
    ASSERT_EQ(x.qdot, y.qdot);
    ASSERT_EQ(x.tau, y.tau);
    ASSERT_EQ(x.s, y.s);
  }
}

TEST(SimulatorReferenceInstantsTest, TabulatedReferenceGivesTheSameContinuousRun) {
  ExpectTabulatedReferenceGivesTheSameRun(test::ContinuousOptions(5e-4));
}

TEST(SimulatorReferenceInstantsTest, TabulatedReferenceGivesTheSameSampledRun) {
  ExpectTabulatedReferenceGivesTheSameRun(test::SampledOptions());
  ExpectTabulatedReferenceGivesTheSameRun(AwkwardSampledOptions());
}

}  // namespace
}  // namespace tsm
