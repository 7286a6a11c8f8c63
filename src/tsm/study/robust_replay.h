#pragma once
// `tsm-tune robust ... --replay INDEX`: one sample of a study run alone, with
// its trajectories recorded (the sample is a pure function of the seed and
// the index, so its metrics equal those in the study's checkpoint).
#include <cstdint>
#include <string>
#include <vector>

#include "tsm/io/robust_checkpoint.h"
#include "tsm/study/robust_study.h"

namespace tsm {

struct ReplayOutput {
  std::string folder;   ///< DIR/replay_INDEX
  std::string record;   ///< the sample's checkpoint line (same as in the study)
  SampleRecord result;  ///< the same record as a struct
  /// Per variant, the trajectory at the record interval.
  std::vector<std::vector<StepRecord>> trajectories;
};

/// The path of variant v's files in a replay folder, without extension:
/// FOLDER/variant_V (V = v + 1, as in the report).
std::string ReplayStem(const ReplayOutput& out, size_t v);

/// Writes DIR/replay_INDEX/: sample.json (the record, indented) and
/// variant_V.csv (trajectory at `record_interval`) for every variant V
/// (figures: report/replay_figures.h).
ReplayOutput ReplaySample(const RobustStudy& study, std::uint64_t index, const std::string& dir,
                          double record_interval);

}  // namespace tsm
