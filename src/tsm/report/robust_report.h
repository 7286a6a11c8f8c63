#pragma once
// The report folder of a robustness study: summary.json, the figures and a
// self-contained report.html (inline SVG and CSS, opens offline).
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "tsm/io/robust_checkpoint.h"

namespace tsm {

/// Writes summary.json, the figures (when gnuplot is available) and
/// report.html into `dir`, each atomically; returns the summary.
nlohmann::json WriteRobustReport(const std::string& dir, const CheckpointContent& content,
                                 const Shard& shard);

/// The HTML page of a study (figures inlined from `dir`).
std::string RobustReportHtml(const nlohmann::json& summary, const std::string& dir,
                             const std::vector<std::string>& figures);

}  // namespace tsm
