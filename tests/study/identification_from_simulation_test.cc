// Identification with a known truth, the logs made by this tool's own
// simulator: the PUMA 560 and the Panda of robots/ with their links scaled
// (masses and inertias ±10–20 %, `link_scale`) and joint friction, tracking
// an excitation designed by the excitation search (a Fourier series within
// the joint, velocity and acceleration limits) at 1 kHz under the TSM law on
// the unperturbed model; the run's CSV (q and the applied τ only, with
// measurement noise added) is identified from the unperturbed URDF and
// validated on a second run along a multi-sine.
#include <gtest/gtest.h>

#include <cmath>
#include <fstream>
#include <iomanip>

#include "support/temp_dir.h"
#include "tsm/common/random.h"
#include "tsm/identify/excitation.h"
#include "tsm/io/trajectory_csv.h"
#include "tsm/model/frictional_manipulator.h"
#include "tsm/model/urdf_manipulator.h"
#include "tsm/report/excitation_report.h"
#include "tsm/spec/excitation_spec.h"
#include "tsm/spec/identification_spec.h"
#include "tsm/spec/problem_spec.h"
#include "tsm/study/identification_study.h"
#include "tsm/study/spec_simulation.h"

namespace tsm {
namespace {

namespace fs = std::filesystem;

// Measurement noise of the logs: encoder-like on q, sensor-like on τ (one σ).
constexpr double kNoiseQ = 2e-5;    // [rad]
constexpr double kNoiseTau = 0.05;  // [N·m]

struct Arm {
  std::string problem, urdf, base_link, tip_link;
  std::vector<double> link_scale, viscous, coulomb, velocity_limit, acceleration_limit, offset;
};

Arm Panda() {
  return {"problems/panda_track.json",
          "robots/panda.urdf",
          "panda_link0",
          "panda_hand",
          {1.15, 0.85, 1.1, 0.9, 1.2, 0.8, 1.1},
          {0.6, 0.5, 0.4, 0.5, 0.2, 0.2, 0.1},
          {0.8, 0.6, 0.6, 0.7, 0.3, 0.3, 0.2},
          {2.175, 2.175, 2.175, 2.175, 2.61, 2.61, 2.61},
          {7.5, 3.75, 5.0, 6.25, 7.5, 10.0, 10.0},
          {0.0, -0.785, 0.0, -2.356, 0.0, 1.571, 0.785}};
}

Arm Puma() {
  return {"problems/puma560_track.json",
          "robots/puma560.urdf",
          "base_link",
          "tool",
          {1.1, 0.9, 1.15, 0.85, 1.2, 0.8},
          {1.5, 2.0, 1.0, 0.3, 0.2, 0.2},
          {2.0, 3.0, 1.5, 0.4, 0.3, 0.3},
          {2.0, 2.0, 2.0, 3.0, 3.0, 3.0},
          {5.0, 5.0, 5.0, 10.0, 10.0, 10.0},
          {0.0, 0.5, -1.0, 0.0, 0.3, 0.0}};  // inside the URDF's limits with the multi-sine
}

nlohmann::json Model(const Arm& arm) {
  return {{"model", "urdf"},
          {"file", fs::absolute(arm.urdf).string()},
          {"base_link", arm.base_link},
          {"tip_link", arm.tip_link}};
}

// The designed excitation as a problem-spec reference, and its state at t = 0.
std::pair<nlohmann::json, nlohmann::json> Excitation(const Arm& arm) {
  const nlohmann::json exc = {{"name", "excite"},
                              {"model", Model(arm)},
                              {"harmonics", 4},
                              {"velocity_limit", arm.velocity_limit},
                              {"acceleration_limit", arm.acceleration_limit},
                              {"evaluations", 150}};
  const ExcitationSpec spec = ParseExcitationSpec(exc, "excite.json");
  const ExcitationResult r =
      DesignExcitation(spec.urdf->rigid_body_chain(), spec.limits, spec.options);
  return {ExcitationReference(r.trajectory), ExcitationJson(spec, r).at("initial_state")};
}

// A multi-sine about `offset`, q(0) and q̇(0) on it.
std::pair<nlohmann::json, nlohmann::json> MultiSine(const Arm& arm) {
  const size_t n = arm.offset.size();
  nlohmann::json terms = nlohmann::json::array();
  std::vector<double> qdot0(n, 0.0);
  for (int l = 1; l <= 3; ++l) {
    std::vector<double> amplitude(n), omega(n);
    for (size_t j = 0; j < n; ++j) {
      amplitude[j] = 0.25 / l;
      omega[j] = 0.6 * l * (1.0 + 0.13 * j);
      qdot0[j] += amplitude[j] * omega[j];  // phase 0: q̇(0) = Σ a ω
    }
    terms.push_back({{"amplitude", amplitude}, {"omega", omega}, {"phase", 0.0}});
  }
  return {{{"type", "sinusoids"}, {"offset", arm.offset}, {"terms", terms}},
          {{"q", arm.offset}, {"qdot", qdot0}}};
}

// The perturbed arm as a plant (its links scaled, with friction).
struct Truth {
  RigidBodyChain chain;
  Friction friction;
};

// Simulates the perturbed arm along `motion` and writes its noisy log; the
// plant's dynamics to `truth` when given.
void WriteLog(const Arm& arm, const std::pair<nlohmann::json, nlohmann::json>& motion,
              const fs::path& csv, std::uint64_t seed, Truth* truth = nullptr) {
  nlohmann::json run = ReadJsonFile(arm.problem);
  run["plant"]["link_scale"] = arm.link_scale;
  run["plant"]["friction"] = {
      {"viscous", arm.viscous}, {"coulomb", arm.coulomb}, {"coulomb_velocity", 0.02}};
  run.erase("disturbance");
  run.erase("robustness");
  run["controller"]["rho"] = 0.6;  // ρ = 0.3 chatters at 1 kHz, which no identification fits
  run["reference"] = motion.first;
  run["initial_state"] = motion.second;
  run["simulation"]["horizon"] = 10.0;  // one period of the excitation (0.1 Hz)
  const ProblemSpec spec = ParseProblemSpec(run, arm.problem);
  if (truth) {
    const auto& plant = dynamic_cast<const FrictionalManipulator&>(*spec.plant);
    truth->chain = dynamic_cast<const UrdfManipulator&>(plant.rigid()).rigid_body_chain();
    truth->friction = plant.friction();
  }
  SpecSimulation sim = SimulateSpec(spec, "", /*record=*/true);
  ASSERT_TRUE(sim.result.ok()) << sim.result.message;
  Rng rng(seed);
  for (StepRecord& r : sim.trajectory) {
    for (int j = 0; j < spec.dof; ++j) {
      r.q(j) += kNoiseQ * rng.Normal();
      r.tau(j) += kNoiseTau * rng.Normal();
    }
  }
  std::ofstream(csv) << TrajectoryCsv(sim.trajectory);
}

nlohmann::json LogEntry(const fs::path& csv, size_t n) {
  nlohmann::json q = nlohmann::json::array(), tau = nlohmann::json::array();
  for (size_t j = 1; j <= n; ++j) {
    q.push_back("q_" + std::to_string(j));
    tau.push_back("tau_" + std::to_string(j));
  }
  // The simulator logs the sampled law's command, held until the next sample.
  return {{"file", csv.string()},
          {"columns", {{"t", "t"}, {"q", q}, {"tau", tau}}},
          {"tau_held", true}};
}

void CheckRecovers(const Arm& arm) {
  test::TempDir dir;
  const fs::path identify = dir.path() / "identify.csv", validate = dir.path() / "validate.csv";
  Truth truth;
  WriteLog(arm, Excitation(arm), identify, 1);
  WriteLog(arm, MultiSine(arm), validate, 2, &truth);
  const size_t n = arm.offset.size();
  const nlohmann::json id = {
      {"name", "from_simulation"},
      {"model", Model(arm)},
      {"logs", {{"identify", {LogEntry(identify, n)}}, {"validate", {LogEntry(validate, n)}}}},
      {"estimate",
       {{"rotor_inertia", true}, {"friction", "viscous_coulomb"}, {"coulomb_velocity", 0.02}}}};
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
  // The noise level: the residual of the true plant on the same validation log,
  // whose filtered q and τ carry the measurement noise (q's, differentiated
  // twice, through the PUMA's large inertia of joints 1 and 2: 0.10 and 0.13 N·m).
  const ResidualStatistics floor =
      TorqueResidual(truth.chain, truth.friction, study.validate.front().samples);
  std::printf("%s: condition number %.1f\n", arm.urdf.c_str(), study.result.condition_number);
  for (size_t j = 0; j < n; ++j) {
    SCOPED_TRACE("joint " + std::to_string(j + 1));
    std::printf(
        "joint %zu: validation RMS residual %.4f N·m (the true plant %.4f, URDF as given %.4f)\n",
        j + 1, identified->rms(j), floor.rms(j), urdf->rms(j));
    // At the noise level and far below the URDF's.
    EXPECT_LT(identified->rms(j), 1.1 * floor.rms(j) + 0.2 * kNoiseTau);
    EXPECT_LT(identified->rms(j), 0.1 * urdf->rms(j));
    EXPECT_NEAR(study.result.friction.viscous(j), arm.viscous[j], 0.15 * arm.viscous[j] + 0.05);
    EXPECT_NEAR(study.result.friction.coulomb(j), arm.coulomb[j], 0.15 * arm.coulomb[j] + 0.05);
  }
}

// A unit inertia driven by a command held over each sample, as a digital
// controller holds it: τ_k = (q̇(t_(k+1)) − q̇(t_k)) / T, the mean q̈ over the
// sample, for q = sin(ω t) at 1 kHz. Read as held, the prepared τ is q̈ at the
// samples to the differences' O(T²); read as instantaneous it is q̈ half a
// sample late, off by about (T/2) |d³q/dt³| = 0.5e-3 ω³.
TEST(IdentificationFromSimulation, AHeldTorqueIsTakenOverTheSamplesItActsBetween) {
  constexpr double kT = 1e-3, kOmega = 2.0 * M_PI;  // [s], [rad/s]
  test::TempDir dir;
  const fs::path csv = dir.path() / "held.csv";
  {
    std::ofstream out(csv);
    out << std::setprecision(17) << "t,q_1,tau_1\n";
    for (int k = 0; k <= 3000; ++k) {
      const double t = k * kT;
      const double mean_qddot = kOmega * (std::cos(kOmega * (t + kT)) - std::cos(kOmega * t)) / kT;
      out << t << ',' << std::sin(kOmega * t) << ',' << mean_qddot << '\n';
    }
  }
  const auto worst = [&](bool held) {
    LogSpec log;
    log.file = csv.string();
    log.format.columns.t.name = "t";
    log.format.columns.q = {LogColumn{"q_1"}};
    log.format.columns.tau = {LogColumn{"tau_1"}};
    log.format.tau_held = held;
    const PreparedLog p = PrepareLog(log, 1, FilterSpec{});
    // Away from the ends, where the filter's edge transients differ for q and τ.
    const long m = p.samples.size();
    return (p.samples.tau - p.samples.qddot).middleRows(200, m - 400).cwiseAbs().maxCoeff();
  };
  const double shift = 0.5 * kT * std::pow(kOmega, 3);
  EXPECT_NEAR(worst(false), shift, 0.05 * shift);
  EXPECT_LT(worst(true), 0.02 * shift);
}

TEST(IdentificationFromSimulation, RecoversTheScaledPandaAndItsFriction) { CheckRecovers(Panda()); }

TEST(IdentificationFromSimulation, RecoversTheScaledPuma560AndItsFriction) {
  CheckRecovers(Puma());
}

}  // namespace
}  // namespace tsm
