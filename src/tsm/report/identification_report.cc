#include "tsm/report/identification_report.h"

#include <cstdio>

#include "tsm/io/atomic_file.h"
#include "tsm/report/identified_urdf.h"
#include "tsm/spec/json_text.h"
#include "tsm/spec/json_vec.h"

namespace tsm {
namespace {

nlohmann::json StatsJson(const ResidualStatistics& s) {
  return {{"rms", ToJson(s.rms)},
          {"p99", ToJson(s.p99)},
          {"p999", ToJson(s.p999)},
          {"max", ToJson(s.max)}};
}

nlohmann::json FrictionJson(const Friction& f) {
  nlohmann::json j = {
      {"viscous", ToJson(f.viscous)}, {"coulomb", ToJson(f.coulomb)}, {"offset", ToJson(f.offset)}};
  if (f.coulomb_velocity.size()) j["coulomb_velocity"] = ToJson(f.coulomb_velocity);
  return j;
}

// The residual statistics the disturbance bound comes from: the identified
// model's on the validation logs, else on the identification logs.
const ModelResidual& BoundSource(const IdentificationStudy& study) {
  const ModelResidual* found = nullptr;
  for (const ModelResidual& r : study.residuals) {
    if (r.model != "identified") continue;
    if (!found || r.logs == "validate") found = &r;
  }
  return *found;
}

}  // namespace

nlohmann::json IdentificationJson(const IdentificationSpec& spec,
                                  const IdentificationStudy& study) {
  const IdentificationResult& r = study.result;
  nlohmann::json parameters = nlohmann::json::array();
  for (const ParameterEstimate& p : r.parameters) {
    parameters.push_back({{"name", p.name},
                          {"unit", p.unit},
                          {"urdf", p.prior},
                          {"estimate", p.estimate},
                          {"std_dev", p.std_dev},
                          {"identifiable", p.identifiable}});
  }
  nlohmann::json residuals = nlohmann::json::array();
  for (const ModelResidual& m : study.residuals) {
    residuals.push_back(
        {{"model", m.model}, {"logs", m.logs}, {"torque_residual", StatsJson(m.stats)}});
  }
  nlohmann::json logs = nlohmann::json::array();
  for (const auto* set : {&study.identify, &study.validate}) {
    for (const PreparedLog& l : *set) {
      logs.push_back({{"file", l.file},
                      {"use", set == &study.identify ? "identify" : "validate"},
                      {"samples", l.samples.size()},
                      {"sample_rate_hz", l.sample_rate_hz}});
    }
  }
  nlohmann::json rotor = nlohmann::json::array();
  for (int i = 0; i < r.chain.n; ++i) rotor.push_back(r.chain.rotor_inertia[i]);
  return {{"spec", spec.resolved},
          {"logs", logs},
          {"base_parameters", r.rank},
          {"parameters_estimated", r.parameters.size()},
          {"condition_number", r.condition_number},
          {"unidentifiable", r.unidentifiable},
          {"refinement", {{"usable", r.refined}, {"report", r.refine_summary}}},
          {"parameters", parameters},
          {"rotor_inertia", rotor},
          {"friction", FrictionJson(r.friction)},
          {"residuals", residuals}};
}

nlohmann::json DisturbanceFragment(const IdentificationSpec& spec, const IdentificationStudy& study,
                                   const std::string& urdf_name) {
  const IdentificationResult& r = study.result;
  nlohmann::json nominal = spec.resolved.at("model");
  nominal["file"] = urdf_name;
  nominal.erase("link_scale");  // the identified inertials are the model now
  if (spec.options.rotor_inertia) {
    nlohmann::json j = nlohmann::json::array();
    for (int i = 0; i < r.chain.n; ++i) j.push_back(r.chain.rotor_inertia[i]);
    nominal["joint_inertia"] = j;
  }
  if (spec.options.friction != FrictionColumns::kNone)
    nominal["friction"] = FrictionJson(r.friction);
  const ModelResidual& source = BoundSource(study);
  return {
      {"nominal", nominal},
      {"disturbance",
       {{"level", "torque"},
        {"bound", ToJson(kDisturbanceMargin * source.stats.max)},
        {"model_error_bound", ToJson(Vec::Zero(r.chain.n))}}},
      {"note", "bound = " + std::to_string(kDisturbanceMargin).substr(0, 3) +
                   " x the largest torque residual of the identified model on the " + source.logs +
                   " logs; model_error_bound = 0 because that residual already holds the "
                   "identified model's error"}};
}

std::string FormatIdentificationSummary(const IdentificationStudy& study) {
  const IdentificationResult& r = study.result;
  std::string out;
  char line[256];
  std::snprintf(line, sizeof line,
                "base parameters: %d of %zu; condition number %.1f; refinement %s\n", r.rank,
                r.parameters.size(), r.condition_number, r.refined ? "usable" : "not used");
  out += line;
  if (!r.unidentifiable.empty()) {
    out += "not identifiable from these logs (set by the prior and physical consistency):";
    for (size_t i = 0; i < r.unidentifiable.size(); ++i) {
      out += (i ? ", " : " ") + r.unidentifiable[i];
    }
    out += "\n";
  }
  out += "torque residual RMS [N·m] per joint:\n";
  for (const ModelResidual& m : study.residuals) {
    std::snprintf(line, sizeof line, "  %-10s on %-8s:", m.model.c_str(), m.logs.c_str());
    out += line;
    for (int j = 0; j < m.stats.rms.size(); ++j) {
      std::snprintf(line, sizeof line, " %8.4f", m.stats.rms(j));
      out += line;
    }
    out += "\n";
  }
  return out;
}

void WriteIdentificationReport(const std::string& dir, const IdentificationSpec& spec,
                               const IdentificationStudy& study) {
  MakeOutputFolder(dir);
  const std::string urdf =
      IdentifiedUrdf(spec.urdf->xml(), spec.urdf->urdf_chain(), study.result.chain);
  WriteFileAtomically(dir + "/identified.urdf", urdf);
  WriteFileAtomically(dir + "/identification.json",
                      JsonText(IdentificationJson(spec, study), 2) + "\n");
  WriteFileAtomically(dir + "/disturbance.json",
                      JsonText(DisturbanceFragment(spec, study, "identified.urdf"), 2) + "\n");
}

}  // namespace tsm
