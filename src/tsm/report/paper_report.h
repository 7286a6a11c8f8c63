#pragma once
// The reproduction report of the paper's Section 5 (reports/yu2005/): the
// runs of study/paper_study.h as README.md (analytic numbers, Fig. 4 settle
// times, the γ sweep, the chattering and finite-time claims of Figs. 1–3)
// and figures equivalent to Figs. 1–4.
#include <string>

#include "tsm/study/paper_study.h"

namespace tsm {

/// Writes out_dir/README.md and out_dir/*.svg (README names out_dir in its
/// regeneration command). Throws OutputError when out_dir cannot be
/// written, std::runtime_error when gnuplot fails.
void WritePaperReport(const PaperStudy& study, const std::string& out_dir);

}  // namespace tsm
