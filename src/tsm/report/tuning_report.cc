#include "tsm/report/tuning_report.h"

#include <algorithm>
#include <cstdio>

#include "tsm/io/joint_metrics_json.h"
#include "tsm/io/scenario_json.h"
#include "tsm/json/json_node.h"
#include "tsm/json/json_vec.h"
#include "tsm/report/analysis_report.h"
#include "tsm/report/certificate_report.h"
#include "tsm/report/falsify_report.h"
#include "tsm/report/text_table.h"
#include "tsm/sim/metric_table.h"
#include "tsm/spec/gains_spec.h"

namespace tsm {

nlohmann::json ScenarioJson(const ScenarioOutcome& s, double step) {
  nlohmann::json out = {{"scenario", s.scenario},
                        {"step", step},
                        {"status", s.status},
                        {"meets_specs", s.meets_specs}};
  for (Metric m : MetricsShown(kInTuningRecord)) {
    nlohmann::json per_joint = nlohmann::json::array();
    for (const JointMetrics& j : s.joints) per_joint.push_back(MetricJson(m, j));
    out[std::string(Info(m).name)] = per_joint;
  }
  return out;
}

namespace {

// tuning.falsify: per round, what the falsifier found and the scenario it became.
nlohmann::json FalsifyRoundsJson(const std::vector<FalsifyRound>& rounds) {
  nlohmann::json out = nlohmann::json::array();
  for (const FalsifyRound& r : rounds) {
    out.push_back({{"evaluations", r.evaluations},
                   {"margin", ToJson(r.margin)},
                   {"scenario_added", r.added.empty() ? nlohmann::json() : nlohmann::json(r.added)},
                   {"scenario", ToJson(r.scenario)}});
  }
  return out;
}

nlohmann::json RateJson(const std::optional<SampleRateAnswer>& a) {
  if (!a || !a->min_hz) return nullptr;
  return *a->min_hz;
}

nlohmann::json BoxJson(const SearchBox& b) {
  nlohmann::json out = nlohmann::json::object();
  for (const auto& [name, in] : b) out[name] = {in.lo, in.hi};
  return out;
}

}  // namespace

nlohmann::json ToJson(const GainsFile& f) {
  nlohmann::json verification = nlohmann::json::array();
  for (const VerifiedScenario& v : f.verification)
    verification.push_back(ScenarioJson(v.outcome, v.step));
  nlohmann::json margins_left = nlohmann::json::object();
  for (const auto& [name, left] : f.margins_left) margins_left[name] = left;
  nlohmann::json stages = nlohmann::json::array();
  for (const StageReport& st : f.stages) {
    stages.push_back(
        {{"name", st.name},
         {"algorithm", st.algorithm},
         {"evaluations", st.evaluations},
         {"objective", st.found_feasible ? nlohmann::json(st.objective) : nlohmann::json(nullptr)},
         {"improved", st.improved},
         {"termination", st.termination}});
  }
  nlohmann::json out = {
      {"spec", f.spec},
      {"law", f.law},
      {"gains", GainsJson(f.gains)},
      {"margins", {{"eta1", ToJson(f.eta1)}, {"eta2", ToJson(f.eta2)}, {"eta3", ToJson(f.eta3)}}},
      {"verification", verification},
      {"margins_left", margins_left},
      {"objective", {{"name", f.objective_name}, {"value", f.objective}}},
      {"optimiser",
       {{"stages", stages},
        {"evaluations", f.evaluations},
        {"ceres_changes", f.ceres_changes},
        {"search_box", BoxJson(f.search_box)},
        {"box_shrunk", f.box_shrunk}}},
      {"seed", f.seed},
      {"tuning", f.tuning},
      {"version", f.version},
  };
  if (f.bounds) out["bounds"] = {{"joints", ToJson(*f.bounds)["joints"]}};
  if (f.certificate) {
    out["certified"] = ToJson(*f.certificate, f.q_error, f.qdot_error);
    out["certified"]["sample_rate_hz"] = f.certificate_rate_hz;
  }
  if (f.min_sample_rate) {
    out["min_sample_rate_hz"] = RateJson(f.min_sample_rate);
    out["min_sample_rate_reason"] = f.min_sample_rate->reason;
  }
  if (!f.falsify_rounds.empty()) out["falsify"] = FalsifyRoundsJson(f.falsify_rounds);
  if (f.baseline) {
    out["baseline"] = {
        {"gains", GainsJson(f.baseline->gains)},
        {"objective", f.baseline->objective},
        {"feasible", f.baseline->feasible},
        {"min_sample_rate_hz", RateJson(f.baseline->min_sample_rate)},
        {"note",
         "the spec's own controller, simulated on the same scenarios at the verification step"}};
  }
  return out;
}

nlohmann::json GainsFileJson(const ProblemSpec& spec, const TuningSetup& setup,
                             const TuningResult& r, const std::optional<Evaluation>& baseline,
                             const GainsRates& rates,
                             const std::vector<FalsifyRound>& falsify_rounds) {
  return ToJson(MakeGainsFile(spec, setup, r, baseline, rates, falsify_rounds));
}

std::string TuningSummary(const ProblemSpec& spec, const TuningSetup& setup, const TuningResult& r,
                          const std::optional<Evaluation>& baseline, const GainsRates& rates) {
  std::string out = "tuning of " + spec.name + ": " + ToString(r.status) + "\n";
  if (!r.message.empty()) out += "  " + r.message + "\n";
  for (const std::string& f : r.feasibility.failures) out += "  infeasible: " + f + "\n";
  for (const std::string& s : r.feasibility.shrunk) out += "  box shrunk: " + s + "\n";
  char buf[256];
  for (const StageReport& st : r.stages) {
    std::snprintf(buf, sizeof buf,
                  "  stage %-13s %-10.10s %5d evaluations  %8.2f s  objective %s%s  (%s)\n",
                  st.name.c_str(), st.algorithm.c_str(), st.evaluations, st.seconds,
                  st.found_feasible ? FormatNumber(st.objective).c_str() : "none",
                  st.improved ? " (improved)" : "", st.termination.c_str());
    out += buf;
  }
  for (const std::string& c : r.ceres_changes) out += "  ceres changed " + c + "\n";
  if (!r.gains) return out;
  const Gains& g = *r.gains;
  const Gains* b = baseline ? &baseline->gains : nullptr;
  auto values = [](const Vec& v) {
    std::string text;
    for (int j = 0; j < v.size(); ++j) text += " " + FormatNumber(v(j));
    return text;
  };
  // The tuned column is as wide as its longest row (n joints), at least 28.
  size_t width = 28;
  for (const std::string& name : GainNames(g.law)) {
    width = std::max(width, values(g.Get(name)).size() + 1);
  }
  out += "\n" + std::string(26, ' ') + "  tuned" +
         (baseline ? std::string(width - 6, ' ') + "spec's own" : "") + "\n";
  for (const std::string& name : GainNames(g.law)) {
    std::string line = "  " + name;
    line.resize(26, ' ');
    line += values(g.Get(name));
    if (b) {
      line.resize(26 + width, ' ');
      line += values(b->Get(name));
    }
    out += line + "\n";
  }
  const Evaluation& v = r.verification.front().evaluation;
  out += "  objective " + setup.problem.weights.Name() + ": " + FormatNumber(v.objective);
  if (baseline) {
    out += "   (spec's own: " + FormatNumber(baseline->objective) +
           (baseline->feasible ? "" : ", does not meet every constraint") + ")";
  }
  out += "\n  verification (step " + FormatNumber(r.verification.front().options.dt) + " s and " +
         FormatNumber(r.verification.back().options.dt) + " s):\n";
  for (const Verification& ver : r.verification) {
    for (const ScenarioOutcome& s : ver.evaluation.scenarios) {
      std::string line = "    " + s.scenario + " @" + FormatNumber(ver.options.dt) + ": ";
      for (size_t j = 0; j < s.joints.size(); ++j) {
        const JointMetrics& m = s.joints[j];
        line += "j" + std::to_string(j + 1) + " settle " + FormatNumber(m.settle_time_q, "-") +
                "/" + FormatNumber(m.settle_time_qdot, "-") + " s, peak " +
                FormatNumber(m.peak_torque) + " N m; ";
      }
      out += line + (s.meets_specs ? "meets specs" : "FAILS") + "\n";
    }
  }
  out += "  margins left (fraction of each limit):";
  for (size_t i = 0; i < v.constraints.size(); ++i) {
    out += (i % 4 == 0 ? "\n    " : "  ") + v.constraint_names[i] + " " +
           FormatNumber(-v.constraints[i]);
  }
  out += "\n";
  const auto rate = [](const RateSweep& s) {
    return s.min_sample_rate_hz ? FormatNumber(*s.min_sample_rate_hz) + " Hz" : "none";
  };
  if (rates.tuned) {
    out += "  lowest sample rate meeting every spec: " + rate(*rates.tuned) +
           (rates.baseline ? " (spec's own: " + rate(*rates.baseline) + ")" : "") + "\n    " +
           rates.tuned->reason + "\n";
  }
  return out;
}

}  // namespace tsm
