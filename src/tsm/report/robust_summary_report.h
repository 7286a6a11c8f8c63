#pragma once
// A robustness study's summary (study/robust_summary.h) as summary.json
// (fields: README.md, "The robustness report") and as the short text printed
// at the end of `tsm-tune robust`.
#include <nlohmann/json.hpp>
#include <string>

#include "tsm/study/robust_summary.h"

namespace tsm {

/// summary.json. Values JSON cannot hold (+∞: a time not held, a run that
/// did not complete) are null.
nlohmann::json ToJson(const RobustSummary& summary);

/// A few lines per variant: success rate and interval, p95 of the main
/// metrics, analytic-check and certified-check findings.
std::string FormatRobustSummary(const RobustSummary& summary);

/// "certified bound (sampled law at 1000 Hz): 0 of 828 samples within d_bar
/// violate it; worst final |q~|/bound 0.63", or "...: none: <reason>".
std::string CertifiedCheckSentence(const CertifiedCheck& check);

/// The percentiles of `metric` in a variant's summary (every metric of
/// study/robust_summary.cc is there).
const MetricPercentiles& PercentilesOf(const VariantSummary& v, const std::string& metric);

}  // namespace tsm
