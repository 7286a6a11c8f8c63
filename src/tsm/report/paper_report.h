#pragma once
// The reproduction report of the paper's Section 5 (reports/yu2005/):
// analytic numbers, Fig. 4 settle times, a γ sweep, the chattering and
// finite-time claims of Figs. 1–3, and figures equivalent to Figs. 1–4.
#include <string>

namespace tsm {

/// Reads problems_dir/yu2005_fig{1,2,3,4}.json, runs every simulation and
/// writes out_dir/README.md and out_dir/*.svg. Throws SpecError/OutputError
/// for bad input, std::runtime_error when gnuplot fails.
void WritePaperReport(const std::string& problems_dir, const std::string& out_dir);

}  // namespace tsm
