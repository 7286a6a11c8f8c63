#include "tsm/report/rate_report.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <limits>
#include <map>

#include "tsm/io/atomic_file.h"
#include "tsm/io/joint_metrics_json.h"
#include "tsm/json/json_text.h"
#include "tsm/json/json_vec.h"
#include "tsm/report/analysis_report.h"
#include "tsm/report/certificate_report.h"
#include "tsm/report/gnuplot.h"
#include "tsm/report/html.h"
#include "tsm/report/text_table.h"
#include "tsm/sim/metric_table.h"
#include "tsm/spec/gains_spec.h"

namespace tsm {
namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();
constexpr Metric kQ = Metric::kFinalAbsQError, kQdot = Metric::kFinalAbsQdotError,
                 kS = Metric::kFinalAbsS;

// Per joint, the worst value over the scenarios of one rate of each metric
// the table shows here; a run that ended early counts +inf for a metric it
// does not bound (sim/metric_table.h).
class Worst {
 public:
  explicit Worst(const RatePoint& p) {
    const std::vector<ScenarioOutcome>& sc = p.evaluation.scenarios;
    const size_t n = sc.empty() ? 0 : sc.front().joints.size();
    for (Metric m : MetricsShown(kInRateWorst)) {
      std::vector<double>& w = values_[m];
      w.assign(n, 0.0);
      for (const ScenarioOutcome& s : sc) {
        for (size_t j = 0; j < n; ++j) {
          const bool valid = s.ok || Info(m).bounded_during_run;
          w[j] = std::max(w[j], valid ? ValueOr(m, s.joints[j], kInf) : kInf);
        }
      }
    }
  }
  const std::vector<double>& operator[](Metric m) const { return values_.at(m); }
  const std::map<Metric, std::vector<double>>& all() const { return values_; }

 private:
  std::map<Metric, std::vector<double>> values_;
};

// The continuous-time bounds per joint: Δ (33), the q̃̇ bound (41), the q̃ bound (42).
struct Bounds {
  std::vector<double> delta, qdot, q;
};

std::optional<Bounds> BoundsOf(const RateReportContext& c) {
  if (!c.bounds) return std::nullopt;
  Bounds b;
  for (const JointAnalysis& j : c.bounds->joints) {
    b.delta.push_back(j.bounds.delta);
    b.qdot.push_back(j.bounds.qdot_error_bound);
    b.q.push_back(j.bounds.q_error_bound);
  }
  return b;
}

nlohmann::json Numbers(const std::vector<double>& v) {
  nlohmann::json out = nlohmann::json::array();
  for (double x : v) out.push_back(std::isfinite(x) ? nlohmann::json(x) : nlohmann::json(nullptr));
  return out;
}

std::vector<double> Ratio(const std::vector<double>& a, const std::vector<double>& b) {
  std::vector<double> r(a.size());
  for (size_t j = 0; j < a.size(); ++j) r[j] = a[j] / b[j];
  return r;
}

nlohmann::json PointJson(const RatePoint& p, const std::optional<Bounds>& bounds, const char* from,
                         const Vec& q_error, const Vec& qdot_error) {
  nlohmann::json scenarios = nlohmann::json::array();
  for (const ScenarioOutcome& s : p.evaluation.scenarios) {
    nlohmann::json joints = nlohmann::json::array();
    for (const JointMetrics& m : s.joints) joints.push_back(ToJson(m));
    scenarios.push_back({{"scenario", s.scenario},
                         {"status", s.status},
                         {"meets_specs", s.meets_specs},
                         {"joints", joints}});
  }
  const Worst w(p);
  nlohmann::json worst = nlohmann::json::object();
  for (const auto& [m, v] : w.all()) worst[std::string(Info(m).name)] = Numbers(v);
  if (bounds) {
    worst["final_abs_q_error_over_bound"] = Numbers(Ratio(w[kQ], bounds->q));
    worst["final_abs_qdot_error_over_bound"] = Numbers(Ratio(w[kQdot], bounds->qdot));
    worst["final_abs_s_over_delta"] = Numbers(Ratio(w[kS], bounds->delta));
  }
  nlohmann::json out = {{"rate_hz", p.rate_hz ? nlohmann::json(*p.rate_hz) : nullptr},
                        {"meets_specs", p.meets_specs()},
                        {"violated", p.violated},
                        {"worst", worst},
                        {"scenarios", scenarios}};
  if (p.certificate) out["certified"] = ToJson(*p.certificate, q_error, qdot_error);
  if (from) out["from"] = from;
  return out;
}

// The sampled points, list and bisection, by rate.
std::vector<std::pair<const RatePoint*, const char*>> ByRate(const RateSweep& s) {
  std::vector<std::pair<const RatePoint*, const char*>> out;
  for (const RatePoint& p : s.rates) out.push_back({&p, "list"});
  for (const RatePoint& p : s.bisection) out.push_back({&p, "bisection"});
  std::stable_sort(out.begin(), out.end(), [](const auto& a, const auto& b) {
    return *a.first->rate_hz < *b.first->rate_hz;
  });
  return out;
}

double Max(const std::vector<double>& v) {
  return v.empty() ? 0.0 : *std::max_element(v.begin(), v.end());
}

// The certified |q̃| over its spec, worst joint, of a sampled point.
std::string CertifiedCell(const RatePoint& p, const Vec& q_error,
                          std::string (*format)(double) = FormatNumber) {
  if (!p.certificate) return "—";
  const std::optional<double> r = CertifiedQRatio(*p.certificate, q_error);
  return r ? format(*r) : "none";
}

std::string TableLine(const std::string& label, const RatePoint& p, const std::optional<Bounds>& b,
                      const Vec& q_error) {
  const Worst w(p);
  char buf[256];
  std::snprintf(buf, sizeof buf, "%-12s %-5s %11s %11s %11s %11s %11s %11s %11s\n", label.c_str(),
                p.meets_specs() ? "yes" : "no", FormatNumber(Max(w[Metric::kSettleTime])).c_str(),
                FormatNumber(b ? Max(Ratio(w[kQ], b->q)) : Max(w[kQ])).c_str(),
                FormatNumber(b ? Max(Ratio(w[kQdot], b->qdot)) : Max(w[kQdot])).c_str(),
                FormatNumber(b ? Max(Ratio(w[kS], b->delta)) : Max(w[kS])).c_str(),
                FormatNumber(Max(w[Metric::kPeakTorque])).c_str(),
                FormatNumber(Max(w[Metric::kChatteringIndex])).c_str(),
                CertifiedCell(p, q_error).c_str());
  return buf;
}

std::string RateLabel(const RatePoint& p) {
  return p.rate_hz ? FormatNumber(*p.rate_hz) : std::string("continuous");
}

std::string Answer(const RateSweep& s) {
  return "lowest sample rate meeting every spec on every scenario: " +
         (s.min_sample_rate_hz ? FormatNumber(*s.min_sample_rate_hz) + " Hz"
                               : std::string("none")) +
         "\n  " + s.reason + "\nlowest sample rate whose certified bound meets the specs: " +
         (s.min_certified_rate_hz ? FormatNumber(*s.min_certified_rate_hz) + " Hz"
                                  : std::string("none")) +
         "\n  " + s.certified_reason + "\n";
}

// The answer with its line breaks kept.
std::string AnswerHtml(const RateSweep& s) {
  std::string out;
  for (char ch : html::Escape(Answer(s)))
    out += ch == '\n' ? std::string("<br>\n") : std::string(1, ch);
  return out;
}

// Columns: rate, then per joint chattering, |q̃|, |q̃̇|, |s| (worst scenario).
DataTable FigureData(const RateSweep& s, int n) {
  DataTable t;
  for (const auto& [p, from] : ByRate(s)) {
    const Worst w(*p);
    std::vector<double> row{*p->rate_hz};
    for (const std::vector<double>* v : {&w[Metric::kChatteringIndex], &w[kQ], &w[kQdot], &w[kS]}) {
      for (int j = 0; j < n; ++j) row.push_back((*v)[j]);
    }
    t.push_back(row);
  }
  return t;
}

Figure RateFigure(const RateReportContext& c, const std::optional<Bounds>& b, int n) {
  Figure f;
  f.title = "Sample rate sweep of " + c.spec + " (worst scenario per joint)";
  f.rows = 2;
  f.cols = 2;
  const char* titles[] = {"chattering index", "final |q~|", "final |q~dot|", "final |s|"};
  const char* units[] = {"[N m/s]", "[rad]", "[rad/s]", ""};
  for (int k = 0; k < 4; ++k) {
    PlotPanel p;
    p.title = titles[k];
    p.xlabel = "sample rate [Hz]";
    p.ylabel = std::string(titles[k]) + " " + units[k];
    p.log_x = p.log_y = true;
    for (int j = 0; j < n; ++j)
      p.series.push_back({1 + k * n + j, "joint " + std::to_string(j + 1)});
    for (int j = 0; j < n; ++j) {
      if (k == 1) p.hlines.push_back(c.q_error(j));
      if (k == 2) p.hlines.push_back(c.qdot_error(j));
      if (k == 3 && b) p.hlines.push_back(b->delta[j]);
    }
    f.panels.push_back(p);
  }
  return f;
}

std::string HtmlTable(const RateSweep& s, const std::optional<Bounds>& b, const Vec& q_error) {
  using html::Num;
  using html::Row;
  std::string out =
      "<table>\n" +
      Row({"sample rate [Hz]", "specs met", "settle time [s]",
           b ? "final |q̃| / eq. (42)" : "final |q̃| [rad]",
           b ? "final |q̃̇| / eq. (41)" : "final |q̃̇| [rad/s]", b ? "final |s| / Δ (33)" : "final |s|",
           "certified |q̃| / spec", "peak |τ| [N·m]", "chattering [N·m/s]", html::Text("violated")},
          "th");
  auto line = [&](const RatePoint& p, const std::string& label) {
    const Worst w(p);
    std::string violated;
    for (const std::string& v : p.violated) violated += (violated.empty() ? "" : ", ") + v;
    out += Row({label, p.meets_specs() ? "yes" : "<span class=\"flag\">no</span>",
                Num(Max(w[Metric::kSettleTime])), Num(b ? Max(Ratio(w[kQ], b->q)) : Max(w[kQ])),
                Num(b ? Max(Ratio(w[kQdot], b->qdot)) : Max(w[kQdot])),
                Num(b ? Max(Ratio(w[kS], b->delta)) : Max(w[kS])), CertifiedCell(p, q_error, Num),
                Num(Max(w[Metric::kPeakTorque])), Num(Max(w[Metric::kChatteringIndex])),
                html::Text(html::Escape(violated))});
  };
  line(s.continuous, "continuous");
  for (const auto& [p, from] : ByRate(s)) {
    line(*p, html::NoWrap(html::Num(*p->rate_hz) +
                          (std::string(from) == "bisection" ? " <small>(bisection)</small>" : "")));
  }
  return out + "</table>\n";
}

std::string RateHtml(const RateReportContext& c, const RateSweep& s, const std::string& svg) {
  const std::optional<Bounds> b = BoundsOf(c);
  std::string page = html::Head("Sample rates of " + c.spec);
  page += "<h1>Sample rates of " + html::Escape(c.spec) +
          "</h1>\n<p>Gains: " + html::Escape(c.gains) + ".<br>\n" + AnswerHtml(s) +
          "</p>\n<p>Each rate runs the law sampled (zero-order hold) with the controller below on "
          "every tuning scenario, and checks every constraint the tuner's verification checks. "
          "Columns show the worst scenario and joint; the ratios compare with the "
          "continuous-time bounds, which a sampled law need not meet.</p>\n";
  for (const std::string& note : s.notes)
    page += "<p class=\"flag\">" + html::Escape(note) + "</p>\n";
  page += HtmlTable(s, b, c.q_error);
  page +=
      "<p>certified: the largest over the joints of the certified bound on |q̃| "
      "(docs/sampled_certificate.md) over its spec; at most 1 meets it, whatever the "
      "disturbance within its bound. " +
      html::Escape(s.certified_reason) + ".</p>\n";
  for (size_t j = 0; j < s.s_fit.size(); ++j) {
    if (!s.s_fit[j].rates_used) continue;
    page += "<p>Joint " + std::to_string(j + 1) +
            ": the final |s| above the continuous law's "
            "fits " +
            html::Num(s.s_fit[j].c) + "&nbsp;T<sup>" + html::Num(s.s_fit[j].p) +
            "</sup> (T in s) over " + std::to_string(s.s_fit[j].rates_used) +
            " rates: an empirical fit of these runs, not a bound.</p>\n";
  }
  if (!svg.empty()) page += html::InlineSvg(svg);
  page += "<h2>Sampled implementation</h2>\n" +
          html::JsonBlock("The <code>simulation</code> section each rate runs", c.sampled) +
          "</body></html>\n";
  return page;
}

}  // namespace

nlohmann::json ToJson(const RateReportContext& c, const RateSweep& s) {
  const std::optional<Bounds> b = BoundsOf(c);
  nlohmann::json rates = nlohmann::json::array();
  for (const auto& [p, from] : ByRate(s))
    rates.push_back(PointJson(*p, b, from, c.q_error, c.qdot_error));
  nlohmann::json out = {
      {"spec", c.spec},
      {"gains", c.gains},
      {"controller", GainsJson(c.gains_values)},
      {"min_sample_rate_hz",
       s.min_sample_rate_hz ? nlohmann::json(*s.min_sample_rate_hz) : nlohmann::json(nullptr)},
      {"reason", s.reason},
      {"notes", s.notes},
      {"tolerance", c.tolerance},
      {"sampled_implementation", c.sampled},
      {"min_certified_rate_hz", s.min_certified_rate_hz ? nlohmann::json(*s.min_certified_rate_hz)
                                                        : nlohmann::json(nullptr)},
      {"certified_reason", s.certified_reason},
      {"continuous", PointJson(s.continuous, b, nullptr, c.q_error, c.qdot_error)},
      {"rates", rates}};
  nlohmann::json fit = nlohmann::json::array();
  for (const SFit& f : s.s_fit) {
    fit.push_back(f.rates_used
                      ? nlohmann::json{{"c", f.c}, {"p", f.p}, {"rates_used", f.rates_used}}
                      : nlohmann::json{{"c", nullptr}, {"p", nullptr}, {"rates_used", 0}});
  }
  out["sampled_s_excess_fit"] = {
      {"joints", fit},
      {"note",
       "empirical: final |s| above the continuous law's ~ c T^p (T = 1/rate [s]) over the "
       "rates with an excess of at least 10 %; an estimate from these runs, not a bound"}};
  if (b) {
    out["continuous_time_bounds"] = {{"delta", Numbers(b->delta)},
                                     {"qdot_error_bound", Numbers(b->qdot)},
                                     {"q_error_bound", Numbers(b->q)},
                                     {"note", "eqs. (33), (41), (42): continuous-time guarantees"}};
  }
  return out;
}

std::string FormatRateTable(const RateReportContext& c, const RateSweep& s) {
  const std::optional<Bounds> b = BoundsOf(c);
  char head[256];
  std::snprintf(head, sizeof head, "%-12s %-5s %11s %11s %11s %11s %11s %11s %11s\n", "rate [Hz]",
                "specs", "settle [s]", b ? "|q~|/(42)" : "|q~| [rad]",
                b ? "|q~dot|/(41)" : "|q~dot|", b ? "|s|/Delta" : "|s|", "peak tau", "chattering",
                "cert/spec");
  std::string out = "sample rates of " + c.spec + " (gains: " + c.gains +
                    "; worst scenario and joint, final window)\n" + head;
  out += TableLine("continuous", s.continuous, b, c.q_error);
  for (const auto& [p, from] : ByRate(s)) {
    out +=
        TableLine(RateLabel(*p) + (std::string(from) == "bisection" ? "*" : ""), *p, b, c.q_error);
  }
  out += "(* added by the bisection)\n";
  for (size_t j = 0; j < s.s_fit.size(); ++j) {
    if (!s.s_fit[j].rates_used) continue;
    out += "joint " + std::to_string(j + 1) + ": final |s| above continuous ~ " +
           FormatNumber(s.s_fit[j].c) + " T^" + FormatNumber(s.s_fit[j].p) + " (fit over " +
           std::to_string(s.s_fit[j].rates_used) + " rates; an estimate, not a bound)\n";
  }
  for (const std::string& note : s.notes) out += "note: " + note + "\n";
  return out + Answer(s);
}

void WriteRateReport(const std::string& dir, const RateReportContext& c, const RateSweep& s) {
  const std::filesystem::path d(dir);
  WriteFileAtomically((d / "rates.json").string(), JsonText(ToJson(c, s), 2) + "\n");
  std::string svg;
  const int n = static_cast<int>(c.q_error.size());
  if (GnuplotAvailable() && !ByRate(s).empty()) {
    svg = (d / "rates.svg").string();
    RenderSvg(RateFigure(c, BoundsOf(c), n), FigureData(s, n), svg);
  }
  WriteFileAtomically((d / "rates.html").string(), RateHtml(c, s, svg));
}

}  // namespace tsm
