#pragma once
// `tsm-tune robust ... --replay INDEX`: one sample of a study run alone, with
// its trajectories recorded (the sample is a pure function of the seed and
// the index, so its metrics equal those in the study's checkpoint).
#include <cstdint>
#include <string>

#include "tsm/study/robust_study.h"

namespace tsm {

struct ReplayOutput {
  std::string folder;  ///< DIR/replay_INDEX
  std::string record;  ///< the sample's checkpoint line (same as in the study)
};

/// Writes DIR/replay_INDEX/: sample.json (the record, indented),
/// variant_V.csv (trajectory at `record_interval`) and, when gnuplot is
/// available, variant_V.svg, for every variant V (1-based, as in the report).
ReplayOutput ReplaySample(const RobustStudy& study, std::uint64_t index, const std::string& dir,
                          double record_interval);

}  // namespace tsm
