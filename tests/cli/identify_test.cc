// `tsm-tune identify` end to end: logs of a perturbed PUMA 560 (masses
// ±20 %, centres of mass moved, viscous and Coulomb friction) along Fourier-
// series motions, written as CSV with q and τ only (q̇ and q̈ are the tool's
// job), torque noise 0.05 N·m; identified from robots/puma560.urdf, validated
// on a second motion. And bad input: each ends with exit 2 and a message that
// names the file and what was expected.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <fstream>

#include "cli_test_util.h"
#include "tsm/common/random.h"
#include "tsm/identify/inertial_parameters.h"
#include "tsm/identify/parameter_map.h"
#include "tsm/model/friction.h"
#include "tsm/model/rigid_body_dynamics.h"
#include "tsm/model/urdf_manipulator.h"

namespace tsm::cli_test {
namespace {

constexpr const char* kUrdf = "robots/puma560.urdf";
constexpr double kNoise = 0.05;  // [N·m]
constexpr double kRate = 500.0;  // [Hz]

std::unique_ptr<UrdfManipulator> Puma() {
  UrdfOptions o;
  o.base_link = "base_link";
  o.tip_link = "tool";
  return UrdfManipulator::FromFile(kUrdf, o);
}

// Writes t, q1..q6, tau1..tau6 of `truth` along a random Fourier-series motion.
void WriteLog(const fs::path& path, const RigidBodyChain& truth, const Friction& friction,
              double duration, Rng& rng) {
  const int n = truth.n, harmonics = 4;
  const double omega = 2.0 * M_PI * 0.1;
  std::vector<double> a(n * harmonics), b(n * harmonics);
  for (double& v : a) v = rng.Uniform(-0.4, 0.4);
  for (double& v : b) v = rng.Uniform(-0.4, 0.4);
  std::ofstream out(path);
  out << "t";
  for (int j = 1; j <= n; ++j) out << ",q" << j;
  for (int j = 1; j <= n; ++j) out << ",tau" << j;
  out << "\n";
  out.precision(12);
  RigidBodyWorkspace<double> ws;
  Vec tau;
  for (long k = 0; k < std::lround(duration * kRate); ++k) {
    const double t = k / kRate;
    Vec q = Vec::Zero(n), qd = Vec::Zero(n), qdd = Vec::Zero(n);
    for (int j = 0; j < n; ++j) {
      for (int l = 0; l < harmonics; ++l) {
        const double w = (l + 1) * omega, s = std::sin(w * t), c = std::cos(w * t);
        const double aa = a[j * harmonics + l] / (l + 1), bb = b[j * harmonics + l] / (l + 1);
        q(j) += aa * s + bb * c;
        qd(j) += w * (aa * c - bb * s);
        qdd(j) -= w * w * (aa * s + bb * c);
      }
    }
    Rnea(truth, q, qd, qdd, ws, tau);
    tau += friction.Torque(qd);
    out << t;
    for (int j = 0; j < n; ++j) out << "," << q(j);
    for (int j = 0; j < n; ++j) out << "," << tau(j) + kNoise * rng.Normal();
    out << "\n";
  }
}

nlohmann::json LogEntry(const fs::path& file, int n) {
  nlohmann::json q = nlohmann::json::array(), tau = nlohmann::json::array();
  for (int j = 1; j <= n; ++j) {
    q.push_back("q" + std::to_string(j));
    tau.push_back("tau" + std::to_string(j));
  }
  return {{"file", file.string()}, {"columns", {{"t", "t"}, {"q", q}, {"tau", tau}}}};
}

nlohmann::json IdSpec(const fs::path& identify, const fs::path& validate) {
  return {{"name", "puma_identify"},
          {"model",
           {{"model", "urdf"},
            {"file", fs::absolute(kUrdf).string()},
            {"base_link", "base_link"},
            {"tip_link", "tool"}}},
          {"logs", {{"identify", {LogEntry(identify, 6)}}, {"validate", {LogEntry(validate, 6)}}}},
          {"estimate", {{"friction", "viscous_coulomb"}}}};
}

struct Logs {
  TempDir dir;
  fs::path identify, validate;
  RigidBodyChain truth;
  Friction friction;
};

const Logs& PumaLogs() {
  static Logs* logs = [] {
    auto* l = new Logs;
    Rng rng(21);
    l->truth = Puma()->rigid_body_chain();
    for (int i = 0; i < l->truth.n; ++i) {
      l->truth.mass[i] = std::max(l->truth.mass[i], 0.3) * rng.Uniform(0.8, 1.2);
      l->truth.com[i] += Eigen::Vector3d(rng.Uniform(-0.02, 0.02), rng.Uniform(-0.02, 0.02),
                                         rng.Uniform(-0.02, 0.02));
    }
    l->friction = Friction::None(l->truth.n);
    for (int j = 0; j < l->truth.n; ++j) {
      l->friction.viscous(j) = rng.Uniform(0.5, 3.0);
      l->friction.coulomb(j) = rng.Uniform(0.5, 2.0);
    }
    l->identify = l->dir.path() / "identify.csv";
    l->validate = l->dir.path() / "validate.csv";
    WriteLog(l->identify, l->truth, l->friction, 40.0, rng);
    WriteLog(l->validate, l->truth, l->friction, 20.0, rng);
    return l;
  }();
  return *logs;
}

TEST(IdentifyCommandTest, RecoversThePerturbedPumaAndWritesItsFiles) {
  const Logs& logs = PumaLogs();
  TempDir out;
  const std::string spec = WriteSpec(out, IdSpec(logs.identify, logs.validate));
  const fs::path dir = out.path() / "result";
  const RunResult r = RunTsmTune({"identify", spec, "-o", dir.string()});
  ASSERT_EQ(r.exit_code, 0) << r;
  EXPECT_TRUE(Contains(r.out, "base parameters:"));

  const nlohmann::json id = nlohmann::json::parse(ReadFile(dir / "identification.json"));
  for (const auto& m : id.at("residuals")) {
    if (m.at("logs") != "validate") continue;
    for (int j = 0; j < 6; ++j) {
      const double rms = m.at("torque_residual").at("rms").at(j);
      if (m.at("model") == "identified") {
        // Within the noise level: the filter takes most of the noise out of τ, and what is
        // left is mostly the Coulomb step at velocity reversals, which the filter smooths
        // in τ but not in sgn(q̇) of the model.
        EXPECT_LT(rms, 2.0 * kNoise) << "joint " << j + 1;
      } else if (m.at("model") == "urdf") {
        EXPECT_GT(rms, 0.3) << "the URDF as given fits too well: the test would prove nothing";
      }
    }
  }
  for (int j = 0; j < 6; ++j) {
    EXPECT_NEAR(id.at("friction").at("viscous").at(j).get<double>(), logs.friction.viscous(j),
                0.15 * logs.friction.viscous(j));
    EXPECT_NEAR(id.at("friction").at("coulomb").at(j).get<double>(), logs.friction.coulomb(j),
                0.15 * logs.friction.coulomb(j));
  }

  // identified.urdf holds the identified inertials: reloaded, its bodies are the estimate's.
  UrdfOptions o;
  o.base_link = "base_link";
  o.tip_link = "tool";
  const auto identified = UrdfManipulator::FromFile((dir / "identified.urdf").string(), o);
  for (const auto& p : id.at("parameters")) {
    const std::string name = p.at("name");
    if (name.size() < 8 || name.substr(name.size() - 2) != " m" || name.rfind("body ", 0) != 0) {
      continue;
    }
    const int body = std::stoi(name.substr(5)) - 1;
    EXPECT_NEAR(identified->rigid_body_chain().mass[body], p.at("estimate").get<double>(),
                1e-8 * (1.0 + p.at("estimate").get<double>()))
        << name;
  }
  // Outside the inertials the file is the input's.
  const std::string input = ReadFile(kUrdf), written = ReadFile(dir / "identified.urdf");
  EXPECT_EQ(written.substr(0, input.find("<link")), input.substr(0, input.find("<link")));

  const nlohmann::json fragment = nlohmann::json::parse(ReadFile(dir / "disturbance.json"));
  EXPECT_EQ(fragment.at("nominal").at("file"), "identified.urdf");
  EXPECT_EQ(fragment.at("disturbance").at("level"), "torque");
  for (int j = 0; j < 6; ++j)
    EXPECT_GT(fragment.at("disturbance").at("bound").at(j).get<double>(), 0.0);
  const std::string report = ReadFile(dir / "report.html");
  EXPECT_TRUE(Contains(report, "Torque residual")) << "report.html missing or empty";
  EXPECT_TRUE(LacksTemporaryFiles(out));
}

// Identifies the spec `estimate` from a 30 s identification log and a 15 s
// validation log of `truth` (no friction); returns identification.json and
// the chain of identified.urdf reloaded.
std::pair<nlohmann::json, RigidBodyChain> IdentifyFrom(const RigidBodyChain& truth,
                                                       const nlohmann::json& estimate) {
  TempDir dir;
  Rng rng(33);
  const Friction none = Friction::None(truth.n);
  const fs::path identify = dir.path() / "identify.csv", validate = dir.path() / "validate.csv";
  WriteLog(identify, truth, none, 30.0, rng);
  WriteLog(validate, truth, none, 15.0, rng);
  nlohmann::json spec = IdSpec(identify, validate);
  spec["estimate"] = estimate;
  const fs::path out = dir.path() / "result";
  const RunResult r = RunTsmTune({"identify", WriteSpec(dir, spec), "-o", out.string()});
  EXPECT_EQ(r.exit_code, 0) << r;
  UrdfOptions o;
  o.base_link = "base_link";
  o.tip_link = "tool";
  const auto reloaded = UrdfManipulator::FromFile((out / "identified.urdf").string(), o);
  return {nlohmann::json::parse(ReadFile(out / "identification.json")),
          reloaded->rigid_body_chain()};
}

// `key` of the parameter `name` in identification.json.
double ParameterField(const nlohmann::json& id, const std::string& name, const std::string& key) {
  for (const auto& p : id.at("parameters")) {
    if (p.at("name") == name) return p.at(key).get<double>();
  }
  ADD_FAILURE() << "identification.json has no parameter \"" << name << "\"";
  return 0.0;
}

double Estimate(const nlohmann::json& id, const std::string& name) {
  return ParameterField(id, name, "estimate");
}

// "parameters": "link_scale": one factor per body from a PUMA whose links are
// scaled (mass and inertia about the centre of mass, as a problem spec's
// link_scale), written into identified.urdf as those scaled links. These slow
// motions (0.1 Hz harmonics) excite mostly gravity, so only the heavy bodies 2
// and 3 (their m·c) are recovered closely; the validation residual is at the
// noise level with every body. The true scales lie within a few std_dev of the
// estimates: std_dev counts the filter's correlated samples and what the prior
// (scales 1) moved the estimates. The default prior moves none of them: the
// data see every scale (a prior scaled with the data's energy pulled body 2
// to 0.882, 29 of its data's σ).
TEST(IdentifyCommandTest, LinkScalesAreRecoveredAndWrittenAsScaledLinks) {
  const RigidBodyChain prior = Puma()->rigid_body_chain();
  RigidBodyChain truth = prior;
  const double scales[] = {1.0, 0.85, 1.1, 0.9, 1.15, 0.8};
  for (int i = 0; i < truth.n; ++i) {
    truth.mass[i] *= scales[i];
    truth.inertia_com[i] *= scales[i];
  }
  const auto [id, identified] =
      IdentifyFrom(truth, {{"parameters", "link_scale"}, {"friction", "none"}});
  for (int i = 0; i < truth.n; ++i) {
    const std::string name = "body " + std::to_string(i + 1) + " scale";
    const double k = Estimate(id, name);
    if (i == 1 || i == 2) {
      EXPECT_NEAR(k, scales[i], 0.005) << name;
    }
    EXPECT_LT(ParameterField(id, name, "prior_share"), 0.01) << name;
    const double sigma = ParameterField(id, name, "std_dev");
    std::fprintf(stderr, "%s: true %.4f, estimate %.4f ± %.4f (z %.2f), prior share %.3f\n",
                 name.c_str(), scales[i], k, sigma, std::fabs(k - scales[i]) / sigma,
                 ParameterField(id, name, "prior_share"));
    EXPECT_LT(std::fabs(k - scales[i]), 4.0 * sigma) << name;
    // identified.urdf: the URDF's link scaled by the estimate, its centre of mass
    // kept (body 1 is a rotational inertia without mass: scaled too).
    EXPECT_NEAR(identified.mass[i], k * prior.mass[i], 1e-9 * (1.0 + prior.mass[i])) << name;
    EXPECT_NEAR((identified.com[i] - prior.com[i]).norm(), 0.0, 1e-9) << name;
    EXPECT_NEAR((identified.inertia_com[i] - k * prior.inertia_com[i]).norm(), 0.0,
                1e-9 * (1.0 + prior.inertia_com[i].norm()))
        << name;
  }
  for (const auto& m : id.at("residuals")) {
    if (m.at("logs") != "validate" || m.at("model") != "identified") continue;
    for (int j = 0; j < truth.n; ++j) {
      EXPECT_LT(m.at("torque_residual").at("rms").at(j).get<double>(), 0.5 * kNoise)
          << "joint " << j + 1;  // the filter takes most of the noise out of τ
    }
  }
}

// "parameters": "payload": a 2 kg body fixed to the tip link, in the tip link's
// frame (the URDF's tool frame, folded into the last body), recovered and
// written into the last body of identified.urdf.
TEST(IdentifyCommandTest, APayloadIsRecoveredAndWrittenIntoTheLastBody) {
  const auto puma = Puma();
  const RigidBodyChain prior = puma->rigid_body_chain();
  RigidBodyChain payload_body = prior;
  payload_body.mass[0] = 2.0;
  payload_body.com[0] = Eigen::Vector3d(0.03, -0.02, 0.06);
  payload_body.inertia_com[0] = Eigen::Vector3d(0.004, 0.005, 0.003).asDiagonal();
  const BodyParameters payload = BodyParametersOf(payload_body, 0);
  RigidBodyChain truth = prior;
  const int last = prior.n - 1;
  const auto& tip = puma->urdf_chain();
  SetBodyParameters(truth, last,
                    BodyParametersOf(prior, last) +
                        TransformBodyParameters(payload, tip.tip_rotation, tip.tip_translation));
  const auto [id, identified] =
      IdentifyFrom(truth, {{"parameters", "payload"}, {"friction", "none"}});
  EXPECT_NEAR(Estimate(id, "payload m"), 2.0, 0.05);
  EXPECT_NEAR(Estimate(id, "payload mcx"), payload(1), 0.01);
  EXPECT_NEAR(Estimate(id, "payload mcy"), payload(2), 0.01);
  EXPECT_NEAR(Estimate(id, "payload mcz"), payload(3), 0.01);
  // Every parameter of the payload within a few std_dev of the truth.
  const char* names[] = {"m", "mcx", "mcy", "mcz", "Ixx", "Ixy", "Ixz", "Iyy", "Iyz", "Izz"};
  for (int k = 0; k < kBodyParameters; ++k) {
    const std::string name = std::string("payload ") + names[k];
    EXPECT_LT(std::fabs(Estimate(id, name) - payload(k)), 4.0 * ParameterField(id, name, "std_dev"))
        << name;
  }
  // The last body of identified.urdf carries the arm's link and the payload.
  EXPECT_NEAR(identified.mass[last], prior.mass[last] + Estimate(id, "payload m"), 1e-8);
  for (int i = 0; i < last; ++i) EXPECT_NEAR(identified.mass[i], prior.mass[i], 1e-12);
}

// Runs identify on a spec whose first identification log is `csv`; expects
// exit 2, each of `needles` in the message, and nothing in the output folder.
void ExpectBadLog(const std::string& csv, const nlohmann::json& patch,
                  const std::vector<std::string>& needles) {
  TempDir dir;
  const fs::path log = dir.path() / "log.csv";
  WriteFile(log, csv);
  nlohmann::json spec = IdSpec(log, log);
  spec["logs"]["validate"] = nlohmann::json::array();
  if (patch.is_object()) spec.merge_patch(patch);
  const fs::path out = dir.path() / "out";
  const RunResult r = RunTsmTune({"identify", WriteSpec(dir, spec), "-o", out.string()});
  EXPECT_EQ(r.exit_code, 2) << r;
  for (const std::string& n : needles) EXPECT_TRUE(Contains(r.err, n)) << r;
  EXPECT_FALSE(fs::exists(out / "identification.json"));
  EXPECT_FALSE(fs::exists(out / "identified.urdf"));
}

std::string Header() { return "t,q1,q2,q3,q4,q5,q6,tau1,tau2,tau3,tau4,tau5,tau6\n"; }
std::string Row(double t, double v) {
  std::string s = std::to_string(t);
  for (int j = 0; j < 12; ++j) s += "," + std::to_string(v + 0.01 * j * t);
  return s + "\n";
}
std::string Rows(int m) {
  std::string s = Header();
  for (int k = 0; k < m; ++k) s += Row(0.002 * k, std::sin(0.01 * k));
  return s;
}

TEST(IdentifyCommandTest, ALogThatMovesOneJointNamesWhatItCannotIdentify) {
  // Only joint 1 moves: most parameters are not excited. Not an error: the
  // command names them, keeps them at the prior, and writes no NaN.
  TempDir dir;
  std::string csv = Header();
  for (int k = 0; k < 2000; ++k) {
    const double t = 0.002 * k;
    csv += std::to_string(t) + "," + std::to_string(0.5 * std::sin(t));
    for (int j = 1; j < 6; ++j) csv += ",0";
    csv += "," + std::to_string(0.35 * -0.5 * std::sin(t) + 0.3 * std::cos(t));
    for (int j = 1; j < 6; ++j) csv += "," + std::to_string(j);
    csv += "\n";
  }
  WriteFile(dir.path() / "log.csv", csv);
  nlohmann::json spec = IdSpec(dir.path() / "log.csv", dir.path() / "log.csv");
  spec["logs"]["validate"] = nlohmann::json::array();
  const fs::path out = dir.path() / "out";
  const RunResult r = RunTsmTune({"identify", WriteSpec(dir, spec), "-o", out.string()});
  ASSERT_EQ(r.exit_code, 0) << r;
  EXPECT_TRUE(Contains(r.out, "not identifiable from these logs")) << r;
  EXPECT_TRUE(Contains(r.out, "body 3 m")) << r;
  for (const char* f : {"identification.json", "disturbance.json", "identified.urdf"}) {
    const std::string text = ReadFile(out / f);
    EXPECT_FALSE(Contains(text, "nan") || Contains(text, "NaN") || Contains(text, "inf")) << f;
  }
}

TEST(IdentifyCommandTest, BadLogsAreNamedWithTheirRowAndColumn) {
  ExpectBadLog("t,q1,q2,q3,q4,q5,tau1,tau2,tau3,tau4,tau5,tau6\n0,0,0,0,0,0,0,0,0,0,0,0\n", {},
               {"log.csv", "q6"});
  std::string nan = Rows(50);
  nan.replace(nan.find("\n", Header().size() + 10) + 1, 1, "nan");
  ExpectBadLog(nan, {}, {"log.csv", "line"});
  ExpectBadLog(Header() + Row(0.0, 0.1) + Row(0.002, 0.1) + Row(0.001, 0.1) + Row(0.003, 0.1), {},
               {"log.csv", "increas"});
  ExpectBadLog(Rows(8), {}, {"log.csv", "8 rows", "at least"});  // shorter than the filter's edges
  ExpectBadLog(Rows(60), {}, {"samples", "cannot determine", "parameters"});
  ExpectBadLog(Rows(200), {{"filter", {{"cutoff_hz", 400.0}}}}, {"cutoff_hz", "Nyquist"});
  ExpectBadLog(Rows(200), {{"estimate", {{"friction", "stribeck"}}}}, {"/estimate/friction"});
  ExpectBadLog(Rows(200),
               {{"logs",
                 {{"identify",
                   {{{"file", "log.csv"},
                     {"columns",
                      {{"t", "t"}, {"q", {"q1", "q2", "q3", "q4", "q5"}}, {"tau", {"tau1"}}}}}}}}}},
               {"/logs/identify/0/columns/q", "expected 6 columns"});
  ExpectBadLog(Rows(200), {{"estimate", {{"parameters", "links"}}}},
               {"/estimate/parameters", "link_scale"});
  ExpectBadLog(Rows(200), {{"logs", {{"identify", {{{"file", "missing.csv"}}}}}}}, {"columns"});
}

}  // namespace
}  // namespace tsm::cli_test
