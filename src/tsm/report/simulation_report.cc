#include "tsm/report/simulation_report.h"

#include <algorithm>
#include <functional>

#include "tsm/io/joint_metrics_json.h"
#include "tsm/json/json_vec.h"
#include "tsm/report/model_report.h"
#include "tsm/report/text_table.h"

namespace tsm {

nlohmann::json ToJson(const ProblemSpec& spec, const SpecSimulation& sim) {
  nlohmann::json joints = nlohmann::json::array();
  for (const JointMetrics& m : sim.joints) joints.push_back(ToJson(m));
  const SimulationOptions& o = spec.simulation;
  return {
      {"spec", spec.name},
      {"law", sim.law},
      {"implementation", ToString(o.implementation)},
      {"status", ToString(sim.result.status)},
      {"message", sim.result.message},
      {"t_end", sim.result.t_end},
      {"steps", sim.result.steps},
      {"forced_steps", sim.result.forced_steps},
      {"halved_steps", sim.result.halved_steps},
      {"thresholds",
       {{"q_error", ToJson(sim.thresholds.q_band)},
        {"qdot_error", ToJson(sim.thresholds.qdot_band)},
        {"s_band", ToJson(sim.thresholds.s_band)},
        {"final_window_start", std::max(0.0, o.horizon - sim.thresholds.final_window)},
        {"hf_cutoff_hz", sim.thresholds.hf_cutoff_hz},
        {"time_resolution", sim.time_resolution}}},
      {"joints", joints},
      {"models", ModelReportJson(spec)},
      {"resolved_spec", spec.resolved},
  };
}

namespace {

std::string Num(double v) { return FormatNumber(v); }
std::string Num(const std::optional<double>& v) { return FormatNumber(v, "not held"); }

}  // namespace

std::string FormatSimulationTable(const ProblemSpec& spec, const SpecSimulation& sim) {
  const std::vector<TableRow<JointMetrics>> rows = {
      {"settle time |q err| <= spec [s]", [](auto& m) { return Num(m.settle_time_q); }},
      {"settle time |qdot err| <= spec [s]", [](auto& m) { return Num(m.settle_time_qdot); }},
      {"reach time |s| <= s_band [s]", [](auto& m) { return Num(m.reach_time_s); }},
      {"final max |q err| [rad]", [](auto& m) { return Num(m.final_abs_q_error); }},
      {"final max |qdot err| [rad/s]", [](auto& m) { return Num(m.final_abs_qdot_error); }},
      {"final max |s|", [](auto& m) { return Num(m.final_abs_s); }},
      {"peak |tau| [N m]", [](auto& m) { return Num(m.peak_torque); }},
      {"RMS tau [N m]", [](auto& m) { return Num(m.rms_torque); }},
      {"chattering index [N m/s]", [](auto& m) { return Num(m.chattering_index); }},
      {"HF torque RMS [N m]", [](auto& m) { return Num(m.tau_hf_rms); }},
      {"time in saturation [fraction]", [](auto& m) { return Num(m.saturation_fraction); }},
  };
  std::string out = "simulation of " + spec.name + ": law " + sim.law + ", " +
                    ToString(spec.simulation.implementation) + ", status " +
                    ToString(sim.result.status) + "\n";
  if (!sim.result.message.empty()) out += "  " + sim.result.message + "\n";
  out += FormatJointTable(rows, sim.joints, 38);
  out += "time resolution " + Num(sim.time_resolution) + " s; final window = last " +
         Num(sim.thresholds.final_window) + " s\n";
  return out;
}

}  // namespace tsm
