// Identification with a known truth, the logs made by this tool's own
// simulator: the Panda of robots/panda.urdf with its links scaled (masses and
// inertias ±10–20 %, `link_scale`) and joint friction, tracking multi-sine
// references at 1 kHz under the TSM law on the unperturbed model; the run's
// CSV (q and the applied τ only, with measurement noise added) is identified
// from the unperturbed URDF and validated on a second run with other
// frequencies.
#include <gtest/gtest.h>

#include <fstream>

#include "support/temp_dir.h"
#include "tsm/common/random.h"
#include "tsm/io/trajectory_csv.h"
#include "tsm/spec/identification_spec.h"
#include "tsm/spec/problem_spec.h"
#include "tsm/study/identification_study.h"
#include "tsm/study/spec_simulation.h"

namespace tsm {
namespace {

namespace fs = std::filesystem;

constexpr int kJoints = 7;
const std::vector<double> kLinkScale = {1.15, 0.85, 1.1, 0.9, 1.2, 0.8, 1.1};
const std::vector<double> kViscous = {0.6, 0.5, 0.4, 0.5, 0.2, 0.2, 0.1};
const std::vector<double> kCoulomb = {0.8, 0.6, 0.6, 0.7, 0.3, 0.3, 0.2};
const std::vector<double> kSmoothing(kJoints, 0.02);  // [rad/s]

// A multi-sine reference about the Panda's ready pose, q(0) and q̇(0) on it.
nlohmann::json PandaRun(double base_omega) {
  nlohmann::json spec = ReadJsonFile("problems/panda_track.json");
  spec["plant"]["link_scale"] = kLinkScale;
  spec["plant"]["friction"] = {
      {"viscous", kViscous}, {"coulomb", kCoulomb}, {"coulomb_velocity", kSmoothing}};
  spec.erase("disturbance");
  spec.erase("robustness");
  const std::vector<double> offset = {0.0, -0.785, 0.0, -2.356, 0.0, 1.571, 0.785};
  nlohmann::json terms = nlohmann::json::array();
  std::vector<double> qdot0(kJoints, 0.0);
  for (int l = 1; l <= 3; ++l) {
    std::vector<double> amplitude(kJoints), omega(kJoints);
    for (int j = 0; j < kJoints; ++j) {
      amplitude[j] = 0.25 / l;
      omega[j] = base_omega * l * (1.0 + 0.13 * j);
      qdot0[j] += amplitude[j] * omega[j];  // phase 0: q̇(0) = Σ a ω
    }
    terms.push_back({{"amplitude", amplitude}, {"omega", omega}, {"phase", 0.0}});
  }
  spec["reference"] = {{"type", "sinusoids"}, {"offset", offset}, {"terms", terms}};
  spec["initial_state"] = {{"q", offset}, {"qdot", qdot0}};
  spec["simulation"]["horizon"] = 20.0;
  return spec;
}

// Measurement noise of the log: encoder-like on q, sensor-like on τ (one σ).
constexpr double kNoiseQ = 2e-5;    // [rad]
constexpr double kNoiseTau = 0.05;  // [N·m]

void WriteRunCsv(const nlohmann::json& run, const fs::path& csv, std::uint64_t seed) {
  const ProblemSpec spec = ParseProblemSpec(run, "problems/panda_track.json");
  SpecSimulation sim = SimulateSpec(spec, "", /*record=*/true);
  ASSERT_TRUE(sim.result.ok()) << sim.result.message;
  Rng rng(seed);
  for (StepRecord& r : sim.trajectory) {
    for (int j = 0; j < kJoints; ++j) {
      r.q(j) += kNoiseQ * rng.Normal();
      r.tau(j) += kNoiseTau * rng.Normal();
    }
  }
  std::ofstream(csv) << TrajectoryCsv(sim.trajectory);
}

nlohmann::json LogEntry(const fs::path& csv) {
  nlohmann::json q = nlohmann::json::array(), tau = nlohmann::json::array();
  for (int j = 1; j <= kJoints; ++j) {
    q.push_back("q_" + std::to_string(j));
    tau.push_back("tau_" + std::to_string(j));
  }
  return {{"file", csv.string()}, {"columns", {{"t", "t"}, {"q", q}, {"tau", tau}}}};
}

TEST(IdentificationFromSimulation, RecoversTheScaledPandaAndItsFriction) {
  test::TempDir dir;
  const fs::path identify = dir.path() / "identify.csv", validate = dir.path() / "validate.csv";
  WriteRunCsv(PandaRun(0.9), identify, 1);
  WriteRunCsv(PandaRun(0.6), validate, 2);
  const nlohmann::json id = {
      {"name", "panda_from_simulation"},
      {"model",
       {{"model", "urdf"},
        {"file", fs::absolute("robots/panda.urdf").string()},
        {"base_link", "panda_link0"},
        {"tip_link", "panda_hand"}}},
      {"logs", {{"identify", {LogEntry(identify)}}, {"validate", {LogEntry(validate)}}}},
      {"estimate", {{"friction", "viscous_coulomb"}, {"coulomb_velocity", kSmoothing}}}};
  const IdentificationSpec spec = ParseIdentificationSpec(id, (dir.path() / "id.json").string());
  const IdentificationStudy study = RunIdentification(spec);
  const ResidualStatistics* urdf = nullptr;
  const ResidualStatistics* identified = nullptr;
  for (const ModelResidual& r : study.residuals) {
    if (r.logs != "validate") continue;
    if (r.model == "urdf") urdf = &r.stats;
    if (r.model == "identified") identified = &r.stats;
  }
  ASSERT_TRUE(urdf && identified);
  for (int j = 0; j < kJoints; ++j) {
    SCOPED_TRACE("joint " + std::to_string(j + 1));
    std::printf("joint %d: validation RMS residual %.4f N·m (URDF as given %.4f)\n", j + 1,
                identified->rms(j), urdf->rms(j));
    EXPECT_LT(identified->rms(j), 0.2 * urdf->rms(j));
    EXPECT_NEAR(study.result.friction.viscous(j), kViscous[j], 0.25 * kViscous[j] + 0.05);
    EXPECT_NEAR(study.result.friction.coulomb(j), kCoulomb[j], 0.25 * kCoulomb[j] + 0.05);
  }
}

}  // namespace
}  // namespace tsm
