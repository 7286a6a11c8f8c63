#include "tsm/study/robust_replay.h"

#include <filesystem>
#include <memory>

#include "tsm/io/atomic_file.h"
#include "tsm/io/robust_checkpoint.h"
#include "tsm/io/trajectory_csv.h"
#include "tsm/json/json_text.h"
#include "tsm/sim/trajectory.h"

namespace tsm {

std::string ReplayStem(const ReplayOutput& out, size_t v) {
  return (std::filesystem::path(out.folder) / ("variant_" + std::to_string(v + 1))).string();
}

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
  out.result = MakeSampleRecord(outcome);
  out.record = out.result.line;
  nlohmann::json record = SampleRecordJson(outcome);
  for (size_t v = 0; v < study.variants.size(); ++v) {
    record["variants"][v]["label"] = study.variants[v].label();
    record["variants"][v].erase("envelope");
    WriteFileAtomically(ReplayStem(out, v) + ".csv", TrajectoryCsv(recorders[v]->records()));
    out.trajectories.push_back(recorders[v]->records());
  }
  WriteFileAtomically((std::filesystem::path(out.folder) / "sample.json").string(),
                      JsonText(record, 2) + "\n");
  return out;
}

}  // namespace tsm
