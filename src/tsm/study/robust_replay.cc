#include "tsm/study/robust_replay.h"

#include <cmath>
#include <filesystem>
#include <memory>

#include "tsm/io/atomic_file.h"
#include "tsm/io/robust_checkpoint.h"
#include "tsm/io/trajectory_csv.h"
#include "tsm/report/gnuplot.h"
#include "tsm/sim/trajectory.h"

namespace tsm {
namespace {

/// Rows: t, then per joint |q̃|, |q̃̇|, |s|, τ.
DataTable ReplayTable(const std::vector<StepRecord>& records) {
  DataTable table;
  for (const StepRecord& r : records) {
    std::vector<double> row = {r.t};
    for (int j = 0; j < r.e.size(); ++j) {
      row.insert(row.end(), {std::abs(r.e(j)), std::abs(r.edot(j)), std::abs(r.s(j)), r.tau(j)});
    }
    table.push_back(row);
  }
  return table;
}

Figure ReplayFigure(const Variant& v, std::uint64_t index, int dof) {
  Figure f;
  f.title = "sample " + std::to_string(index) + ": " + v.label();
  f.rows = 4;
  f.cols = dof;
  f.width_px = 520 * dof;
  f.height_px = 1000;
  const char* names[] = {"|q err| [rad]", "|qdot err| [rad/s]", "|s|", "tau [N m]"};
  for (int k = 0; k < 4; ++k) {
    for (int j = 0; j < dof; ++j) {
      PlotPanel p;
      p.title = "joint " + std::to_string(j + 1) + ": " + names[k];
      p.xlabel = "t [s]";
      p.ylabel = names[k];
      p.log_y = k < 3;
      p.series = {{1 + 4 * j + k, names[k]}};
      if (k < 3) {
        const Vec& band = k == 0   ? v.thresholds.q_band
                          : k == 1 ? v.thresholds.qdot_band
                                   : v.thresholds.s_band;
        p.hlines = {band(j)};
      }
      f.panels.push_back(p);
    }
  }
  return f;
}

}  // namespace

ReplayOutput ReplaySample(const RobustStudy& study, std::uint64_t index, const std::string& dir,
                          double record_interval) {
  ReplayOutput out;
  out.folder = (std::filesystem::path(dir) / ("replay_" + std::to_string(index))).string();
  MakeOutputFolder(out.folder);
  std::vector<std::unique_ptr<TrajectoryRecorder>> recorders;
  std::vector<Observer*> observers;
  for (size_t v = 0; v < study.variants.size(); ++v) {
    recorders.push_back(std::make_unique<TrajectoryRecorder>(record_interval));
    observers.push_back(recorders.back().get());
  }
  const SampleOutcome outcome =
      RunSample(study.variants, study.setup.sampling, study.declared_bound, study.setup.seed, index,
                study.setup.trace_bins, observers);
  out.record = SampleRecordLine(outcome);
  nlohmann::json record = nlohmann::json::parse(out.record);
  for (size_t v = 0; v < study.variants.size(); ++v) {
    record["variants"][v]["label"] = study.variants[v].label();
    record["variants"][v].erase("envelope");
    const std::string stem =
        (std::filesystem::path(out.folder) / ("variant_" + std::to_string(v + 1))).string();
    WriteFileAtomically(stem + ".csv", TrajectoryCsv(recorders[v]->records()));
    if (GnuplotAvailable()) {
      RenderSvg(ReplayFigure(study.variants[v], index, study.variants[v].loop.dof()),
                ReplayTable(recorders[v]->records()), stem + ".svg");
    }
  }
  WriteFileAtomically((std::filesystem::path(out.folder) / "sample.json").string(),
                      record.dump(2) + "\n");
  return out;
}

}  // namespace tsm
