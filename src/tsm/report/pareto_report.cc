#include "tsm/report/pareto_report.h"

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <limits>

#include "tsm/io/atomic_file.h"
#include "tsm/json/json_text.h"
#include "tsm/json/json_vec.h"
#include "tsm/report/analysis_report.h"
#include "tsm/report/gnuplot.h"
#include "tsm/report/html.h"
#include "tsm/report/text_table.h"
#include "tsm/report/tuning_report.h"
#include "tsm/spec/gains_spec.h"

namespace tsm {
namespace {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();
// The projections' layout: at most this many panels a row.
constexpr int kPanelsPerRow = 3;
// An axis whose values span more than this ratio is drawn on a log scale.
constexpr double kLogAxisSpan = 100.0;

nlohmann::json Named(const ParetoFile& f, const Objectives& values) {
  nlohmann::json out = nlohmann::json::object();
  for (size_t i = 0; i < f.objectives.size(); ++i) out[ObjectiveName(f.objectives[i])] = values[i];
  return out;
}

nlohmann::json PointJson(const ParetoFile& f, size_t i) {
  const FrontPoint& p = f.points[i];
  nlohmann::json verification = nlohmann::json::array();
  for (const Verification& v : p.verification) {
    for (const ScenarioOutcome& s : v.evaluation.scenarios) {
      verification.push_back(ScenarioJson(s, v.options.dt));
    }
  }
  nlohmann::json out = {{"index", i},
                        {"gains", GainsJson(p.gains)},
                        {"objectives", Named(f, p.objectives)},
                        {"knee", i == f.knee},
                        {"verification", verification}};
  if (f.bounds[i]) out["bounds"] = {{"joints", ToJson(*f.bounds[i])["joints"]}};
  return out;
}

std::string Label(Metric m) { return ObjectiveName(m) + " [" + std::string(Info(m).unit) + "]"; }

// What each objective's value is: the certified bound or eq. (42) for q_error_bound.
nlohmann::json Definitions(const ParetoFile& f) {
  nlohmann::json out = nlohmann::json::object();
  for (size_t i = 0; i < f.definitions.size(); ++i)
    out[ObjectiveName(f.objectives[i])] = f.definitions[i];
  return out;
}

std::string DefinitionList(const ParetoFile& f) {
  std::string out = "<ul>\n";
  for (size_t i = 0; i < f.definitions.size(); ++i) {
    out += "<li><code>" + html::Escape(ObjectiveName(f.objectives[i])) +
           "</code>: " + html::Escape(f.definitions[i]) + "</li>\n";
  }
  return out + "</ul>\n";
}

// Columns: the k objectives of the front's points, then of the knee alone,
// then of the spec's own gains alone (a row of its own); NaN elsewhere.
DataTable FigureData(const ParetoFile& f) {
  const size_t k = f.objectives.size();
  DataTable t;
  for (size_t i = 0; i < f.points.size(); ++i) {
    std::vector<double> row(3 * k, kNaN);
    for (size_t j = 0; j < k; ++j) {
      row[j] = f.points[i].objectives[j];
      if (i == f.knee) row[k + j] = row[j];
    }
    t.push_back(row);
  }
  if (f.baseline) {
    std::vector<double> row(3 * k, kNaN);
    for (size_t j = 0; j < k; ++j) row[2 * k + j] = f.baseline->objectives[j];
    t.push_back(row);
  }
  return t;
}

// A log axis for an objective spanning more than two decades (all > 0).
bool LogAxis(const ParetoFile& f, int objective) {
  double lo = 0.0, hi = 0.0;
  for (size_t i = 0; i < f.points.size(); ++i) {
    const double v = f.points[i].objectives[static_cast<size_t>(objective)];
    lo = i ? std::min(lo, v) : v;
    hi = i ? std::max(hi, v) : v;
  }
  return lo > 0.0 && hi / lo > kLogAxisSpan;
}

Figure ProjectionFigure(const ParetoFile& f) {
  const int k = static_cast<int>(f.objectives.size());
  Figure fig;
  fig.title = "Pareto front of " + f.spec + " (" + std::to_string(f.points.size()) + " points)";
  for (int a = 0; a < k; ++a) {
    for (int b = a + 1; b < k; ++b) {
      PlotPanel p;
      p.title = ObjectiveName(f.objectives[b]) + " against " + ObjectiveName(f.objectives[a]);
      p.xlabel = Label(f.objectives[a]);
      p.ylabel = Label(f.objectives[b]);
      p.log_x = LogAxis(f, a);
      p.log_y = LogAxis(f, b);
      p.series.push_back({b, "front", a, true, 7});
      p.series.push_back({k + b, "knee", k + a, true, 9});
      if (f.baseline) p.series.push_back({2 * k + b, "spec's own gains", 2 * k + a, true, 5});
      fig.panels.push_back(p);
    }
  }
  const int panels = static_cast<int>(fig.panels.size());
  fig.cols = std::min(panels, kPanelsPerRow);
  fig.rows = (panels + fig.cols - 1) / fig.cols;
  fig.width_px = 420 * fig.cols;
  fig.height_px = 380 * fig.rows;
  return fig;
}

std::string Joints(const Vec& v) {
  std::vector<std::string> cells;
  for (int j = 0; j < v.size(); ++j) cells.push_back(html::Num(v(j)));
  return html::Joined(cells);
}

std::string FrontTable(const ParetoFile& f) {
  std::vector<std::string> head{"#"};
  for (Metric m : f.objectives) head.push_back(html::Escape(Label(m)));
  const std::vector<std::string> names = GainNames(f.law);
  for (const std::string& n : names) head.push_back(html::Escape(n));
  std::string out = "<table>\n" + html::Row(head, "th");
  for (size_t i = 0; i < f.points.size(); ++i) {
    std::vector<std::string> row{std::to_string(i) + (i == f.knee ? " <b>(knee)</b>" : "")};
    for (double v : f.points[i].objectives) row.push_back(html::Num(v));
    for (const std::string& n : names) row.push_back(Joints(f.points[i].gains.Get(n)));
    out += html::Row(row);
  }
  if (f.baseline) {
    std::vector<std::string> row{"spec's own"};
    for (double v : f.baseline->objectives) row.push_back(html::Num(v));
    for (const std::string& n : names) row.push_back(Joints(f.baseline->gains.Get(n)));
    out += html::Row(row);
  }
  return out + "</table>\n";
}

std::string BaselineSentence(const ParetoFile& f) {
  if (!f.baseline) return "The spec has no gains of its own to place on the front.";
  return std::string("The spec's own gains ") +
         (f.baseline->feasible ? "meet every constraint" : "do not meet every constraint") +
         " and are " + (f.baseline->dominated ? "" : "not ") + "dominated by the front.";
}

std::string ParetoHtml(const ParetoFile& f, const std::string& svg) {
  std::string page = html::Head("Pareto front of " + f.spec);
  page += "<h1>Pareto front of " + html::Escape(f.spec) + "</h1>\n<p>" +
          std::to_string(f.points.size()) + " verified non-dominated points (NSGA-II, seed " +
          std::to_string(f.seed) + ", " + std::to_string(f.generations) + " generations, " +
          std::to_string(f.evaluations) + " simulated candidates; " + std::to_string(f.found) +
          " on the search's front, " + std::to_string(f.failed_verification) +
          " failed the verification at the spec's step or half of it, " +
          std::to_string(f.dominated_after_verification) +
          " were dominated once verified). Every objective is the worst over the scenarios "
          "and joints, at the spec's step. Hypervolume " +
          html::Num(f.hypervolume) + " against the reference point (";
  for (size_t i = 0; i < f.reference.size(); ++i)
    page += (i ? ", " : "") + html::Num(f.reference[i]);
  page += "). The knee (point " + std::to_string(f.knee) +
          ") is the point farthest on the ideal side of the plane through the extremes, in "
          "objectives scaled to [0, 1]. " +
          html::Escape(BaselineSentence(f)) + "</p>\n" + DefinitionList(f);
  if (!svg.empty()) page += html::InlineSvg(svg);
  page += "<h2>The front</h2>\n" + FrontTable(f);
  page +=
      "<p>Pick a point as a gains file with <code>tsm-tune pick DIR --knee | --index I | "
      "--max NAME=VALUE -o GAINS.json</code>.</p>\n<h2>Tuning section</h2>\n" +
      html::JsonBlock("The resolved <code>tuning</code> section", f.tuning) + "</body></html>\n";
  return page;
}

}  // namespace

nlohmann::json ToJson(const ParetoFile& f) {
  nlohmann::json points = nlohmann::json::array();
  for (size_t i = 0; i < f.points.size(); ++i) points.push_back(PointJson(f, i));
  nlohmann::json names = nlohmann::json::array(), units = nlohmann::json::array();
  for (Metric m : f.objectives) {
    names.push_back(ObjectiveName(m));
    units.push_back(Info(m).unit);
  }
  nlohmann::json out = {
      {"spec", f.spec},
      {"law", f.law},
      {"objectives", names},
      {"units", units},
      {"definitions", Definitions(f)},
      {"points", points},
      {"knee", f.knee},
      {"hypervolume", f.hypervolume},
      {"reference_point", Named(f, f.reference)},
      {"evaluations", f.evaluations},
      {"generations", f.generations},
      {"found", f.found},
      {"failed_verification", f.failed_verification},
      {"dominated_after_verification", f.dominated_after_verification},
      {"constraints",
       "penalty: an infeasible candidate's every objective is 1e12 plus its total violation"},
      {"seed", f.seed},
      {"tuning", f.tuning},
      {"version", f.version},
  };
  if (f.baseline) {
    out["baseline"] = {{"gains", GainsJson(f.baseline->gains)},
                       {"objectives", Named(f, f.baseline->objectives)},
                       {"feasible", f.baseline->feasible},
                       {"dominated", f.baseline->dominated}};
  }
  return out;
}

std::string FormatParetoSummary(const ParetoFile& f) {
  std::string out = "Pareto front of " + f.spec + ": " + std::to_string(f.points.size()) +
                    " verified points (" + std::to_string(f.evaluations) +
                    " simulated candidates, " + std::to_string(f.failed_verification) +
                    " failed the verification)\n";
  for (size_t i = 0; i < f.definitions.size(); ++i)
    out += "  " + ObjectiveName(f.objectives[i]) + ": " + f.definitions[i] + "\n";
  out += "   #";
  for (Metric m : f.objectives) {
    char buf[64];
    std::snprintf(buf, sizeof buf, " %20s", Label(m).c_str());
    out += buf;
  }
  out += "\n";
  auto line = [&](const std::string& label, const Objectives& v) {
    char buf[64];
    std::snprintf(buf, sizeof buf, "%4s", label.c_str());
    std::string s = buf;
    for (double x : v) {
      std::snprintf(buf, sizeof buf, " %20s", FormatNumber(x).c_str());
      s += buf;
    }
    return s;
  };
  for (size_t i = 0; i < f.points.size(); ++i) {
    out += line(std::to_string(i), f.points[i].objectives) + (i == f.knee ? "  knee" : "") + "\n";
  }
  if (f.baseline) {
    out += line("spec", f.baseline->objectives) + "  the spec's own gains (" +
           (f.baseline->dominated ? "dominated" : "not dominated") + ")\n";
  }
  return out + "hypervolume " + FormatNumber(f.hypervolume) + "\n";
}

void WriteParetoReport(const std::string& dir, const ParetoFile& f) {
  const std::filesystem::path d(dir);
  WriteFileAtomically((d / "front.json").string(), JsonText(ToJson(f), 2) + "\n");
  std::string svg;
  if (GnuplotAvailable() && !f.points.empty()) {
    svg = (d / "front.svg").string();
    RenderSvg(ProjectionFigure(f), FigureData(f), svg);
  }
  WriteFileAtomically((d / "front.html").string(), ParetoHtml(f, svg));
}

}  // namespace tsm
