#pragma once
// A sample-rate sweep (study/rate_sweep.h) as `tsm-tune rates` shows it:
// JSON (`--json` and DIR/rates.json), a table, and a folder with the
// figures (gnuplot SVG) in a self-contained rates.html.
#include <nlohmann/json.hpp>
#include <optional>
#include <string>

#include "tsm/study/rate_sweep.h"
#include "tsm/study/spec_rates.h"

namespace tsm {

/// The contract of README ("tsm-tune rates").
nlohmann::json ToJson(const RateReportContext& context, const RateSweep& sweep);
/// One line per rate: specs met, worst final errors against the bounds, peak
/// torque, chattering; then the answer.
std::string FormatRateTable(const RateReportContext& context, const RateSweep& sweep);
/// Writes rates.json, rates.svg (when gnuplot is available) and rates.html
/// into `dir`, each atomically.
void WriteRateReport(const std::string& dir, const RateReportContext& context,
                     const RateSweep& sweep);

}  // namespace tsm
