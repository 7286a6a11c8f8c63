#pragma once
// `tsm-tune SPEC.json --pareto`: the multi-objective tuning of a spec whose
// tuning section lists objectives (tune/pareto_tuner.h), with the rate
// search behind min_sample_rate and the spec's own controller evaluated
// beside the front. The flow the CLI and the Python module share.
#include <atomic>
#include <functional>
#include <optional>

#include "tsm/common/run_control.h"
#include "tsm/spec/problem_spec.h"
#include "tsm/spec/tuning_spec.h"
#include "tsm/study/pareto_file.h"
#include "tsm/tune/pareto_tuner.h"

namespace tsm {

struct SpecParetoOptions : RunControl {  ///< progress: (candidates, budget)
};

struct SpecPareto {
  ParetoTuningResult result;
  /// The front file, when result.status is kOk.
  std::optional<ParetoFile> file;
};

/// Runs the Pareto search of `setup` (which must hold pareto options: the
/// spec lists objectives). Never writes a file.
SpecPareto TuneSpecPareto(const ProblemSpec& spec, TuningSetup setup,
                          const SpecParetoOptions& options);

}  // namespace tsm
