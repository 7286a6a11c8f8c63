#pragma once
// The figures of a replayed sample (study/robust_replay.h): per variant,
// |q̃|, |q̃̇|, |s| (log scale, against the spec bands) and τ over time.
#include <cstdint>

#include "tsm/study/robust_replay.h"

namespace tsm {

/// Renders FOLDER/variant_V.svg for every variant of `out` when gnuplot is
/// available (else nothing).
void RenderReplayFigures(const RobustStudy& study, std::uint64_t index, const ReplayOutput& out);

}  // namespace tsm
