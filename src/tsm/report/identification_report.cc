#include "tsm/report/identification_report.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>

#include "tsm/common/error.h"
#include "tsm/io/atomic_file.h"
#include "tsm/json/json_text.h"
#include "tsm/json/json_vec.h"
#include "tsm/report/gnuplot.h"
#include "tsm/report/html.h"
#include "tsm/report/identified_urdf.h"

namespace tsm {
namespace {

nlohmann::json StatsJson(const ResidualStatistics& s) {
  return {{"rms", ToJson(s.rms)},
          {"p99", ToJson(s.p99)},
          {"p999", ToJson(s.p999)},
          {"max", ToJson(s.max)}};
}

// The data bound no standard deviation of an unidentifiable parameter: null.
nlohmann::json StdDevJson(double v) {
  return std::isfinite(v) ? nlohmann::json(v) : nlohmann::json(nullptr);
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

// Bins of the residual histograms.
constexpr int kBins = 41;

int Cols(int n) { return n > 3 ? 2 : 1; }
int Rows(int n) { return (n + Cols(n) - 1) / Cols(n); }

// Measured, URDF and identified torque per joint over the trace.
Figure TorqueFigure(const TorqueTrace& trace) {
  const int n = static_cast<int>(trace.measured.cols());
  Figure f{"Joint torque along " + std::filesystem::path(trace.file).filename().string() +
               ": measured and predicted",
           Rows(n),
           Cols(n),
           1100,
           260 * Rows(n),
           {}};
  for (int j = 0; j < n; ++j) {
    PlotPanel p;
    p.title = "joint " + std::to_string(j + 1);
    p.xlabel = "t [s]";
    p.ylabel = "τ [N·m]";
    p.series = {{1 + 3 * j, "measured"}, {2 + 3 * j, "URDF as given"}, {3 + 3 * j, "identified"}};
    f.panels.push_back(p);
  }
  return f;
}

DataTable TorqueData(const TorqueTrace& trace) {
  DataTable d;
  for (long k = 0; k < trace.t.size(); ++k) {
    std::vector<double> row = {trace.t(k)};
    for (int j = 0; j < trace.measured.cols(); ++j) {
      row.insert(row.end(), {trace.measured(k, j), trace.urdf(k, j), trace.identified(k, j)});
    }
    d.push_back(row);
  }
  return d;
}

// Per joint a histogram (fraction of samples per bin) of both models' residuals.
std::vector<DataTable> HistogramData(const IdentificationStudy& s) {
  std::vector<DataTable> tables;
  for (int j = 0; j < s.urdf_residual.cols(); ++j) {
    const double span = std::max({s.urdf_residual.col(j).cwiseAbs().maxCoeff(),
                                  s.identified_residual.col(j).cwiseAbs().maxCoeff(), 1e-9});
    const double width = 2.0 * span / kBins;
    std::vector<double> urdf(kBins, 0.0), identified(kBins, 0.0);
    const auto bin = [&](double r) {
      return std::clamp(static_cast<int>(std::floor((r + span) / width)), 0, kBins - 1);
    };
    const long m = s.urdf_residual.rows();
    for (long k = 0; k < m; ++k) {
      urdf[bin(s.urdf_residual(k, j))] += 1.0 / m;
      identified[bin(s.identified_residual(k, j))] += 1.0 / m;
    }
    DataTable t;
    for (int b = 0; b < kBins; ++b)
      t.push_back({-span + (b + 0.5) * width, urdf[b], identified[b]});
    tables.push_back(t);
  }
  return tables;
}

Figure HistogramFigure(int n, const std::string& logs) {
  Figure f{"Torque residual τ_measured − τ_model on the " + logs + " logs",
           Rows(n),
           Cols(n),
           1100,
           240 * Rows(n),
           {}};
  for (int j = 0; j < n; ++j) {
    PlotPanel p;
    p.title = "joint " + std::to_string(j + 1);
    p.xlabel = "residual [N·m]";
    p.ylabel = "fraction of samples";
    p.steps = true;
    p.table = j;
    p.series = {{1, "URDF as given"}, {2, "identified"}};
    f.panels.push_back(p);
  }
  return f;
}

std::string ResidualTable(const IdentificationStudy& s) {
  const int n = s.result.chain.n;
  std::vector<std::string> head = {"model", "logs", "statistic"};
  for (int j = 0; j < n; ++j) head.push_back("joint " + std::to_string(j + 1));
  std::string out = "<table>\n" + html::Row(head, "th");
  for (const ModelResidual& m : s.residuals) {
    const std::pair<const char*, const Vec*> stats[] = {
        {"RMS", &m.stats.rms}, {"99th percentile", &m.stats.p99}, {"max", &m.stats.max}};
    for (const auto& [name, v] : stats) {
      std::vector<std::string> row = {m.model, m.logs, name};
      for (int j = 0; j < n; ++j) row.push_back(html::Num((*v)(j)));
      out += html::Row(row);
    }
  }
  return out + "</table>\n";
}

std::string ParameterTable(const IdentificationResult& r) {
  std::string out =
      "<p>std. dev. (data alone): what the logs say of the estimate (— where they bound "
      "nothing). Prior share: the URDF's part of the estimate's variance, from 0 (the logs "
      "set the value) to 1 (the value is the URDF's, whose error no std. dev. holds, even for "
      "a parameter identifiable as part of a combination).</p>\n<table>\n" +
      html::Row({"parameter", html::Text("unit"), "URDF", "identified", "std. dev. (data alone)",
                 "prior share", "identifiable"},
                "th");
  for (const ParameterEstimate& p : r.parameters) {
    const std::string std_dev = std::isfinite(p.std_dev) ? html::Num(p.std_dev) : "—";
    out += html::Row({html::Escape(p.name), html::Text(html::Escape(p.unit)), html::Num(p.prior),
                      html::Num(p.estimate), std_dev, html::Num(p.prior_share),
                      p.identifiable ? "yes" : "no"});
  }
  return out + "</table>\n";
}

std::string IdentificationHtml(const IdentificationSpec& spec, const IdentificationStudy& s,
                               const std::string& torque_svg, const std::string& histogram_svg) {
  const IdentificationResult& r = s.result;
  std::string page = html::Head("Identification of " + spec.name);
  page += "<h1>Identification of " + html::Escape(spec.name) + "</h1>\n";
  char line[512];
  std::snprintf(line, sizeof line,
                "<p>%d base parameters of %zu estimated; condition number of the scaled base "
                "regressor %s (the excitation's quality: lower is better). Refinement to "
                "physically consistent bodies: %s.</p>\n",
                r.rank, r.parameters.size(), html::Num(r.condition_number).c_str(),
                r.refined ? "done" : "not done or not usable");
  page += line;
  if (!r.unidentifiable.empty()) {
    page +=
        "<p>Not identifiable from these logs (their values come from the URDF through the "
        "prior and from physical consistency): ";
    for (size_t i = 0; i < r.unidentifiable.size(); ++i) {
      page += (i ? ", " : "") + html::Escape(r.unidentifiable[i]);
    }
    page += ".</p>\n";
  }
  page +=
      "<h2>Torque residual [N·m]</h2>\n<p><em>linear</em> is the least-squares estimate "
      "before the refinement (the best fit, not necessarily rigid bodies); "
      "<em>identified</em> is the model written to identified.urdf.</p>\n" +
      ResidualTable(s);
  if (!torque_svg.empty()) page += html::InlineSvg(torque_svg);
  if (!histogram_svg.empty()) page += html::InlineSvg(histogram_svg);
  page += "<h2>Parameters</h2>\n" + ParameterTable(r);
  page += "</body></html>\n";
  return page;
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
                          {"std_dev", StdDevJson(p.std_dev)},
                          {"prior_share", p.prior_share},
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
  const std::string& statistic = spec.bound.statistic;
  const Vec& value = statistic == "max"    ? source.stats.max
                     : statistic == "p999" ? source.stats.p999
                                           : source.stats.p99;
  const char* what = statistic == "max"    ? "the largest torque residual"
                     : statistic == "p999" ? "the 99.9th percentile of the torque residual"
                                           : "the 99th percentile of the torque residual";
  return {{"nominal", nominal},
          {"disturbance",
           {{"level", "torque"},
            {"bound", ToJson(spec.bound.margin * value)},
            {"model_error_bound", ToJson(Vec::Zero(r.chain.n))}}},
          {"note", "bound = " + FormatValue(spec.bound.margin) + " x " + what +
                       " of the identified model on the " + source.logs +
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
  std::string torque_svg, histogram_svg;
  if (GnuplotAvailable()) {
    torque_svg = dir + "/torque.svg";
    RenderSvg(TorqueFigure(study.trace), TorqueData(study.trace), torque_svg);
    histogram_svg = dir + "/residuals.svg";
    RenderSvg(HistogramFigure(study.result.chain.n,
                              study.validate.empty() ? "identification" : "validation"),
              HistogramData(study), histogram_svg);
  }
  WriteFileAtomically(dir + "/report.html",
                      IdentificationHtml(spec, study, torque_svg, histogram_svg));
}

}  // namespace tsm
