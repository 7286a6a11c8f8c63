#pragma once
// The report folder of a robustness study: summary.json, the figures and a
// self-contained report.html (inline SVG and CSS, opens offline).
#include <string>
#include <vector>

#include "tsm/io/robust_checkpoint.h"
#include "tsm/study/robust_merge.h"
#include "tsm/study/robust_summary.h"

namespace tsm {

/// Summarizes the records of `content` (study/robust_summary.h) and writes
/// summary.json, the figures (when gnuplot is available) and report.html
/// into `dir`, each atomically; returns the summary.
RobustSummary WriteRobustReport(const std::string& dir, const CheckpointContent& content,
                                const Shard& shard);

/// A merged study's folder (`tsm-tune merge`): creates `dir`, writes the
/// checkpoint one run would have written, then the report; returns the
/// summary.
RobustSummary WriteMergedStudy(const std::string& dir, const MergeResult& merged);

/// The HTML page of a study (figures inlined from `dir`). Numbers show 4
/// significant digits; every column header names its unit.
std::string RobustReportHtml(const RobustSummary& summary, const std::string& dir,
                             const std::vector<std::string>& figures);

}  // namespace tsm
