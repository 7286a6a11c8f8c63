// Tests for the problem-spec loader (tsm/spec/problem_spec.h): the paper's
// Fig. 4 spec, defaults in `resolved`, scalar broadcast, the nominal model,
// the choice of law, and the rejection of bad specs with file + JSON path.
#include "tsm/spec/problem_spec.h"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>

#include "spec_test_util.h"
#include "support/temp_dir.h"
#include "tsm/control/reaching_laws/boundary_layer.h"
#include "tsm/control/reaching_laws/continuous.h"
#include "tsm/control/reaching_laws/discontinuous.h"
#include "tsm/control/reaching_laws/double_power.h"
#include "tsm/model/hong2002_two_link.h"
#include "tsm/model/planar_2r.h"

namespace tsm {
namespace {

using spec_test::Fig4;
using spec_test::Minimal;
using spec_test::RejectsAt;
using spec_test::V2;
using spec_test::Values;

TEST(ProblemSpec, LoadsThePaperFig4Spec) {
  const ProblemSpec spec = LoadProblemSpec(spec_test::kFig4Path);
  EXPECT_EQ(spec.file, spec_test::kFig4Path);
  EXPECT_EQ(spec.name, "yu2005_fig4");
  EXPECT_EQ(spec.dof, 2);
  ASSERT_NE(dynamic_cast<const Hong2002TwoLink*>(spec.plant.get()), nullptr);
  const auto& p = dynamic_cast<const Hong2002TwoLink&>(*spec.plant).parameters();
  EXPECT_DOUBLE_EQ(p.m1, 18.8);
  EXPECT_DOUBLE_EQ(p.m2, 13.2);
  EXPECT_DOUBLE_EQ(p.g, 9.8);
  EXPECT_EQ(spec.nominal, spec.plant);  // no "nominal": the controller knows the plant
  EXPECT_FALSE(spec.torque_limit.active());
  EXPECT_EQ(spec.q0, V2(3.0, 3.0));
  EXPECT_EQ(spec.qdot0, V2(0.0, 0.0));
  EXPECT_EQ(spec.controller.law, "continuous_tsm");
  EXPECT_EQ(spec.controller.beta, V2(0.5, 0.5));
  EXPECT_EQ(spec.controller.gamma, V2(1.48, 1.48));
  const ControllerSpec& c = spec.controller;
  ASSERT_TRUE(c.Find("k1") && c.Find("k2") && c.Find("rho"));
  EXPECT_EQ(*c.Find("k1"), V2(16, 16));
  EXPECT_EQ(*c.Find("k2"), V2(16, 16));
  EXPECT_EQ(*c.Find("rho"), V2(0.2, 0.2));
  EXPECT_FALSE(c.Find("k"));
  EXPECT_FALSE(c.Find("epsilon"));
  EXPECT_EQ(spec.eta1, V2(1, 1));
  EXPECT_EQ(spec.eta2, V2(1, 1));
  EXPECT_EQ(spec.eta3, V2(0.1, 0.1));
  EXPECT_EQ(spec.q_error, V2(0.001, 0.001));
  EXPECT_EQ(spec.qdot_error, V2(0.01, 0.01));
  EXPECT_FALSE(spec.s_band);
  EXPECT_EQ(spec.disturbance.disturbance.level, DisturbanceLevel::kAcceleration);
  EXPECT_EQ(spec.disturbance.bound, V2(3.0, 3.0));
  EXPECT_EQ(spec.disturbance.model_error_bound, V2(0.0, 0.0));
  ASSERT_EQ(spec.disturbance.disturbance.signals.size(), 1u);
  EXPECT_DOUBLE_EQ(spec.simulation.horizon, 6.0);
  EXPECT_EQ(spec.simulation.implementation, Implementation::kContinuous);
  // q_d = [0.6 sin 1.5t, sin 2t] (the paper's Section 5).
  const ReferenceSample r = spec.reference->Evaluate(0.7);
  EXPECT_NEAR(r.q(0), 0.6 * std::sin(1.5 * 0.7), 1e-15);
  EXPECT_NEAR(r.q(1), std::sin(2.0 * 0.7), 1e-15);
  // The disturbance 3 sin t on both joints.
  const Vec d = spec.disturbance.disturbance.Evaluate(0.4, 2);
  EXPECT_NEAR(d(0), 3.0 * std::sin(0.4), 1e-15);
  EXPECT_NEAR(d(1), 3.0 * std::sin(0.4), 1e-15);
}

TEST(ProblemSpec, ResolvedFillsInEveryDefault) {
  const ProblemSpec spec = ParseProblemSpec(Minimal(), "minimal.json");
  const nlohmann::json& r = spec.resolved;
  EXPECT_EQ(r["name"], "minimal");
  EXPECT_FALSE(r.contains("description"));
  // Plant parameters default to the paper's values; the nominal model to the plant.
  EXPECT_EQ(r["plant"], nlohmann::json::parse(
                            R"({"model": "hong2002_two_link", "m1": 18.8, "m2": 13.2, "g": 9.8})"));
  EXPECT_EQ(r["nominal"], r["plant"]);
  EXPECT_EQ(spec.nominal, spec.plant);
  EXPECT_EQ(Values(r["initial_state"]["q"]), (std::vector<double>{0.0, 0.0}));
  EXPECT_EQ(Values(r["initial_state"]["qdot"]), (std::vector<double>{0.0, 0.0}));
  // No disturbance section: none, bound 0.
  EXPECT_EQ(r["disturbance"]["level"], "acceleration");
  EXPECT_EQ(Values(r["disturbance"]["bound"]), (std::vector<double>{0.0, 0.0}));
  EXPECT_TRUE(r["disturbance"]["signals"].is_array());
  EXPECT_TRUE(r["disturbance"]["signals"].empty());
  EXPECT_TRUE(spec.disturbance.disturbance.signals.empty());
  EXPECT_EQ(spec.disturbance.bound, V2(0, 0));
  // Margins: the paper's Fig. 4 values.
  EXPECT_EQ(Values(r["margins"]["eta1"]), (std::vector<double>{1.0, 1.0}));
  EXPECT_EQ(Values(r["margins"]["eta2"]), (std::vector<double>{1.0, 1.0}));
  EXPECT_EQ(Values(r["margins"]["eta3"]), (std::vector<double>{0.1, 0.1}));
  EXPECT_FALSE(r["specs"].contains("s_band"));
  // Simulation: 6 s, continuous, RK4 at 1e-4 s, last quarter as final window.
  const nlohmann::json& sim = r["simulation"];
  EXPECT_DOUBLE_EQ(sim["horizon"].get<double>(), 6.0);
  EXPECT_EQ(sim["implementation"], "continuous");
  EXPECT_FALSE(sim.contains("sample_rate_hz"));
  EXPECT_FALSE(sim.contains("measurement_noise"));
  EXPECT_EQ(sim["integrator"]["method"], "rk4");
  EXPECT_DOUBLE_EQ(sim["integrator"]["dt"].get<double>(), 1e-4);
  EXPECT_DOUBLE_EQ(sim["final_window"].get<double>(), 1.5);
  EXPECT_DOUBLE_EQ(sim["hf_cutoff_hz"].get<double>(), 50.0);
  EXPECT_DOUBLE_EQ(sim["record_interval"].get<double>(), 1e-3);
  EXPECT_DOUBLE_EQ(sim["divergence_limit"].get<double>(), 1e6);
  EXPECT_DOUBLE_EQ(spec.final_window, 1.5);
  EXPECT_DOUBLE_EQ(spec.hf_cutoff_hz, 50.0);
  EXPECT_DOUBLE_EQ(spec.record_interval, 1e-3);
  EXPECT_DOUBLE_EQ(spec.simulation.dt, 1e-4);
  EXPECT_EQ(spec.simulation.method, IntegratorMethod::kRk4);
}

TEST(ProblemSpec, FinalWindowDefaultFollowsTheHorizon) {
  nlohmann::json j = Minimal();
  j["simulation"] = {{"horizon", 2.0}};
  const ProblemSpec spec = ParseProblemSpec(j, "x.json");
  EXPECT_DOUBLE_EQ(spec.final_window, 0.5);
  EXPECT_DOUBLE_EQ(spec.resolved["simulation"]["final_window"].get<double>(), 0.5);
}

TEST(ProblemSpec, ResolvedSpecParsesBackToItself) {
  // The resolved spec is printed by `analyze --json` / `simulate --json`; fed
  // back it must load and resolve to the same thing.
  for (const nlohmann::json& j : {Minimal(), Fig4()}) {
    const ProblemSpec first = ParseProblemSpec(j, "a.json");
    const ProblemSpec second = ParseProblemSpec(first.resolved, "b.json");
    EXPECT_EQ(second.resolved, first.resolved) << first.resolved.dump(2);
  }
}

TEST(ProblemSpec, ScalarIsBroadcastToEveryJoint) {
  const nlohmann::json j = Minimal();  // controller and specs given as scalars
  const ProblemSpec spec = ParseProblemSpec(j, "x.json");
  EXPECT_EQ(spec.controller.beta, V2(0.5, 0.5));
  EXPECT_EQ(spec.controller.gamma, V2(1.5, 1.5));
  EXPECT_EQ(*spec.controller.Find("k1"), V2(16, 16));
  EXPECT_EQ(*spec.controller.Find("k2"), V2(16, 16));
  EXPECT_EQ(*spec.controller.Find("rho"), V2(0.2, 0.2));
  EXPECT_EQ(spec.q_error, V2(0.001, 0.001));
  EXPECT_EQ(spec.qdot_error, V2(0.01, 0.01));
  EXPECT_EQ(Values(spec.resolved["controller"]["gamma"]), (std::vector<double>{1.5, 1.5}));
  EXPECT_EQ(Values(spec.resolved["specs"]["q_error"]), (std::vector<double>{0.001, 0.001}));

  nlohmann::json k = Fig4();
  k["initial_state"]["q"] = 3.0;
  k["margins"]["eta3"] = 0.2;
  k["plant"]["torque_limit"] = 500;
  const ProblemSpec b = ParseProblemSpec(k, "y.json");
  EXPECT_EQ(b.q0, V2(3, 3));
  EXPECT_EQ(b.eta3, V2(0.2, 0.2));
  EXPECT_TRUE(b.torque_limit.active());
  EXPECT_EQ(b.torque_limit.limit(), V2(500, 500));
}

TEST(ProblemSpec, PerJointArraysKeepTheirOrder) {
  nlohmann::json j = Minimal();
  j["controller"]["gamma"] = {1.3, 1.7};
  j["controller"]["beta"] = {0.4, 0.9};
  const ProblemSpec spec = ParseProblemSpec(j, "x.json");
  EXPECT_EQ(spec.controller.gamma, V2(1.3, 1.7));
  EXPECT_EQ(spec.controller.beta, V2(0.4, 0.9));
}

TEST(ProblemSpec, NominalModelMayDifferFromThePlant) {
  nlohmann::json j = Fig4();
  j["nominal"] = {{"model", "hong2002_two_link"}, {"m1", 15.0}, {"m2", 10.0}};
  const ProblemSpec spec = ParseProblemSpec(j, "x.json");
  ASSERT_NE(spec.nominal, spec.plant);
  const auto& nominal = dynamic_cast<const Hong2002TwoLink&>(*spec.nominal).parameters();
  const auto& plant = dynamic_cast<const Hong2002TwoLink&>(*spec.plant).parameters();
  EXPECT_DOUBLE_EQ(nominal.m1, 15.0);
  EXPECT_DOUBLE_EQ(nominal.m2, 10.0);
  EXPECT_DOUBLE_EQ(plant.m1, 18.8);
  EXPECT_DOUBLE_EQ(spec.resolved["nominal"]["m1"].get<double>(), 15.0);
  EXPECT_DOUBLE_EQ(spec.resolved["nominal"]["g"].get<double>(), 9.8);
  // The controller uses the nominal model, the plant is simulated.
  const ClosedLoop loop = MakeClosedLoop(spec, spec.controller.law);
  EXPECT_EQ(loop.plant, spec.plant);
}

TEST(ProblemSpec, NominalIdenticalToThePlantIsThePlant) {
  // Spelled out (as in a resolved spec fed back) it is still no model error.
  nlohmann::json j = Fig4();
  j["plant"]["torque_limit"] = 1000;
  j["nominal"] = {{"model", "hong2002_two_link"}, {"m1", 18.8}, {"m2", 13.2}};
  const ProblemSpec spec = ParseProblemSpec(j, "x.json");
  EXPECT_EQ(spec.nominal, spec.plant);
  j["nominal"]["g"] = 9.81;
  EXPECT_NE(ParseProblemSpec(j, "x.json").nominal, ParseProblemSpec(j, "x.json").plant);
}

TEST(ProblemSpec, NominalModelOfAnotherKind) {
  nlohmann::json j = Fig4();
  j["plant"] = {{"model", "planar_2r"}, {"torque_limit", {400, 100}}};
  j["nominal"] = {{"model", "planar_2r"}, {"m1", 1.2}};
  const ProblemSpec spec = ParseProblemSpec(j, "x.json");
  ASSERT_NE(dynamic_cast<const Planar2R*>(spec.plant.get()), nullptr);
  ASSERT_NE(dynamic_cast<const Planar2R*>(spec.nominal.get()), nullptr);
  EXPECT_EQ(spec.torque_limit.limit(), V2(400, 100));
  EXPECT_DOUBLE_EQ(spec.resolved["nominal"]["m1"].get<double>(), 1.2);
  EXPECT_FALSE(spec.resolved["nominal"].contains("torque_limit"));
  for (const char* key : {"l1", "l2", "m1", "m2", "lc1", "lc2", "I1", "I2", "g"}) {
    EXPECT_TRUE(spec.resolved["plant"].contains(key)) << key;
  }
}

TEST(ProblemSpec, TorqueLimitBelongsToThePlantOnly) {
  nlohmann::json j = Fig4();
  j["nominal"] = {{"model", "hong2002_two_link"}, {"torque_limit", 100}};
  EXPECT_TRUE(RejectsAt(j, "/nominal/torque_limit", {"unknown key \"torque_limit\""}));
  nlohmann::json k = Fig4();
  k["plant"]["torque_limit"] = {100, 0};
  EXPECT_TRUE(RejectsAt(k, "/plant/torque_limit", {"expected values > 0"}));
}

TEST(ProblemSpec, EachLawNeedsItsOwnGains) {
  const ProblemSpec fig4 = LoadProblemSpec(spec_test::kFig4Path);
  EXPECT_NE(dynamic_cast<const ContinuousReaching*>(MakeReachingLaw(fig4, "continuous_tsm").get()),
            nullptr);
  try {
    MakeReachingLaw(fig4, "boundary_layer_tsm");
    ADD_FAILURE() << "accepted a law without its gains";
  } catch (const SpecError& e) {
    EXPECT_EQ(e.json_path(), "/controller");
    EXPECT_NE(std::string(e.what()).find("law \"boundary_layer_tsm\" needs \"k\" (missing)"),
              std::string::npos)
        << e.what();
  }
  EXPECT_THROW(MakeReachingLaw(fig4, "pid"), SpecError);

  nlohmann::json j = Fig4();
  j["controller"]["k"] = 20;
  j["controller"]["epsilon"] = 0.05;
  const ProblemSpec all = ParseProblemSpec(j, "x.json");
  EXPECT_NE(
      dynamic_cast<const DiscontinuousReaching*>(MakeReachingLaw(all, "discontinuous_tsm").get()),
      nullptr);
  EXPECT_NE(
      dynamic_cast<const BoundaryLayerReaching*>(MakeReachingLaw(all, "boundary_layer_tsm").get()),
      nullptr);
  EXPECT_EQ(Values(all.resolved["controller"]["epsilon"]), (std::vector<double>{0.05, 0.05}));
}

TEST(ProblemSpec, TheSpecsOwnLawIsCheckedAtLoadTime) {
  nlohmann::json j = Fig4();
  j["controller"] = {{"law", "discontinuous_tsm"}, {"beta", 0.5}, {"gamma", 1.5}};
  EXPECT_TRUE(RejectsAt(j, "/controller", {"law \"discontinuous_tsm\" needs \"k\" (missing)"}));
  j["controller"]["k"] = {20, -1};
  EXPECT_TRUE(RejectsAt(j, "/controller/k", {"k[1]", "> 0"}));
  j["controller"]["k"] = 20;
  EXPECT_NO_THROW(ParseProblemSpec(j, "x.json"));  // no k1: no margin checks against k1
  j["controller"]["law"] = "pid";
  EXPECT_TRUE(
      RejectsAt(j, "/controller/law", {"expected one of", "\"continuous_tsm\"", "\"pid\""}));
}

TEST(ProblemSpec, ControllerKeysComeFromTheLawRegistry) {
  // Unknown keys name the chosen law's parameters; every registered law's
  // parameters are accepted and range-checked by their descriptor when given.
  nlohmann::json j = Fig4();
  j["controller"]["k3"] = 1.0;
  EXPECT_TRUE(
      RejectsAt(j, "/controller/k3",
                {"unknown key \"k3\"", "law continuous_tsm takes k1, k2, rho with beta, gamma",
                 "allowed here: ", "epsilon"}));
  j = Fig4();
  j["controller"]["epsilon"] = {0.05, -1.0};  // boundary-layer gain, not used by the spec's law
  EXPECT_TRUE(RejectsAt(j, "/controller/epsilon", {"epsilon[1]: -1 must be finite and > 0"}));
  j["controller"]["epsilon"] = 0.05;
  const ProblemSpec spec = ParseProblemSpec(j, "x.json");
  ASSERT_TRUE(spec.controller.Find("epsilon"));
  EXPECT_EQ(*spec.controller.Find("epsilon"), V2(0.05, 0.05));
}

TEST(ProblemSpec, DoublePowerLawThroughTheRegistry) {
  const ProblemSpec spec = LoadProblemSpec("problems/yu2005_double_power.json");
  EXPECT_EQ(spec.controller.law, "double_power_tsm");
  EXPECT_NE(
      dynamic_cast<const DoublePowerReaching*>(MakeReachingLaw(spec, spec.controller.law).get()),
      nullptr);
  EXPECT_EQ(*spec.controller.Find("alpha"), V2(1.5, 1.5));
  // It shares k1, k2, rho with (45), so the same spec runs the Fig. 3 law too.
  EXPECT_NE(dynamic_cast<const ContinuousReaching*>(MakeReachingLaw(spec, "continuous_tsm").get()),
            nullptr);
  // The descriptor's ranges, rejected at load time at the offending member.
  nlohmann::json j = ReadJsonFile("problems/yu2005_double_power.json");
  for (double alpha : {1.0, 0.5, -2.0}) {
    j["controller"]["alpha"] = alpha;
    EXPECT_TRUE(RejectsAt(j, "/controller/alpha", {"alpha[0]", "must be finite and > 1"})) << alpha;
  }
  j["controller"]["alpha"] = {1.5, 1.0};
  EXPECT_TRUE(RejectsAt(j, "/controller/alpha", {"alpha[1]: 1 must be finite and > 1"}));
  j["controller"]["alpha"] = 1.5;
  j["controller"]["rho"] = 1.0;
  EXPECT_TRUE(RejectsAt(j, "/controller/rho", {"rho[0]: 1 is outside the allowed range (0, 1)"}));
  j["controller"]["rho"] = 0.2;
  j["controller"].erase("alpha");
  EXPECT_TRUE(RejectsAt(j, "/controller", {"law \"double_power_tsm\" needs \"alpha\" (missing)"}));
  j["controller"]["k3"] = 1;
  EXPECT_TRUE(RejectsAt(j, "/controller/k3",
                        {"law double_power_tsm takes k1, alpha, k2, rho with beta, gamma"}));
}

TEST(ProblemSpec, SBandIsOptionalAndPositive) {
  nlohmann::json j = Minimal();
  j["specs"]["s_band"] = 1e-4;
  const ProblemSpec spec = ParseProblemSpec(j, "x.json");
  ASSERT_TRUE(spec.s_band);
  EXPECT_EQ(*spec.s_band, V2(1e-4, 1e-4));
  j["specs"]["s_band"] = 0;
  EXPECT_TRUE(RejectsAt(j, "/specs/s_band", {"expected values > 0"}));
}

// --- rejection: types, missing fields, unknown keys, lengths, ranges --------

TEST(ProblemSpecErrors, TopLevelMustBeAnObject) {
  EXPECT_TRUE(RejectsAt(nlohmann::json::array({1, 2}), "", {"expected an object", "an array"}));
}

TEST(ProblemSpecErrors, MissingRequiredFields) {
  const std::vector<std::vector<std::string>> required = {{"name"},
                                                          {"plant"},
                                                          {"plant", "model"},
                                                          {"reference"},
                                                          {"reference", "type"},
                                                          {"initial_state"},
                                                          {"initial_state", "q"},
                                                          {"controller"},
                                                          {"controller", "law"},
                                                          {"controller", "beta"},
                                                          {"controller", "gamma"},
                                                          {"specs"},
                                                          {"specs", "q_error"},
                                                          {"specs", "qdot_error"}};
  for (const auto& keys : required) {
    nlohmann::json j = Fig4();
    nlohmann::json* parent = &j;
    std::string path;
    for (size_t i = 0; i + 1 < keys.size(); ++i) parent = &(*parent)[keys[i]];
    for (const std::string& k : keys) path += "/" + k;
    parent->erase(keys.back());
    const std::string expected = "missing required field \"" + keys.back() + "\"";
    EXPECT_TRUE(RejectsAt(j, path, {expected.c_str()}));
  }
}

TEST(ProblemSpecErrors, UnknownKeysAreRejectedEverywhere) {
  const std::vector<std::pair<std::string, std::string>> typos = {
      {"", "controler"},          {"/plant", "m3"},
      {"/simulation", "horizn"},  {"/reference", "omgea"},
      {"/initial_state", "qd"},   {"/controller", "k3"},
      {"/margins", "eta4"},       {"/specs", "q_err"},
      {"/disturbance", "bounds"}, {"/disturbance/signals/0", "amp"}};
  for (const auto& [where, key] : typos) {
    nlohmann::json j = Fig4();
    j[nlohmann::json::json_pointer(where)][key] = 1.0;
    const std::string expected = "unknown key \"" + key + "\"";
    EXPECT_TRUE(RejectsAt(j, where + "/" + key, {expected.c_str(), "allowed here: "}));
  }
  nlohmann::json j = Fig4();
  j["controler"] = nlohmann::json::object();
  EXPECT_TRUE(RejectsAt(j, "/controler", {"unknown key \"controler\"", "controller"}));
}

// plant.mujoco is checked when the engine is the default one too: a typo
// there is found when the spec is read, not at the first MuJoCo run.
TEST(ProblemSpecErrors, MujocoOptionsAreCheckedWhateverTheEngine) {
  std::ifstream in("problems/puma560_track.json");
  nlohmann::json j = nlohmann::json::parse(in);
  for (const char* section : {"plant", "nominal"}) j[section]["file"] = "robots/puma560.urdf";
  j["plant"].erase("engine");
  j["plant"]["mujoco"] = {{"typo_key", 1}};
  EXPECT_TRUE(RejectsAt(j, "/plant/mujoco/typo_key", {"unknown key \"typo_key\""}));
  j["plant"]["mujoco"] = {{"bound_mass", -1.0}};
  EXPECT_TRUE(RejectsAt(j, "/plant/mujoco/bound_mass", {">= 0"}));
}

TEST(ProblemSpecErrors, WrongTypes) {
  nlohmann::json j = Fig4();
  j["controller"]["gamma"] = "1.48";
  EXPECT_TRUE(RejectsAt(j, "/controller/gamma", {"expected 2 numbers", "the string \"1.48\""}));
  j = Fig4();
  j["plant"]["m1"] = "18.8";
  EXPECT_TRUE(RejectsAt(j, "/plant/m1", {"expected a number", "the string"}));
  j = Fig4();
  j["disturbance"]["signals"] = {{"type", "sinusoid"}};
  EXPECT_TRUE(RejectsAt(j, "/disturbance/signals", {"expected an array", "found an object"}));
  j = Fig4();
  j["reference"]["amplitude"] = {{"joint1", 0.6}};
  EXPECT_TRUE(RejectsAt(j, "/reference/amplitude", {"expected 2 numbers", "found an object"}));
  j = Fig4();
  j["plant"] = {0};
  EXPECT_TRUE(RejectsAt(j, "/plant", {"expected an object", "an array"}));
  j = Fig4();
  j["name"] = 3;
  EXPECT_TRUE(RejectsAt(j, "/name", {"expected a string", "3"}));
  j = Fig4();
  j["controller"]["k1"] = {16, nullptr};
  EXPECT_TRUE(RejectsAt(j, "/controller/k1/1", {"expected a number", "null"}));
  j = Fig4();
  j["plant"]["model"] = "scara";
  EXPECT_TRUE(RejectsAt(j, "/plant/model", {"expected one of", "\"hong2002_two_link\""}));
}

TEST(ProblemSpecErrors, PerJointArraysOfTheWrongLength) {
  nlohmann::json j = Fig4();
  j["controller"]["k1"] = {16, 16, 16};
  EXPECT_TRUE(RejectsAt(j, "/controller/k1",
                        {"expected 2 numbers (one per joint) or one number", "an array of 3"}));
  j = Fig4();
  j["initial_state"]["q"] = {3.0};
  EXPECT_TRUE(RejectsAt(j, "/initial_state/q", {"expected 2 numbers", "an array of 1"}));
  j = Fig4();
  j["specs"]["q_error"] = nlohmann::json::array();
  EXPECT_TRUE(RejectsAt(j, "/specs/q_error", {"expected 2 numbers", "an array of 0"}));
}

TEST(ProblemSpecErrors, GammaOutsideOneTwo) {
  for (double gamma : {2.3, 1.0, 2.0, 0.5}) {
    nlohmann::json j = Fig4();
    j["controller"]["gamma"] = gamma;
    EXPECT_TRUE(RejectsAt(j, "/controller/gamma", {"gamma[0]", "outside the allowed range (1, 2)"}))
        << gamma;
  }
  nlohmann::json j = Fig4();
  j["controller"]["gamma"] = {1.5, 2.3};
  EXPECT_TRUE(RejectsAt(j, "/controller/gamma", {"gamma[1]", "2.3"}));
}

TEST(ProblemSpecErrors, RhoOutsideZeroOne) {
  for (double rho : {1.5, 0.0, 1.0, -0.2}) {
    nlohmann::json j = Fig4();
    j["controller"]["rho"] = rho;
    EXPECT_TRUE(RejectsAt(j, "/controller/rho", {"rho[0]", "outside the allowed range (0, 1)"}))
        << rho;
  }
}

TEST(ProblemSpecErrors, BetaMustBePositive) {
  for (double beta : {-0.5, 0.0}) {
    nlohmann::json j = Fig4();
    j["controller"]["beta"] = beta;
    // The complaint is about beta itself, not about eta3 >= beta.
    EXPECT_TRUE(RejectsAt(j, "/controller/beta", {"beta[0]", "> 0"})) << beta;
  }
}

TEST(ProblemSpecErrors, GainsMustBePositive) {
  for (const char* key : {"k1", "k2"}) {
    nlohmann::json j = Fig4();
    j["controller"][key] = 0;
    const std::string path = std::string("/controller/") + key;
    EXPECT_TRUE(RejectsAt(j, path, {key, "must be finite and > 0"}));
  }
}

TEST(ProblemSpecErrors, MarginsMustBeBelowTheirGains) {
  nlohmann::json j = Fig4();
  j["margins"]["eta1"] = 16;  // = k1
  EXPECT_TRUE(RejectsAt(j, "/margins/eta1", {"expected eta1 < k1", "eq. 29", "16"}));
  j = Fig4();
  j["margins"]["eta2"] = {1, 20};
  EXPECT_TRUE(RejectsAt(j, "/margins/eta2", {"expected eta2 < k2", "eq. 30", "eta2[1] = 20"}));
  j = Fig4();
  j["margins"]["eta3"] = 0.5;  // = beta
  EXPECT_TRUE(RejectsAt(j, "/margins/eta3", {"expected eta3 < beta", "eq. 40", "0.5"}));
  j = Fig4();
  j["margins"]["eta3"] = 0;
  EXPECT_TRUE(RejectsAt(j, "/margins/eta3", {"expected values > 0"}));
  // The default margins (eta1 = 1) are checked too, and the message says so.
  j = Fig4();
  j.erase("margins");
  j["controller"]["k1"] = 0.5;
  EXPECT_TRUE(RejectsAt(j, "/margins/eta1", {"expected eta1 < k1", "(the default)"}));
}

TEST(ProblemSpecErrors, MassesMustBePositive) {
  for (const char* key : {"m1", "m2"}) {
    for (double m : {0.0, -1.0}) {
      nlohmann::json j = Fig4();
      j["plant"][key] = m;
      const std::string path = std::string("/plant/") + key;
      EXPECT_TRUE(RejectsAt(j, path, {key, "must be finite and > 0"})) << key << " = " << m;
    }
  }
  nlohmann::json j = Fig4();
  j["nominal"] = {{"model", "hong2002_two_link"}, {"m2", 0}};
  EXPECT_TRUE(RejectsAt(j, "/nominal/m2", {"m2", "> 0"}));
}

TEST(ProblemSpecErrors, SpecsMustBePositive) {
  nlohmann::json j = Fig4();
  j["specs"]["q_error"] = {0.001, 0};
  EXPECT_TRUE(RejectsAt(j, "/specs/q_error", {"expected values > 0"}));
  j = Fig4();
  j["specs"]["qdot_error"] = -1;
  EXPECT_TRUE(RejectsAt(j, "/specs/qdot_error", {"expected values > 0"}));
}

TEST(ProblemSpecErrors, NonFiniteNumbersAreRejected) {
  // JSON has no NaN or inf, but nlohmann::json values built in code may.
  nlohmann::json j = Fig4();
  j["controller"]["k1"] = std::nan("");
  EXPECT_TRUE(RejectsAt(j, "/controller/k1", {"finite"}));
}

// --- files ------------------------------------------------------------------

class SpecFile : public ::testing::Test {
 protected:
  void SetUp() override { dir_ = temp_.path(); }
  std::string Write(const std::string& name, const std::string& text) {
    const std::string path = (dir_ / name).string();
    std::ofstream(path, std::ios::binary) << text;
    return path;
  }
  static std::string Message(const std::string& path) {
    try {
      LoadProblemSpec(path);
    } catch (const SpecError& e) {
      EXPECT_EQ(e.file(), path);
      return e.what();
    }
    ADD_FAILURE() << "accepted " << path;
    return "";
  }
  test::TempDir temp_;  ///< removed with the fixture
  std::filesystem::path dir_;
};

TEST_F(SpecFile, MissingFile) {
  const std::string path = (dir_ / "nope.json").string();
  const std::string m = Message(path);
  EXPECT_EQ(m.find(path + ": "), 0u) << m;
  EXPECT_NE(m.find("cannot open"), std::string::npos) << m;
}

TEST_F(SpecFile, EmptyFile) {
  for (const char* text : {"", "  \n\t\r\n"}) {
    const std::string path = Write("empty.json", text);
    const std::string m = Message(path);
    EXPECT_EQ(m.find(path + ": "), 0u) << m;
    EXPECT_NE(m.find("empty file"), std::string::npos) << m;
  }
}

TEST_F(SpecFile, MalformedJson) {
  // The last: a number beyond double, which nlohmann reports as out_of_range (fuzzing).
  for (const char* text :
       {"{\"name\": \"x\",", "{name: 1}", "{} trailing", "[1, 2,]", "{\"name\": 1e400}"}) {
    const std::string path = Write("bad.json", text);
    const std::string m = Message(path);
    EXPECT_EQ(m.find(path + ": "), 0u) << m;
    EXPECT_NE(m.find("malformed JSON"), std::string::npos) << m;
  }
}

TEST_F(SpecFile, FolderInsteadOfFile) {
  const std::string m = Message(dir_.string());
  EXPECT_NE(m.find("is a folder"), std::string::npos) << m;
}

TEST_F(SpecFile, ErrorsNameTheFileTheSpecWasReadFrom) {
  nlohmann::json j = Fig4();
  j["controller"]["gamma"] = 2.3;
  const std::string path = Write("gamma.json", j.dump());
  const std::string m = Message(path);
  EXPECT_EQ(m.find(path + ": /controller/gamma: "), 0u) << m;
}

TEST_F(SpecFile, ReadsAValidFile) {
  const std::string path = Write("fig4.json", Fig4().dump());
  const ProblemSpec spec = LoadProblemSpec(path);
  EXPECT_EQ(spec.file, path);
  EXPECT_EQ(spec.name, "yu2005_fig4");
}

}  // namespace
}  // namespace tsm
