#include "tsm/report/robust_report.h"

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <sstream>

#include "tsm/common/format.h"
#include "tsm/io/atomic_file.h"
#include "tsm/json/json_text.h"
#include "tsm/report/gnuplot.h"
#include "tsm/report/html.h"
#include "tsm/report/robust_figures.h"
#include "tsm/report/robust_summary_report.h"
#include "tsm/study/robust_run.h"

namespace tsm {
namespace {

using html::Escape;
using html::Head;
using html::InlineSvg;
using html::kDigits;
using html::Num;
using html::Row;

constexpr size_t kFlaggedRows = 50;  // rows of a table of flagged samples

std::string Percent(double x) { return FormatDigits(100.0 * x, kDigits) + "&nbsp;%"; }

std::string RateWithInterval(const SuccessRate& s) {
  return Percent(s.rate) + " <small>[" + Percent(s.low) + ", " + Percent(s.high) + "]</small>";
}

/// "a / b" over the joints.
template <typename T, typename F>
std::string PerJoint(const std::vector<T>& joints, F&& show) {
  std::vector<std::string> cells;
  for (const T& x : joints) cells.push_back(show(x));
  return html::Joined(cells);
}

std::string Values(const std::vector<double>& v) {
  return PerJoint(v, [](double x) { return Num(x); });
}

std::string Values(const Vec& v) {
  return Values(std::vector<double>(v.data(), v.data() + v.size()));
}

/// "joints 1 and 2", "joint 2", "no joint".
std::string JointList(const std::vector<bool>& which) {
  std::vector<std::string> names;
  for (size_t j = 0; j < which.size(); ++j) {
    if (which[j]) names.push_back(std::to_string(j + 1));
  }
  if (names.empty()) return "no joint";
  std::string out = names.size() == 1 ? "joint " : "joints ";
  for (size_t k = 0; k < names.size(); ++k) {
    out += (k == 0 ? "" : k + 1 == names.size() ? " and " : ", ") + names[k];
  }
  return out;
}

/// The specs a sample must meet, in words: "|q̃| ≤ 0.001 / 0.001 rad and ...".
std::string SpecsSentence(const StudyConfig& c) {
  const AccuracySpecs& s = c.specs;
  std::string joints;
  for (int j = 0; j < c.dof; ++j) joints += (j ? " / " : "") + ("joint " + std::to_string(j + 1));
  std::string out = "|q&#771;| &le; " + Values(s.q_error) + " rad and |q&#771;&#775;| &le; " +
                    Values(s.qdot_error) + " rad/s (" + joints + ") ";
  out += s.settle_deadline ? "held from t = " + Num(*s.settle_deadline) + " s on"
                           : "over the final window, the last " + Num(c.final_window) + " s";
  if (s.peak_torque_limit)
    out += ", peak |&tau;| &le; " + Values(*s.peak_torque_limit) + " N&middot;m";
  if (s.chattering_budget) {
    out += ", chattering index &le; " + Num(*s.chattering_budget) + " N&middot;m/s";
  }
  return out;
}

/// "ok: 998, diverged: 2".
std::string Statuses(const std::map<std::string, std::int64_t>& statuses) {
  std::string out;
  for (const auto& [status, count] : statuses) {
    out += (out.empty() ? "" : ", ") + Escape(status) + ": " + std::to_string(count);
  }
  return out.empty() ? "none" : out;
}

/// "3 of 828": samples with a violation of those checked.
std::string ViolationsOf(std::int64_t violations, std::int64_t checked) {
  return std::to_string(violations) + " of " + std::to_string(checked);
}

std::string CertifiedCell(const std::optional<CertifiedCheck>& c) {
  if (!c) return "n/a (continuous)";
  return c->certified ? ViolationsOf(c->violation_count, c->within_bound) : "none (no certificate)";
}

std::string ComparisonTable(const RobustSummary& summary) {
  std::string out =
      "<table>\n" +
      Row({"variant", "meets the specs [%, 95 % Wilson]", "per joint [%]", "p95 settle |q err| [s]",
           "p95 peak |tau| [N m]", "p95 chattering [N m/s]", "p99 final |q err| [rad]",
           "analytic violations [samples]", "certified violations [samples]"},
          "th");
  for (const VariantSummary& v : summary.variants) {
    auto p = [&](const char* metric, double Percentiles::*at) {
      return PerJoint(PercentilesOf(v, metric).joints,
                      [&](const Percentiles& q) { return Num(q.*at); });
    };
    const std::optional<AnalyticCheck>& a = v.analytic_check;
    out +=
        Row({Escape(v.label), RateWithInterval(v.success),
             PerJoint(v.joint_success, [](const SuccessRate& s) { return Percent(s.rate); }),
             p("settle_time_q", &Percentiles::p95), p("peak_torque", &Percentiles::p95),
             p("chattering_index", &Percentiles::p95), p("final_abs_q_error", &Percentiles::p99),
             a ? ViolationsOf(a->violation_count, a->within_bound) : "n/a (no bound for this law)",
             CertifiedCell(v.certified_check)});
  }
  return out + "</table>\n";
}

/// Cells p5, p50, p95, p99, max (or dashes when there were no values).
std::vector<std::string> PercentileCells(const Percentiles& q) {
  if (q.empty) return std::vector<std::string>(5, "&ndash;");
  return {Num(q.p5), Num(q.p50), Num(q.p95), Num(q.p99), Num(q.max)};
}

std::string PercentileTable(const VariantSummary& v) {
  std::string out = "<table>\n" + Row({"metric [unit]", "joint", "p5 [unit]", "p50 [unit]",
                                       "p95 [unit]", "p99 [unit]", "max [unit]"},
                                      "th");
  for (const MetricPercentiles& m : v.percentiles) {
    for (size_t j = 0; j < m.joints.size(); ++j) {
      std::vector<std::string> row = {Escape(m.metric) + " [" + Escape(m.unit) + "]",
                                      std::to_string(j + 1)};
      for (std::string& c : PercentileCells(m.joints[j])) row.push_back(std::move(c));
      out += Row(row);
    }
  }
  return out + "</table>\n";
}

std::string AnalyticSection(const std::optional<AnalyticCheck>& check) {
  if (!check) return "<p>No analytic bound for this law (eqs. 33&ndash;42 are for law 45).</p>\n";
  const AnalyticCheck& a = *check;
  std::string out =
      "<p>The guarantee |s| &le; &Delta; (eq. 33) and |q&#771;| &le; "
      "(&beta;/(&beta;&minus;&eta;3)+1)&Delta; (eq. 42) "
      "is checked on the final window of every completed sample whose realized lumped disturbance "
      "|q&#776; &minus; M0<sup>&minus;1</sup>(&tau; &minus; C0 q&#775; &minus; G0)| stayed within "
      "d&#772; = " +
      Values(a.d_bar) + " rad/s&sup2; on every joint: <b>" + std::to_string(a.within_bound) +
      "</b> samples, <b>" + std::to_string(a.violation_count) +
      "</b> of them violate it. The |q&#771;| bound is ultimate: it is checked on the joints whose "
      "settling estimate (eqs. 10 + 8, worst corner of the initial-state box: " +
      Values(a.settling_estimate) + " s) ends before the final window starts at " +
      Num(a.final_window_start) + " s, here on " + JointList(a.q_bound_checked) +
      ". For sampled implementations the bound is a continuous-time result; "
      "a violation there measures the effect of sampling and noise.</p>\n";
  out += "<table>\n" + Row({"joint", "final |s|/&Delta; p50 [ratio]", "p95 [ratio]", "max [ratio]",
                            "final |q err|/bound p50 [ratio]", "p95 [ratio]", "max [ratio]"},
                           "th");
  for (size_t j = 0; j < a.tightness.size(); ++j) {
    auto cells = [](const Percentiles& q) -> std::vector<std::string> {
      if (q.empty) return {"&ndash;", "&ndash;", "&ndash;"};
      return {Num(q.p50), Num(q.p95), Num(q.max)};
    };
    std::vector<std::string> row = {std::to_string(j + 1)};
    for (const Percentiles* q :
         {&a.tightness[j].s_over_delta, &a.tightness[j].q_error_over_bound}) {
      for (std::string& c : cells(*q)) row.push_back(std::move(c));
    }
    out += Row(row);
  }
  out += "</table>\n";
  if (!a.violations.empty()) {
    out +=
        "<p class=\"flag\">Flagged samples (a violated bound or a simulation error, either way a "
        "finding):</p>\n<table>\n" +
        Row({"sample", "joint", "final |s| [rad]", "&Delta; [rad]", "final |q err| [rad]",
             "q bound [rad]", "max lumped d [rad/s&sup2;]"},
            "th");
    for (size_t i = 0; i < a.violations.size() && i < kFlaggedRows; ++i) {
      const BoundViolation& v = a.violations[i];
      out += Row({std::to_string(v.index), std::to_string(v.joint + 1), Num(v.final_abs_s),
                  Num(v.delta), Num(v.final_abs_q_error), Num(v.q_error_bound),
                  Num(v.max_lumped_disturbance)});
    }
    out += "</table>\n";
  }
  return out;
}

/// The check of the certified bound of a sampled law, after the analytic one
/// (whose samples and joints it takes); nothing for a continuous variant.
std::string CertifiedSection(const std::optional<CertifiedCheck>& check) {
  if (!check) return "";
  const CertifiedCheck& c = *check;
  std::string out = "<p><b>" + Escape(CertifiedCheckSentence(c)) + "</b>.";
  if (!c.certified) return out + "</p>\n";
  out +=
      " The ultimate bound of the sampled law, certified for the noisiest measurement the "
      "study draws: |q&#771;| &le; " +
      Values(c.q_error_bound) + " rad and |q&#771;&#775;| &le; " + Values(c.qdot_error_bound) +
      " rad/s, checked on the final window of the samples within d&#772; = " + Values(c.d_bar) +
      " rad/s&sup2;, on " + JointList(c.bound_checked) + ".</p>\n";
  if (c.violations.empty()) return out;
  out += "<p class=\"flag\">Samples outside the certified bound:</p>\n<table>\n" +
         Row({"sample", "joint", "final |q err| [rad]", "q bound [rad]", "final |qdot err| [rad/s]",
              "qdot bound [rad/s]"},
             "th");
  for (size_t i = 0; i < c.violations.size() && i < kFlaggedRows; ++i) {
    const CertifiedViolation& v = c.violations[i];
    out += Row({std::to_string(v.index), std::to_string(v.joint + 1), Num(v.final_abs_q_error),
                Num(v.q_error_bound), Num(v.final_abs_qdot_error), Num(v.qdot_error_bound)});
  }
  return out + "</table>\n";
}

/// The link factors of a drawn sample, "0.93 / 1.05".
std::string LinkFactors(const nlohmann::json& sample) {
  return Values(sample.at("link_factors").get<std::vector<double>>());
}

std::string WorstTable(const std::vector<WorstSample>& worst) {
  std::string out = "<table>\n" + Row({"sample", "max final error / spec [ratio]", "status",
                                       "disturbance", "link factors [&times;]"},
                                      "th");
  for (const WorstSample& w : worst) {
    out += Row({std::to_string(w.index), Num(w.spec_ratio), Escape(w.status),
                Escape(w.sample.at("family").get<std::string>()), LinkFactors(w.sample)});
  }
  return out + "</table>\n";
}

}  // namespace

std::string RobustReportHtml(const RobustSummary& summary, const std::string& dir,
                             const std::vector<std::string>& figures) {
  const StudyConfig& config = summary.config;
  const std::string spec = Escape(config.spec);
  std::string html = Head("Robustness of " + config.spec);
  html += "<h1>Robustness of " + spec + "</h1>\n<p>" + std::to_string(summary.samples) +
          " Monte-Carlo samples, seed " + std::to_string(config.seed) + ", tsm-tune " +
          Escape(config.version) +
          (summary.shard.n > 1 ? ", shard " + Escape(summary.shard.ToString()) : "") +
          ". Every variant runs on the same samples (common random numbers). A sample meets the "
          "specs when its run completes and every joint meets them: " +
          SpecsSentence(config) +
          ". Any sample can be replayed alone with "
          "<code>tsm-tune robust SPEC --replay INDEX</code>.</p>\n";
  html += "<h2>Comparison</h2>\n" + ComparisonTable(summary);
  for (size_t v = 0; v < summary.variants.size(); ++v) {
    const VariantSummary& s = summary.variants[v];
    html +=
        "<h2>" + Escape(s.label) + "</h2>\n<p>Runs by status: " + Statuses(s.statuses) + ".</p>\n";
    const std::string envelope = "envelopes_" + std::to_string(v + 1) + ".svg";
    if (std::find(figures.begin(), figures.end(), envelope) != figures.end()) {
      html += InlineSvg((std::filesystem::path(dir) / envelope).string());
    }
    html += "<h3>Percentiles</h3>\n" + PercentileTable(s);
    html += "<h3>Analytic guarantee</h3>\n" + AnalyticSection(s.analytic_check) +
            CertifiedSection(s.certified_check);
    html += "<h3>Worst samples</h3>\n" + WorstTable(s.worst);
  }
  if (std::find(figures.begin(), figures.end(), "ecdf.svg") != figures.end()) {
    html +=
        "<h2>Distributions</h2>\n" + InlineSvg((std::filesystem::path(dir) / "ecdf.svg").string());
  } else {
    html += "<p>Figures were not drawn (gnuplot not found or no samples).</p>\n";
  }
  html += "<h2>Configuration</h2>\n" +
          html::JsonBlock("The study as its checkpoint header records it", ToJson(config)) +
          "</body></html>\n";
  return html;
}

RobustSummary WriteRobustReport(const std::string& dir, const CheckpointContent& content,
                                const Shard& shard) {
  const RobustSummary summary = SummarizeCheckpoint(content, shard);
  const StudyConfig& config = summary.config;
  WriteFileAtomically((std::filesystem::path(dir) / "summary.json").string(),
                      JsonText(ToJson(summary), 2) + "\n");
  std::vector<std::string> figures;
  if (GnuplotAvailable()) figures = RenderRobustFigures(dir, config, content.records);
  WriteFileAtomically((std::filesystem::path(dir) / "report.html").string(),
                      RobustReportHtml(summary, dir, figures));
  return summary;
}

RobustSummary WriteMergedStudy(const std::string& dir, const MergeResult& merged) {
  MakeOutputFolder(dir);
  WriteFileAtomically(CheckpointPath(dir), CheckpointText(merged.content));
  return WriteRobustReport(dir, merged.content, Shard{});
}

}  // namespace tsm
