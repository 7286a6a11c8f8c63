#include "tsm/report/certificate_report.h"

#include <algorithm>
#include <vector>

#include "tsm/report/text_table.h"

namespace tsm {
namespace {

// One joint's column of the table.
struct Column {
  const JointCertificate& c;
  double w_bar, d_bar, drift, clipped, reference_term, command_rate, q_spec, qdot_spec;
};

std::vector<Column> Columns(const ArmCertificate& c, const Vec& q_error, const Vec& qdot_error) {
  std::vector<Column> out;
  if (!c.certified()) return out;
  for (size_t i = 0; i < c.joints.size(); ++i) {
    const int j = static_cast<int>(i);
    out.push_back({c.joints[i], c.w_bar(j), c.d_bar(j), c.drift(j), c.clipped(j),
                   c.reference_term(j), c.command_rate(j), q_error(j), qdot_error(j)});
  }
  return out;
}

std::string YesNo(bool b) { return b ? "yes" : "NO"; }

// When the runs from the spec's initial state are in an invariant set, and its bounds.
std::string FormatEntry(const SpecCertificate& c) {
  if (!c.entry) return "";
  const ArmEntry& e = *c.entry;
  if (!e.entered()) return "  entry from the initial state: no bound, " + e.reason + "\n";
  std::string out = "  every run from the initial state is, from t = " + FormatShort(e.time) +
                    " s on, in an invariant set E with:\n";
  const std::vector<TableRow<JointEntry>> rows = {
      {"|q err| on E [rad]", [](auto& j) { return FormatNumber(j.q_error); }},
      {"|qdot err| on E [rad/s]", [](auto& j) { return FormatNumber(j.qdot_error); }},
      {"|s| on E [rad]", [](auto& j) { return FormatNumber(j.s); }},
  };
  return out + FormatJointTable(rows, e.joints, 46);
}

}  // namespace

std::string FormatCertificate(const ProblemSpec& spec, const SpecCertificate& c) {
  std::string out = "certified bound of the sampled law at " + FormatShort(c.sample_rate_hz) +
                    " Hz (docs/sampled_certificate.md)";
  if (!c.certified()) return out + ": none, " + c.reason + "\n";
  out += ":\n";
  const std::vector<TableRow<Column>> rows = {
      {"|q err| bound [rad]", [](auto& j) { return FormatNumber(j.c.q_error); }},
      {"|qdot err| bound [rad/s]", [](auto& j) { return FormatNumber(j.c.qdot_error); }},
      {"|s| bound [rad]", [](auto& j) { return FormatNumber(j.c.s); }},
      {"w_bar = d_bar + the three below [rad/s^2]", [](auto& j) { return FormatNumber(j.w_bar); }},
      {"  drift of the held torque [rad/s^2]", [](auto& j) { return FormatNumber(j.drift); }},
      {"  torque clipped at the limit [rad/s^2]", [](auto& j) { return FormatNumber(j.clipped); }},
      {"  change of q_d'' in a sample [rad/s^2]",
       [](auto& j) { return FormatNumber(j.reference_term); }},
      {"command's rate on the set [N.m/s]", [](auto& j) { return FormatNumber(j.command_rate); }},
      {"the law's input off q by at most [rad]",
       [](auto& j) { return FormatNumber(j.c.measurement.e); }},
      {"the law's input off qdot by at most [rad/s]",
       [](auto& j) { return FormatNumber(j.c.measurement.edot); }},
      {"q spec met (certified)", [](auto& j) { return YesNo(j.c.q_error <= j.q_spec); }},
      {"qdot spec met (certified)", [](auto& j) { return YesNo(j.c.qdot_error <= j.qdot_spec); }},
  };
  out += FormatJointTable(rows, Columns(c, spec.q_error, spec.qdot_error), 46);
  out += FormatEntry(c);
  out += "  it rests on:\n";
  for (const std::string& a : c.assumptions) out += "  - " + a + "\n";
  return out;
}

nlohmann::json ToJson(const ArmCertificate& c, const Vec& q_error, const Vec& qdot_error) {
  nlohmann::json joints = nlohmann::json::array();
  for (const Column& j : Columns(c, q_error, qdot_error)) {
    joints.push_back({{"q_error", j.c.q_error},
                      {"qdot_error", j.c.qdot_error},
                      {"s", j.c.s},
                      {"w_bar", j.w_bar},
                      {"d_bar", j.d_bar},
                      {"drift", j.drift},
                      {"clipped", j.clipped},
                      {"reference_term", j.reference_term},
                      {"command", j.c.command_on_set},
                      {"command_rate", j.command_rate},
                      {"input_error_q", j.c.measurement.e},
                      {"input_error_qdot", j.c.measurement.edot},
                      {"meets_q_error", j.c.q_error <= j.q_spec},
                      {"meets_qdot_error", j.c.qdot_error <= j.qdot_spec}});
  }
  return {{"certified", c.certified()}, {"reason", c.reason}, {"joints", joints}};
}

namespace {

// entry_time and the set entered, per joint, and the entry's reason.
void AddEntry(const SpecCertificate& c, nlohmann::json& out) {
  if (!c.entry) return;
  const ArmEntry& e = *c.entry;
  out["entry"] = {{"entered", e.entered()}, {"reason", e.reason}};
  if (!e.entered()) {
    for (auto& j : out["joints"]) j["entry_time"] = nullptr;
    return;
  }
  out["entry"]["time"] = e.time;
  for (size_t i = 0; i < e.joints.size() && i < out["joints"].size(); ++i) {
    const JointEntry& j = e.joints[i];
    out["joints"][i]["entry_time"] = e.time;
    out["joints"][i]["entered"] = {
        {"q_error", j.q_error}, {"qdot_error", j.qdot_error}, {"s", j.s}, {"w_bar", j.w_bar}};
  }
}

}  // namespace

nlohmann::json ToJson(const ProblemSpec& spec, const SpecCertificate& c) {
  nlohmann::json out = ToJson(static_cast<const ArmCertificate&>(c), spec.q_error, spec.qdot_error);
  out["sample_rate_hz"] = c.sample_rate_hz;
  out["assumptions"] = c.assumptions;
  AddEntry(c, out);
  return out;
}

std::optional<double> CertifiedQRatio(const ArmCertificate& c, const Vec& q_error) {
  if (!c.certified()) return std::nullopt;
  double worst = 0.0;
  for (size_t j = 0; j < c.joints.size(); ++j)
    worst = std::max(worst, c.joints[j].q_error / q_error(static_cast<int>(j)));
  return worst;
}

}  // namespace tsm
