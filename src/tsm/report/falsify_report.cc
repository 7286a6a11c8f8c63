#include "tsm/report/falsify_report.h"

#include <algorithm>
#include <cmath>
#include <cstdio>

#include "tsm/io/atomic_file.h"
#include "tsm/io/joint_metrics_json.h"
#include "tsm/io/scenario_json.h"
#include "tsm/json/json_text.h"
#include "tsm/report/gnuplot.h"
#include "tsm/report/html.h"
#include "tsm/report/joint_panels.h"

namespace tsm {
namespace {

std::vector<double> BestSoFar(const std::vector<double>& v) {
  std::vector<double> out;
  double best = HUGE_VAL;
  for (double x : v) out.push_back(best = std::min(best, x));
  return out;
}

std::string Worst(const RunMargin& m) {
  char line[160];
  std::snprintf(line, sizeof line, "%.4g (joint %d, %s)", m.value, m.joint + 1, m.spec.c_str());
  return line;
}

int RandomViolations(const RandomComparison& c) {
  return static_cast<int>(
      std::count_if(c.margins.begin(), c.margins.end(), [](double m) { return m < 0.0; }));
}

// Rows: evaluation, best-so-far margin of the search, of the random study.
DataTable HistoryTable(const FalsifyResult& r) {
  const std::vector<double> search = BestSoFar(r.margins);
  const std::vector<double> random =
      r.random ? BestSoFar(r.random->margins) : std::vector<double>{};
  DataTable t;
  for (size_t i = 0; i < std::max(search.size(), random.size()); ++i) {
    t.push_back({static_cast<double>(i + 1), i < search.size() ? search[i] : NAN,
                 i < random.size() ? random[i] : NAN});
  }
  return t;
}

Figure HistoryFigure(bool random) {
  Figure f;
  f.title = "least margin found so far (below 0: a violation)";
  f.width_px = 900;
  f.height_px = 420;
  PlotPanel p;
  p.xlabel = "evaluations (log scale)";
  p.log_x = true;
  p.ylabel = "margin";
  p.series = {{1, "search (CMA-ES)"}};
  if (random) p.series.push_back({2, "random sampling (the robustness section's)"});
  p.hlines = {0.0};
  f.panels = {p};
  return f;
}

const char* const kSignals[] = {"|q err| [rad]", "|qdot err| [rad/s]"};

// Rows: t, then per joint |q̃|, |q̃̇| of the worst run.
DataTable WorstTable(const FalsifyResult& r) {
  DataTable t;
  for (const StepRecord& s : r.worst_run.trajectory) {
    std::vector<double> row{s.t};
    for (int j = 0; j < s.e.size(); ++j) {
      row.push_back(std::max(std::abs(s.e(j)), 1e-12));
      row.push_back(std::max(std::abs(s.edot(j)), 1e-12));
    }
    t.push_back(std::move(row));
  }
  return t;
}

Figure WorstFigure(const ProblemSpec& spec) {
  Figure f;
  f.title = "the worst case found (dashed: the spec's bands)";
  LayOutJointPanels(f, 2, spec.dof, 520, 700, [&](int k, int j) {
    PlotPanel p;
    p.title = "joint " + std::to_string(j + 1) + ": " + kSignals[k];
    p.xlabel = "t [s]";
    p.ylabel = kSignals[k];
    p.log_y = true;
    p.series = {{1 + 2 * j + k, "worst case"}};
    p.hlines = {k == 0 ? spec.q_error(j) : spec.qdot_error(j)};
    if (spec.settle_deadline) p.title += " (deadline " + html::Num(*spec.settle_deadline) + " s)";
    return p;
  });
  return f;
}

std::string MarginTable(const FalsifyResult& r) {
  std::vector<std::string> specs;
  for (const SpecMargin& m : r.worst.margin.per_joint.front()) specs.push_back(m.spec);
  std::vector<std::string> head{"joint"};
  for (const std::string& s : specs) head.push_back(html::Escape(s));
  std::string out = "<table>\n" + html::Row(head, "th");
  for (size_t j = 0; j < r.worst.margin.per_joint.size(); ++j) {
    std::vector<std::string> row{std::to_string(j + 1)};
    for (const SpecMargin& m : r.worst.margin.per_joint[j]) row.push_back(html::Num(m.value));
    out += html::Row(row);
  }
  return out + "</table>\n";
}

std::string ComparisonTable(const FalsifyResult& r) {
  std::string out =
      "<table>\n" +
      html::Row({"", "evaluations", "least margin", "joint", "spec", "violations"}, "th");
  auto row = [&](const std::string& what, int n, const RunMargin& m, int violations) {
    out += html::Row({what, std::to_string(n), html::Num(m.value), std::to_string(m.joint + 1),
                      html::Escape(m.spec), std::to_string(violations)});
  };
  row("search (CMA-ES, IPOP)", r.evaluations(), r.worst.margin, r.violations());
  if (r.random) {
    row("random sampling", r.random->samples, r.random->worst_margin, RandomViolations(*r.random));
  }
  return out + "</table>\n";
}

std::string FalsifyHtml(const ProblemSpec& spec, const FalsifyResult& r, const FalsifyOptions& o,
                        const std::string& dir, const std::string& history_svg,
                        const std::string& worst_svg) {
  std::string page = html::Head("Falsification of " + spec.name);
  page += "<h1>Falsification of " + html::Escape(spec.name) + "</h1>\n";
  page +=
      "<p>The search looked for the run that violates the specs most, over the uncertainty "
      "the spec's robustness section declares, with the disturbance family <em>" +
      ToString(o.family) + "</em> (" + std::to_string(o.segments) + " segments); seed " +
      std::to_string(o.seed) +
      ". The margin is (spec &minus; achieved) / spec, the least over joints and specs: "
      "below 0 the spec is violated. Replay the worst case with <code>tsm-tune simulate " +
      html::Escape(spec.file) + " --scenario " + html::Escape(dir) + "/worst.json</code>.</p>\n";
  page += "<h2>Search against random sampling</h2>\n" + ComparisonTable(r);
  if (!history_svg.empty()) page += html::InlineSvg(history_svg);
  page += "<h2>The worst case</h2>\n<p>Least margin " + html::Escape(Worst(r.worst.margin)) +
          ". Margins per joint and spec:</p>\n" + MarginTable(r);
  if (!worst_svg.empty()) page += html::InlineSvg(worst_svg);
  page += "<h2>Its scenario</h2>\n" +
          html::JsonBlock("The scenario file (<code>worst.json</code>)", ToJson(r.worst.scenario)) +
          "</body></html>\n";
  return page;
}

}  // namespace

nlohmann::json ToJson(const RunMargin& m) {
  nlohmann::json per_joint = nlohmann::json::array();
  for (const std::vector<SpecMargin>& joint : m.per_joint) {
    nlohmann::json j = nlohmann::json::object();
    for (const SpecMargin& s : joint) j[s.spec] = s.value;
    per_joint.push_back(j);
  }
  return {{"value", m.value}, {"joint", m.joint + 1}, {"spec", m.spec}, {"per_joint", per_joint}};
}

nlohmann::json WorstJson(const ProblemSpec& spec, const FalsifyResult& r) {
  return {{"format", "tsm-tune scenario"},
          {"version", 1},
          {"spec", spec.name},
          {"margin", ToJson(r.worst.margin)},
          {"coordinates", r.coordinates},
          {"x", r.worst.x},
          {"scenario", ToJson(r.worst.scenario)}};
}

nlohmann::json FalsifyJson(const ProblemSpec& spec, const FalsifyResult& r,
                           const FalsifyOptions& o) {
  nlohmann::json metrics = nlohmann::json::array();
  for (const JointMetrics& m : r.worst_run.joints) metrics.push_back(ToJson(m));
  nlohmann::json j{{"spec", spec.name},
                   {"seed", o.seed},
                   {"budget", o.budget},
                   {"family", ToString(o.family)},
                   {"segments", o.segments},
                   {"algorithm", "pagmo2 CMA-ES, IPOP restarts"},
                   {"evaluations", r.evaluations()},
                   {"restarts", r.restarts},
                   {"first_population", r.first_population},
                   {"interrupted", r.interrupted},
                   {"violations", r.violations()},
                   {"worst", ToJson(r.worst.margin)},
                   {"worst_joint_margins", r.worst.margin.JointMargins()},
                   {"worst_metrics", metrics},
                   {"history", BestSoFar(r.margins)},
                   {"margins", r.margins}};
  if (r.random) {
    j["random"] = {{"samples", r.random->samples},
                   {"violations", RandomViolations(*r.random)},
                   {"worst_index", r.random->worst},
                   {"worst", ToJson(r.random->worst_margin)},
                   {"history", BestSoFar(r.random->margins)}};
  }
  return j;
}

std::string FormatFalsify(const ProblemSpec& spec, const FalsifyResult& r,
                          const FalsifyOptions& o) {
  std::string out = "falsify " + spec.name + ": " + std::to_string(r.evaluations()) +
                    " evaluations (" + ToString(o.family) + ", seed " + std::to_string(o.seed) +
                    ", " + std::to_string(r.restarts) + " restarts)\n";
  out += "  least margin found: " + Worst(r.worst.margin) + "\n";
  out += "  violations: " + std::to_string(r.violations()) + " of " +
         std::to_string(r.evaluations()) + " evaluations\n";
  if (r.random) {
    out += "  random sampling, " + std::to_string(r.random->samples) + " samples: least margin " +
           Worst(r.random->worst_margin) + " (sample " + std::to_string(r.random->worst) + ")\n";
  }
  out += r.worst.margin.value < 0.0 ? "  a violation was found\n"
                                    : "  no violation found within the budget\n";
  return out;
}

void WriteFalsifyReport(const std::string& dir, const ProblemSpec& spec, const FalsifyResult& r,
                        const FalsifyOptions& o) {
  WriteFileAtomically(dir + "/worst.json", JsonText(WorstJson(spec, r), 2) + "\n");
  WriteFileAtomically(dir + "/falsify.json", JsonText(FalsifyJson(spec, r, o), 2) + "\n");
  std::string history_svg, worst_svg;
  if (GnuplotAvailable()) {
    history_svg = dir + "/history.svg";
    RenderSvg(HistoryFigure(r.random.has_value()), HistoryTable(r), history_svg);
    worst_svg = dir + "/worst.svg";
    RenderSvg(WorstFigure(spec), WorstTable(r), worst_svg);
  }
  WriteFileAtomically(dir + "/report.html", FalsifyHtml(spec, r, o, dir, history_svg, worst_svg));
}

}  // namespace tsm
