#pragma once
// The outputs of `tsm-tune falsify` in its folder: worst.json (the worst
// case as a replayable scenario), falsify.json (the search history, the
// margins, the random study beside it), report.html (the worst run against
// the specs, the history, the comparison) and the printed summary.
#include <nlohmann/json.hpp>
#include <string>

#include "tsm/study/falsifier.h"

namespace tsm {

nlohmann::json ToJson(const RunMargin& m);
/// worst.json: format, spec, margin, x, coordinates and the scenario.
nlohmann::json WorstJson(const ProblemSpec& spec, const FalsifyResult& r);
nlohmann::json FalsifyJson(const ProblemSpec& spec, const FalsifyResult& r,
                           const FalsifyOptions& o);
std::string FormatFalsify(const ProblemSpec& spec, const FalsifyResult& r, const FalsifyOptions& o);
/// Writes the three files (and the figures, when gnuplot is there) to `dir`.
void WriteFalsifyReport(const std::string& dir, const ProblemSpec& spec, const FalsifyResult& r,
                        const FalsifyOptions& o);

}  // namespace tsm
