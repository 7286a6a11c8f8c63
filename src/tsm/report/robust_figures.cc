#include "tsm/report/robust_figures.h"

#include <algorithm>
#include <cmath>
#include <filesystem>

#include "tsm/report/gnuplot.h"
#include "tsm/report/joint_panels.h"
#include "tsm/robust/statistics.h"
#include "tsm/sim/metric_table.h"

namespace tsm {
namespace {

const char* const kSignalNames[kEnvelopeSignals] = {"|q err| [rad]", "|qdot err| [rad/s]", "|s|"};

/// Horizontal lines of a signal's panel: the spec band and the analytic bound.
std::vector<double> Bands(const StudyConfig& config, const VariantConfig& variant, int signal,
                          int j) {
  std::vector<double> lines;
  const std::optional<VariantBounds>& analytic = variant.analytic;
  if (signal == kEnvelopeQError) {
    lines.push_back(config.specs.q_error(j));
    if (analytic) lines.push_back(analytic->q_error_bound[j]);
  } else if (signal == kEnvelopeQdotError) {
    lines.push_back(config.specs.qdot_error(j));
    if (analytic) lines.push_back(analytic->qdot_error_bound[j]);
  } else {
    lines.push_back(variant.s_band(j));
  }
  return lines;
}

/// Rows: bin centre, then per joint and signal p5, p50, p95, max.
DataTable EnvelopeTable(const StudyConfig& config, const std::vector<SampleRecord>& records,
                        size_t v) {
  const int dof = config.dof;
  const int bins = config.trace_bins;
  const double horizon = config.horizon;
  DataTable table(bins);
  std::vector<double> values(records.size());
  for (int b = 0; b < bins; ++b) {
    table[b].push_back((b + 0.5) * horizon / bins);
    for (int j = 0; j < dof; ++j) {
      for (int k = 0; k < kEnvelopeSignals; ++k) {
        for (size_t r = 0; r < records.size(); ++r) {
          values[r] = records[r].variants[v].envelope[j][k][b];
        }
        for (double q : Quantiles(values, {0.05, 0.5, 0.95, 1.0})) {
          table[b].push_back(std::pow(10.0, q / 100.0));
        }
      }
    }
  }
  return table;
}

Figure EnvelopeFigure(const StudyConfig& config, const VariantConfig& variant, size_t n) {
  const int dof = config.dof;
  Figure f;
  f.title = "envelopes over " + std::to_string(n) + " samples: " + variant.label +
            " (dashed: spec band, analytic bound)";
  LayOutJointPanels(f, kEnvelopeSignals, dof, 520, 900, [&](int k, int j) {
    PlotPanel p;
    p.title = "joint " + std::to_string(j + 1) + ": " + kSignalNames[k];
    p.xlabel = "t [s]";
    p.ylabel = kSignalNames[k];
    p.log_y = true;
    const int base = 1 + 4 * (j * kEnvelopeSignals + k);
    p.series = {{base, "5 %"}, {base + 1, "median"}, {base + 2, "95 %"}, {base + 3, "max"}};
    p.hlines = Bands(config, variant, k, j);
    return p;
  });
  return f;
}

/// x = every finite value of any variant (thinned to at most 400 points),
/// then per variant the fraction of samples <= x (runs that did not
/// complete or never settle never count).
DataTable EcdfTable(const std::vector<SampleRecord>& records, size_t variants, int j,
                    Metric metric) {
  std::vector<std::vector<double>> sorted(variants);
  std::vector<double> grid;
  for (size_t v = 0; v < variants; ++v) {
    for (const SampleRecord& r : records) {
      const VariantRecord& vr = r.variants[v];
      const double x = vr.status == "ok" ? ValueOr(metric, vr.joints[j], NAN) : NAN;
      if (std::isfinite(x) && (!Info(metric).log_scale || x > 0.0)) sorted[v].push_back(x);
    }
    std::sort(sorted[v].begin(), sorted[v].end());
    grid.insert(grid.end(), sorted[v].begin(), sorted[v].end());
  }
  std::sort(grid.begin(), grid.end());
  if (grid.size() > 400) {
    std::vector<double> thin;
    for (size_t i = 0; i < 400; ++i) thin.push_back(grid[i * (grid.size() - 1) / 399]);
    grid = thin;
  }
  DataTable table;
  const double n = static_cast<double>(records.size());
  for (double x : grid) {
    std::vector<double> row = {x};
    for (size_t v = 0; v < variants; ++v) {
      const auto k = std::upper_bound(sorted[v].begin(), sorted[v].end(), x) - sorted[v].begin();
      row.push_back(static_cast<double>(k) / n);
    }
    table.push_back(row);
  }
  if (table.empty()) table.push_back(std::vector<double>(variants + 1, 0.0));
  return table;
}

}  // namespace

std::vector<std::string> RenderRobustFigures(const std::string& dir, const StudyConfig& config,
                                             const std::vector<SampleRecord>& records) {
  if (records.empty()) return {};
  const std::vector<VariantConfig>& variants = config.variants;
  std::vector<std::string> names;
  for (size_t v = 0; v < variants.size(); ++v) {
    const std::string name = "envelopes_" + std::to_string(v + 1) + ".svg";
    RenderSvg(EnvelopeFigure(config, variants[v], records.size()),
              EnvelopeTable(config, records, v), (std::filesystem::path(dir) / name).string());
    names.push_back(name);
  }
  const int dof = config.dof;
  Figure f;
  f.title = "empirical CDFs across samples (same samples for every variant)";
  std::vector<DataTable> tables;
  const std::vector<Metric> metrics = MetricsShown(kInEcdf);
  LayOutJointPanels(f, static_cast<int>(metrics.size()), dof, 560, 900, [&](int k, int j) {
    const MetricInfo& m = Info(metrics[k]);
    PlotPanel p;
    p.title = "joint " + std::to_string(j + 1) + ": " + std::string(m.label);
    p.xlabel = std::string(m.label) + " [" + PlainUnit(m.unit) + "]";
    p.ylabel = "fraction of samples <= x";
    p.log_x = m.log_scale;
    p.steps = true;
    p.y_min = 0.0;
    p.y_max = 1.02;
    p.table = static_cast<int>(tables.size());
    for (size_t v = 0; v < variants.size(); ++v) {
      p.series.push_back({static_cast<int>(v) + 1, variants[v].label});
    }
    tables.push_back(EcdfTable(records, variants.size(), j, metrics[k]));
    return p;
  });
  RenderSvg(f, tables, (std::filesystem::path(dir) / "ecdf.svg").string());
  names.push_back("ecdf.svg");
  return names;
}

}  // namespace tsm
