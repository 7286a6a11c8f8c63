#include "tsm/study/spec_simulation.h"

#include <gtest/gtest.h>

namespace tsm {
namespace {

TEST(SpecSimulationTest, SBandDefaultsToDeltaOfEq33) {
  const ProblemSpec spec = LoadProblemSpec("problems/yu2005_fig4.json");
  const Vec band = SBand(spec);
  EXPECT_NEAR(band(0), 0.00032, 1e-15);  // Δ2 of eq. (35) = 0.2^5
  EXPECT_NEAR(band(1), 0.00032, 1e-15);
}

TEST(SpecSimulationTest, SBandFallsBackWithoutDisturbance) {
  // Fig. 1 has no continuous-law gains and no disturbance: the numerical floor.
  const ProblemSpec spec = LoadProblemSpec("problems/yu2005_fig1.json");
  EXPECT_DOUBLE_EQ(SBand(spec)(0), 1e-6);
}

TEST(SpecSimulationTest, RecordsTrajectoryAtRecordInterval) {
  ProblemSpec spec = LoadProblemSpec("problems/yu2005_fig4.json");
  SimulationOptions short_run = spec.simulation;
  short_run.horizon = 0.1;
  const SpecSimulation sim = SimulateSpec(spec, "", true, &short_run);
  // record_interval defaults to 1 ms: rows at 0, 1, ..., 100 ms.
  EXPECT_EQ(sim.trajectory.size(), 101u);
}

TEST(SpecSimulationTest, LawOverrideRunsOtherLaw) {
  ProblemSpec spec = LoadProblemSpec("problems/yu2005_fig2.json");
  SimulationOptions short_run = spec.simulation;
  short_run.horizon = 0.2;
  const SpecSimulation sim = SimulateSpec(spec, "discontinuous_tsm", false, &short_run);
  EXPECT_EQ(sim.law, "discontinuous_tsm");
  EXPECT_TRUE(sim.result.ok());
}

}  // namespace
}  // namespace tsm
