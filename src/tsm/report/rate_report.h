#pragma once
// A sample-rate sweep (study/rate_sweep.h) as `tsm-tune rates` shows it:
// JSON (`--json` and DIR/rates.json), a table, and a folder with the
// figures (gnuplot SVG) in a self-contained rates.html.
#include <nlohmann/json.hpp>
#include <optional>
#include <string>

#include "tsm/design/analysis.h"
#include "tsm/study/rate_sweep.h"

namespace tsm {

/// What a sweep's report shows besides the sweep.
struct RateReportContext {
  std::string spec;   ///< the spec's name
  std::string gains;  ///< where the gains came from ("spec" or a gains file)
  Gains gains_values;
  Vec q_error, qdot_error;         ///< the specs [rad], [rad/s]
  std::optional<Analysis> bounds;  ///< eqs. (33), (41), (42), when they cover the law
  nlohmann::json sampled;          ///< the sampled implementation swept (resolved)
  double tolerance = 0.02;
};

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
