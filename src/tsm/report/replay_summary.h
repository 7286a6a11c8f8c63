#pragma once
// The lines `tsm-tune robust ... --replay INDEX` prints about the replayed
// sample: its drawn parameters and, per variant, its status and metrics.
#include <cstdint>
#include <string>

#include "tsm/study/robust_replay.h"

namespace tsm {

std::string FormatReplay(const RobustStudy& study, std::uint64_t index, const ReplayOutput& out);

}  // namespace tsm
