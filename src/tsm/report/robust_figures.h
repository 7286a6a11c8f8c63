#pragma once
// The figures of a robustness report (gnuplot SVG):
// - per variant, envelopes over time of |q̃|, |q̃̇|, |s| per joint across the
//   samples (median, 5 % and 95 % percentiles, max per time bin) against
//   the spec bands and the analytic bounds (eqs. 33, 41, 42);
// - empirical CDFs of settle time, peak torque and chattering index per
//   joint, one curve per variant (common random numbers: the curves compare
//   controllers on the very same samples).
#include <string>
#include <vector>

#include "tsm/io/robust_checkpoint.h"
#include "tsm/study/study_config.h"

namespace tsm {

/// Renders envelopes_<v>.svg for every variant v and ecdf.svg into `dir`;
/// returns their file names (empty when there are no records).
std::vector<std::string> RenderRobustFigures(const std::string& dir, const StudyConfig& config,
                                             const std::vector<SampleRecord>& records);

}  // namespace tsm
