#include "tsm/report/excitation_report.h"

#include <cmath>
#include <cstdio>

#include "tsm/io/atomic_file.h"
#include "tsm/json/json_text.h"
#include "tsm/json/json_vec.h"

namespace tsm {
namespace {

// Rows of an n × L matrix as JSON arrays (one per joint).
nlohmann::json RowsJson(const Eigen::MatrixXd& m) {
  nlohmann::json rows = nlohmann::json::array();
  for (long j = 0; j < m.rows(); ++j) {
    rows.push_back(std::vector<double>(m.cols()));
    for (long l = 0; l < m.cols(); ++l) rows.back()[static_cast<size_t>(l)] = m(j, l);
  }
  return rows;
}

// Per joint: the value, or null where it is infinite (an unlimited joint's limit).
nlohmann::json FiniteOrNull(const Vec& v) {
  nlohmann::json out = nlohmann::json::array();
  for (int j = 0; j < v.size(); ++j) {
    out.push_back(std::isfinite(v(j)) ? nlohmann::json(v(j)) : nlohmann::json(nullptr));
  }
  return out;
}

}  // namespace

nlohmann::json ExcitationReference(const FourierTrajectory& trajectory) {
  nlohmann::json terms = nlohmann::json::array();
  for (const SinusoidTerm& t : trajectory.SinusoidTerms()) {
    terms.push_back({{"amplitude", ToJson(t.amplitude)},
                     {"omega", ToJson(t.omega)},
                     {"phase", ToJson(t.phase)}});
  }
  return {{"type", "sinusoids"}, {"offset", ToJson(trajectory.q0)}, {"terms", terms}};
}

nlohmann::json ExcitationJson(const ExcitationSpec& spec, const ExcitationResult& result) {
  const FourierTrajectory& f = result.trajectory;
  const ExcitationPeaks& p = result.peaks;
  const ExcitationLimits& limits = spec.limits;
  const Vec abs_q = p.q_min.cwiseAbs().cwiseMax(p.q_max.cwiseAbs());
  Vec q(f.joints()), qdot(f.joints()), qddot(f.joints());
  f.Evaluate(0.0, q, qdot, qddot);
  nlohmann::json names = nlohmann::json::array();
  for (const JointInfo& j : spec.model->joints()) names.push_back(j.name);
  return {
      {"spec", spec.resolved},
      {"series",
       "q_j(t) = q0_j + sum_l [a_jl/(omega_f l) sin(omega_f l t) - b_jl/(omega_f l) cos(omega_f "
       "l t)], l = 1..harmonics (Swevers et al., IEEE T-RA 13(5), 1997)"},
      {"period", f.period()},
      {"omega_f", f.omega},
      {"frequency_hz", 1.0 / f.period()},
      {"harmonics", f.harmonics()},
      {"joints", names},
      {"q0", ToJson(f.q0)},
      {"coefficients", {{"a", RowsJson(f.a)}, {"b", RowsJson(f.b)}, {"unit", "rad/s"}}},
      {"condition_number", result.condition_number},
      {"start_condition_number", result.start_condition_number},
      {"design_points", spec.options.design_points},
      {"base_parameters", result.rank},
      {"base_columns", result.base_parameters},
      {"peaks",
       {{"q_min", ToJson(p.q_min)},
        {"q_max", ToJson(p.q_max)},
        {"abs_q", ToJson(abs_q)},
        {"abs_qdot", ToJson(p.qdot)},
        {"abs_qddot", ToJson(p.qddot)},
        {"instants_per_period", 10 * spec.options.design_points}}},
      {"limits",
       {{"lower", FiniteOrNull(limits.lower)},
        {"upper", FiniteOrNull(limits.upper)},
        {"position_margin", limits.position_margin},
        {"velocity", ToJson(limits.velocity)},
        {"acceleration", ToJson(limits.acceleration)}}},
      {"initial_state", {{"q", ToJson(q)}, {"qdot", ToJson(qdot)}}},
      {"seed", result.seed},
      {"evaluations", result.evaluations},
      {"search", {{"global", result.global_termination}, {"local", result.local_termination}}}};
}

std::string ExcitationCsv(const FourierTrajectory& trajectory, double rate_hz) {
  const int n = trajectory.joints();
  std::string out = "t";
  for (const char* name : {"q", "qdot", "qddot"}) {
    for (int j = 1; j <= n; ++j) out += std::string(",") + name + std::to_string(j);
  }
  out += "\n";
  const double period = trajectory.period();
  Vec q, qdot, qddot;
  char buf[32];
  const auto row = [&](double t) {
    trajectory.Evaluate(t, q, qdot, qddot);
    std::snprintf(buf, sizeof buf, "%.9g", t);
    out += buf;
    for (const Vec* v : {&q, &qdot, &qddot}) {
      for (int j = 0; j < n; ++j) {
        std::snprintf(buf, sizeof buf, ",%.10g", (*v)(j));
        out += buf;
      }
    }
    out += "\n";
  };
  // k / rate_hz below the period (within rounding of it counts as the period itself).
  for (long k = 0;; ++k) {
    const double t = k / rate_hz;
    if (t >= period * (1.0 - 1e-12)) break;
    row(t);
  }
  row(period);
  return out;
}

std::string FormatExcitationSummary(const ExcitationSpec& spec, const ExcitationResult& result) {
  const FourierTrajectory& f = result.trajectory;
  const ExcitationPeaks& p = result.peaks;
  std::string out;
  char line[256];
  std::snprintf(line, sizeof line,
                "condition number %.1f (random start %.1f); base parameters: %d; %d harmonics, "
                "period %g s; %d evaluations, seed %llu\n",
                result.condition_number, result.start_condition_number, result.rank, f.harmonics(),
                f.period(), result.evaluations, static_cast<unsigned long long>(result.seed));
  out += line;
  out += "joint      q range [rad]         |qdot| / limit [rad/s]   |qddot| / limit [rad/s^2]\n";
  for (int j = 0; j < f.joints(); ++j) {
    std::snprintf(line, sizeof line, "  %d  %9.4f .. %-9.4f   %8.4f / %-8.4f      %9.4f / %-9.4f\n",
                  j + 1, p.q_min(j), p.q_max(j), p.qdot(j), spec.limits.velocity(j), p.qddot(j),
                  spec.limits.acceleration(j));
    out += line;
  }
  return out;
}

void WriteExcitationReport(const std::string& dir, const ExcitationSpec& spec,
                           const ExcitationResult& result) {
  MakeOutputFolder(dir);
  WriteFileAtomically(dir + "/excitation.csv", ExcitationCsv(result.trajectory, spec.rate_hz));
  WriteFileAtomically(dir + "/excitation.json", JsonText(ExcitationJson(spec, result), 2) + "\n");
  WriteFileAtomically(dir + "/reference.json",
                      JsonText(ExcitationReference(result.trajectory), 2) + "\n");
}

}  // namespace tsm
