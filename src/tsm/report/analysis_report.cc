#include "tsm/report/analysis_report.h"

#include <functional>

#include "tsm/common/format.h"
#include "tsm/design/disturbance_bound.h"
#include "tsm/design/lumped_disturbance.h"
#include "tsm/json/json_vec.h"
#include "tsm/report/certificate_report.h"
#include "tsm/report/model_report.h"
#include "tsm/report/text_table.h"
#include "tsm/spec/design_spec.h"

namespace tsm {

nlohmann::json ToJson(const Analysis& analysis) {
  nlohmann::json joints = nlohmann::json::array();
  for (const JointAnalysis& j : analysis.joints) {
    const RobustnessBounds& b = j.bounds;
    const InverseDesign& inv = j.inverse;
    joints.push_back({
        {"d_bar", j.design.d_bar},
        {"signal_bound", j.signal_bound},
        {"delta1", b.delta1},
        {"delta2", b.delta2},
        {"delta", b.delta},
        {"delta_tight", b.delta_tight},
        {"q_error_bound", b.q_error_bound},
        {"qdot_error_bound", b.qdot_error_bound},
        {"q_error_bound_tight", b.q_error_bound_tight},
        {"qdot_error_bound_tight", b.qdot_error_bound_tight},
        {"delta_required", inv.delta_required},
        {"delta_required_qdot", inv.delta_required_qdot},
        {"gamma_min", ToJson(inv.gamma_min)},
        {"gamma_max", ToJson(inv.gamma_max)},
        {"k1_min", inv.k1_min},
        {"k2_min", inv.k2_min},
        {"rho_max", ToJson(inv.rho_max)},
        {"reach_time_bound", j.reach_time_bound},
        {"sliding_time_bound", j.sliding_time_bound},
        {"meets_q_error", j.meets_q_error},
        {"meets_qdot_error", j.meets_qdot_error},
    });
  }
  return {{"joints", joints}, {"warnings", analysis.warnings}};
}

nlohmann::json DisturbanceRegionJson(const ProblemSpec& spec) {
  const DisturbanceSpec& d = spec.disturbance;
  if (d.disturbance.level != DisturbanceLevel::kTorque) return {{"level", "acceleration"}};
  return {{"level", "torque"},
          {"around", "q_d(t)"},
          {"radius", ToJson(d.region_radius)},
          {"t", {0.0, spec.simulation.horizon}},
          {"instants", kBoundInstants + 1},
          {"points_per_instant", TubePoints(d.region_radius)}};
}

namespace {

std::string RegionText(const ProblemSpec& spec) {
  const DisturbanceSpec& d = spec.disturbance;
  if (d.disturbance.level != DisturbanceLevel::kTorque) {
    return "d_bar: declared at the acceleration level (disturbance.bound)\n";
  }
  auto list = [](const Vec& v) {
    std::string r;
    for (int i = 0; i < v.size(); ++i) r += (i ? ", " : "") + FormatDigits(v(i), 4);
    return "[" + r + "]";
  };
  std::string model_error;
  if (spec.nominal != spec.plant) {
    model_error =
        "model error on the reference |F(q_d)| (eq. 22) = " + list(ModelErrorOnReference(spec)) +
        " N m, declared omega = " + list(d.model_error_bound) + " N m\n";
  }
  return model_error +
         "d_bar: eq. (28) maximised over |q - q_d(t)| <= r, r = " + list(d.region_radius) +
         " rad, t in [0, " + FormatValue(spec.simulation.horizon) + "] s (" +
         std::to_string(kBoundInstants + 1) + " instants x " +
         std::to_string(TubePoints(d.region_radius)) + " points: q_d, q_d +- r_i e_i, q_d +- r)\n";
}

}  // namespace

namespace {

std::string Cell(double v) { return FormatNumber(v); }
std::string Cell(const std::optional<double>& v) { return FormatNumber(v, "none"); }

}  // namespace

std::string FormatAnalysisTable(const ProblemSpec& spec, const Analysis& analysis) {
  const std::vector<TableRow<JointAnalysis>> rows = {
      {"d_bar  |M0^-1(tau_d - F)| bound [rad/s^2]", [](auto& j) { return Cell(j.design.d_bar); }},
      {"Delta1 (eq. 34) [rad]", [](auto& j) { return Cell(j.bounds.delta1); }},
      {"Delta2 (eq. 35) [rad]", [](auto& j) { return Cell(j.bounds.delta2); }},
      {"Delta = min (eq. 33) [rad]", [](auto& j) { return Cell(j.bounds.delta); }},
      {"|qdot err| bound (eq. 41) [rad/s]",
       [](auto& j) { return Cell(j.bounds.qdot_error_bound); }},
      {"|q err| bound (eq. 42) [rad]", [](auto& j) { return Cell(j.bounds.q_error_bound); }},
      {"Delta_tight (ours) [rad]", [](auto& j) { return Cell(j.bounds.delta_tight); }},
      {"|qdot err| bound, tight [rad/s]",
       [](auto& j) { return Cell(j.bounds.qdot_error_bound_tight); }},
      {"|q err| bound, tight [rad]", [](auto& j) { return Cell(j.bounds.q_error_bound_tight); }},
      {"Delta required by q spec (eq. 42) [rad]",
       [](auto& j) { return Cell(j.inverse.delta_required); }},
      {"Delta required by qdot spec (eq. 41) [rad]",
       [](auto& j) { return Cell(j.inverse.delta_required_qdot); }},
      {"gamma_min (eq. 41) [-]", [](auto& j) { return Cell(j.inverse.gamma_min); }},
      {"gamma_max (eq. 41) [-]", [](auto& j) { return Cell(j.inverse.gamma_max); }},
      {"k1_min (eq. 34) [1/s^2]", [](auto& j) { return Cell(j.inverse.k1_min); }},
      {"k2_min at rho (eq. 35) [rad^(1-rho)/s^2]", [](auto& j) { return Cell(j.inverse.k2_min); }},
      {"rho_max at k2 (eq. 35) [-]", [](auto& j) { return Cell(j.inverse.rho_max); }},
      {"reach time, eq. (10) [s]", [](auto& j) { return Cell(j.reach_time_bound); }},
      {"sliding time, eq. (8) [s]", [](auto& j) { return Cell(j.sliding_time_bound); }},
      {"q spec met by eq. (42)",
       [](auto& j) { return std::string(j.meets_q_error ? "yes" : "NO"); }},
      {"qdot spec met by eq. (41)",
       [](auto& j) { return std::string(j.meets_qdot_error ? "yes" : "NO"); }},
  };
  std::string out = "analysis of " + spec.name + " (" + spec.file +
                    "): the paper's bounds of the continuous-time law\n";
  out += FormatJointTable(rows, analysis.joints, 46);
  out += RegionText(spec);
  for (const std::string& w : analysis.warnings) out += "warning: " + w + "\n";
  return out;
}

nlohmann::json ToJson(const ProblemSpec& spec, const SpecAnalysis& a) {
  nlohmann::json out = ToJson(a.analysis);
  if (a.certificate) out["certified"] = ToJson(spec, *a.certificate);
  out["simulation_resolution"] = {{"q_error", ToJson(a.resolution.q.Values())},
                                  {"qdot_error", ToJson(a.resolution.qdot.Values())},
                                  {"not_verifiable", a.unverifiable}};
  out["spec"] = spec.name;
  out["d_bar_region"] = DisturbanceRegionJson(spec);
  out["model_error_on_reference"] = ToJson(a.model_error_on_reference);
  out["models"] = ModelReportJson(spec);
  out["resolved_spec"] = spec.resolved;
  return out;
}

std::string FormatSpecAnalysis(const ProblemSpec& spec, const SpecAnalysis& a) {
  std::string out = FormatAnalysisTable(spec, a.analysis);
  out += ModelReportText(spec);
  for (const std::string& line : a.unverifiable) out += "note: " + line + "\n";
  if (a.certificate) out += FormatCertificate(spec, *a.certificate);
  return out;
}

}  // namespace tsm
