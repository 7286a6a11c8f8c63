#include "tsm/report/robust_report.h"

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <sstream>

#include "tsm/common/format.h"
#include "tsm/io/atomic_file.h"
#include "tsm/report/gnuplot.h"
#include "tsm/report/robust_figures.h"
#include "tsm/report/robust_summary.h"

namespace tsm {
namespace {

std::string Escape(const std::string& s) {
  std::string out;
  for (char c : s) {
    switch (c) {
      case '&':
        out += "&amp;";
        break;
      case '<':
        out += "&lt;";
        break;
      case '>':
        out += "&gt;";
        break;
      case '"':
        out += "&quot;";
        break;
      default:
        out += c;
    }
  }
  return out;
}

std::string Num(const nlohmann::json& j) {
  return j.is_null() ? "&infin;" : Escape(FormatShort(j.get<double>()));
}

std::string Percent(double x) { return FormatShort(100.0 * x) + "&nbsp;%"; }

std::string Interval(const nlohmann::json& s) {
  return Percent(s.at("rate").get<double>()) + " <small>[" +
         Percent(s.at("wilson95")[0].get<double>()) + ", " +
         Percent(s.at("wilson95")[1].get<double>()) + "]</small>";
}

/// "a / b" over the joints of a percentile entry.
std::string PerJoint(const nlohmann::json& per_joint, const char* key) {
  std::string out;
  for (size_t j = 0; j < per_joint.size(); ++j) out += (j ? " / " : "") + Num(per_joint[j].at(key));
  return out;
}

std::string InlineSvg(const std::string& path) {
  std::ifstream in(path);
  std::stringstream s;
  s << in.rdbuf();
  std::string svg = s.str();
  const size_t start = svg.find("<svg");
  return start == std::string::npos ? "" : "<div class=\"fig\">" + svg.substr(start) + "</div>\n";
}

std::string Row(const std::vector<std::string>& cells, const char* tag = "td") {
  std::string out = "<tr>";
  for (const std::string& c : cells) out += std::string("<") + tag + ">" + c + "</" + tag + ">";
  return out + "</tr>\n";
}

std::string ComparisonTable(const nlohmann::json& summary) {
  std::string out =
      "<table>\n" + Row({"variant", "meets the specs [95 % Wilson]", "per joint",
                         "p95 settle |q err| [s]", "p95 peak |tau| [N m]", "p95 chattering [N m/s]",
                         "p99 final |q err| [rad]", "analytic violations"},
                        "th");
  for (const nlohmann::json& v : summary.at("variants")) {
    std::string joints;
    for (const nlohmann::json& s : v.at("success").at("joints")) {
      joints += (joints.empty() ? "" : " / ") + Percent(s.at("rate").get<double>());
    }
    const nlohmann::json& p = v.at("percentiles");
    const nlohmann::json& a = v.at("analytic_check");
    out +=
        Row({Escape(v.at("label").get<std::string>()), Interval(v.at("success").at("overall")),
             joints, PerJoint(p.at("settle_time_q"), "p95"), PerJoint(p.at("peak_torque"), "p95"),
             PerJoint(p.at("chattering_index"), "p95"), PerJoint(p.at("final_abs_q_error"), "p99"),
             a.is_null() ? "n/a (no bound for this law)"
                         : std::to_string(a.at("violation_count").get<std::int64_t>()) + " of " +
                               std::to_string(a.at("within_bound").get<std::int64_t>())});
  }
  return out + "</table>\n";
}

std::string PercentileTable(const nlohmann::json& p) {
  std::string out = "<table>\n" + Row({"metric", "joint", "p5", "p50", "p95", "p99", "max"}, "th");
  for (const auto& [name, joints] : p.items()) {
    for (size_t j = 0; j < joints.size(); ++j) {
      const nlohmann::json& q = joints[j];
      out += Row({Escape(name), std::to_string(j + 1), Num(q.at("p5")), Num(q.at("p50")),
                  Num(q.at("p95")), Num(q.at("p99")), Num(q.at("max"))});
    }
  }
  return out + "</table>\n";
}

std::string AnalyticSection(const nlohmann::json& a) {
  if (a.is_null())
    return "<p>No analytic bound for this law (eqs. 33&ndash;42 are for law 45).</p>\n";
  std::string out =
      "<p>The guarantee |s| &le; &Delta; (eq. 33) and |q&#771;| &le; "
      "(&beta;/(&beta;&minus;&eta;3)+1)&Delta; (eq. 42) "
      "is checked on the final window of every completed sample whose realized lumped disturbance "
      "|q&#776; &minus; M0<sup>&minus;1</sup>(&tau; &minus; C0 q&#775; &minus; G0)| stayed within "
      "d&#772; = " +
      Escape(a.at("d_bar").dump()) + " on every joint: <b>" +
      std::to_string(a.at("within_bound").get<std::int64_t>()) + "</b> samples, <b>" +
      std::to_string(a.at("violation_count").get<std::int64_t>()) +
      "</b> of them violate it. The |q&#771;| bound is ultimate; it is checked on joints whose "
      "settling "
      "estimate "
      "(eqs. 10 + 8, worst corner of the initial-state box: " +
      Escape(a.at("settling_estimate").dump()) + " s) ends before the final window starts (" +
      Escape(FormatShort(a.at("final_window_start").get<double>())) +
      " s): " + Escape(a.at("q_bound_checked").dump()) +
      ". For sampled implementations the bound is a continuous-time result; "
      "a violation there measures the effect of sampling and noise.</p>\n";
  out += "<table>\n" + Row({"joint", "final |s|/&Delta; p50", "p95", "max",
                            "final |q err|/bound p50", "p95", "max"},
                           "th");
  const nlohmann::json& t = a.at("tightness");
  for (size_t j = 0; j < t.size(); ++j) {
    const nlohmann::json& s = t[j].at("final_abs_s_over_delta");
    const nlohmann::json& q = t[j].at("final_abs_q_error_over_bound");
    auto get = [](const nlohmann::json& o, const char* k) {
      return o.contains(k) ? Num(o.at(k)) : "&ndash;";
    };
    out += Row({std::to_string(j + 1), get(s, "p50"), get(s, "p95"), get(s, "max"), get(q, "p50"),
                get(q, "p95"), get(q, "max")});
  }
  out += "</table>\n";
  const nlohmann::json& v = a.at("violations");
  if (!v.empty()) {
    out +=
        "<p class=\"flag\">Flagged samples (a violated bound or a simulation error, either way a "
        "finding):</p>\n<table>\n" +
        Row({"sample", "joint", "final |s|", "&Delta;", "final |q err|", "q bound", "max lumped d"},
            "th");
    for (size_t i = 0; i < v.size() && i < 50; ++i) {
      out += Row({std::to_string(v[i].at("index").get<std::uint64_t>()),
                  std::to_string(v[i].at("joint").get<int>() + 1), Num(v[i].at("final_abs_s")),
                  Num(v[i].at("delta")), Num(v[i].at("final_abs_q_error")),
                  Num(v[i].at("q_error_bound")), Num(v[i].at("max_lumped_disturbance"))});
    }
    out += "</table>\n";
  }
  return out;
}

std::string WorstTable(const nlohmann::json& worst) {
  std::string out =
      "<table>\n" +
      Row({"sample", "max final error / spec", "status", "disturbance", "link factors"}, "th");
  for (const nlohmann::json& w : worst) {
    out += Row({std::to_string(w.at("index").get<std::uint64_t>()), Num(w.at("spec_ratio")),
                Escape(w.at("status").get<std::string>()),
                Escape(w.at("sample").at("family").get<std::string>()),
                Escape(w.at("sample").at("link_factors").dump())});
  }
  return out + "</table>\n";
}

constexpr const char* kStyle =
    "body{font-family:Helvetica,Arial,sans-serif;max-width:1200px;margin:2em auto;color:#222}"
    "table{border-collapse:collapse;margin:0.5em 0 1.5em}td,th{border:1px solid #ccc;padding:3px "
    "8px;"
    "text-align:right}th{background:#f0f0f0}td:first-child{text-align:left}.flag{color:#b00;font-"
    "weight:bold}"
    ".fig svg{max-width:100%;height:auto}pre{background:#f7f7f7;padding:1em;overflow-x:auto}";

}  // namespace

std::string RobustReportHtml(const nlohmann::json& summary, const std::string& dir,
                             const std::vector<std::string>& figures) {
  const nlohmann::json& config = summary.at("config");
  const std::string spec = Escape(summary.at("spec").get<std::string>());
  std::string html =
      "<!DOCTYPE html>\n<html lang=\"en\"><head><meta charset=\"utf-8\"><title>Robustness of " +
      spec + "</title><style>" + kStyle + "</style></head><body>\n";
  html += "<h1>Robustness of " + spec + "</h1>\n<p>" +
          std::to_string(summary.at("samples").get<std::uint64_t>()) +
          " Monte-Carlo samples, seed " + std::to_string(summary.at("seed").get<std::uint64_t>()) +
          ", tsm-tune " + Escape(summary.at("version").get<std::string>()) +
          (summary.contains("shard") ? ", shard " + Escape(summary.at("shard").get<std::string>())
                                     : "") +
          ". Every variant runs on the same samples (common random numbers). A sample meets the "
          "specs when its "
          "run completes and every joint meets them (" +
          Escape(config.at("specs").dump()) +
          "). Any sample can be replayed alone with "
          "<code>tsm-tune robust SPEC --replay INDEX</code>.</p>\n";
  html += "<h2>Comparison</h2>\n" + ComparisonTable(summary);
  const nlohmann::json& variants = summary.at("variants");
  for (size_t v = 0; v < variants.size(); ++v) {
    const nlohmann::json& s = variants[v];
    html += "<h2>" + Escape(s.at("label").get<std::string>()) +
            "</h2>\n<p>Statuses: " + Escape(s.at("statuses").dump()) + "</p>\n";
    const std::string envelope = "envelopes_" + std::to_string(v + 1) + ".svg";
    if (std::find(figures.begin(), figures.end(), envelope) != figures.end()) {
      html += InlineSvg((std::filesystem::path(dir) / envelope).string());
    }
    html += "<h3>Percentiles</h3>\n" + PercentileTable(s.at("percentiles"));
    html += "<h3>Analytic guarantee</h3>\n" + AnalyticSection(s.at("analytic_check"));
    html += "<h3>Worst samples</h3>\n" + WorstTable(s.at("worst"));
  }
  if (std::find(figures.begin(), figures.end(), "ecdf.svg") != figures.end()) {
    html +=
        "<h2>Distributions</h2>\n" + InlineSvg((std::filesystem::path(dir) / "ecdf.svg").string());
  } else {
    html += "<p>Figures were not drawn (gnuplot not found or no samples).</p>\n";
  }
  html += "<h2>Configuration</h2>\n<pre>" + Escape(config.dump(2)) + "</pre>\n</body></html>\n";
  return html;
}

nlohmann::json WriteRobustReport(const std::string& dir, const CheckpointContent& content,
                                 const Shard& shard) {
  const nlohmann::json& config = content.header.at("config");
  const nlohmann::json summary = RobustSummaryJson(config, content.records, shard);
  WriteFileAtomically((std::filesystem::path(dir) / "summary.json").string(),
                      summary.dump(2) + "\n");
  std::vector<std::string> figures;
  if (GnuplotAvailable()) figures = RenderRobustFigures(dir, config, content.records);
  WriteFileAtomically((std::filesystem::path(dir) / "report.html").string(),
                      RobustReportHtml(summary, dir, figures));
  return summary;
}

}  // namespace tsm
