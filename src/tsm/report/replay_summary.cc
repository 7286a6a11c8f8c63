#include "tsm/report/replay_summary.h"

#include <vector>

#include "tsm/common/format.h"

namespace tsm {
namespace {

constexpr int kSummaryDigits = 4;

std::string Number(double v) { return FormatDigits(v, kSummaryDigits); }

std::string Time(const std::optional<double>& t) { return t ? Number(*t) + " s" : "not held"; }

std::string PerJoint(const std::vector<double>& v) {
  std::string out;
  for (size_t j = 0; j < v.size(); ++j) out += (j ? " / " : "") + Number(v[j]);
  return out;
}

}  // namespace

std::string FormatReplay(const RobustStudy& study, std::uint64_t index, const ReplayOutput& out) {
  const nlohmann::json& sample = out.result.sample;
  std::string text =
      "sample " + std::to_string(index) + " (seed " + std::to_string(study.setup.seed) +
      "): disturbance " + sample.at("family").get<std::string>() + ", amplitude fraction " +
      PerJoint(sample.at("amplitude_fraction").get<std::vector<double>>()) + ", link factors " +
      PerJoint(sample.at("link_factors").get<std::vector<double>>()) + "\n";
  for (size_t v = 0; v < out.result.variants.size(); ++v) {
    const VariantRecord& r = out.result.variants[v];
    text += "  " + study.variants[v].label() + ": status " + r.status + "\n";
    for (size_t j = 0; j < r.joints.size(); ++j) {
      const JointMetrics& m = r.joints[j];
      text += "    joint " + std::to_string(j + 1) + ": settle |q err| " + Time(m.settle_time_q) +
              ", final |q err| " + Number(m.final_abs_q_error) + " rad, final |qdot err| " +
              Number(m.final_abs_qdot_error) + " rad/s, peak |tau| " + Number(m.peak_torque) +
              " N m, chattering " + Number(m.chattering_index) + " N m/s, max lumped d " +
              Number(r.max_lumped_disturbance(static_cast<int>(j))) + " rad/s^2\n";
    }
  }
  return text + "trajectories and figures written to " + out.folder + "\n";
}

}  // namespace tsm
