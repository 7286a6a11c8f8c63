#pragma once
// A multi-objective tuning (study/pareto_file.h) as `tsm-tune SPEC --pareto`
// writes it: front.json (the contract of README), front.svg (2-D
// projections of the front for every pair of objectives, the spec's own
// gains and the knee marked) in a self-contained front.html, and a summary.
#include <nlohmann/json.hpp>
#include <string>

#include "tsm/study/pareto_file.h"

namespace tsm {

nlohmann::json ToJson(const ParetoFile& file);
/// One line per point of the front (knee marked), the spec's own gains, the
/// hypervolume.
std::string FormatParetoSummary(const ParetoFile& file);
/// Writes front.json, front.svg (when gnuplot is available) and front.html
/// into `dir`, each atomically.
void WriteParetoReport(const std::string& dir, const ParetoFile& file);

}  // namespace tsm
