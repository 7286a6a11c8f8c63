#include "study_options.h"

#include "load_spec.h"
#include "tsm/spec/engine_spec.h"
#include "tsm/spec/gains_spec.h"
#include "tsm/spec/robustness_spec.h"

namespace tsm::cli {

void AddStudyOptions(CLI::App& cmd, StudyOptions& o) {
  cmd.add_option("--gains", o.gains, "Gains file to study (default: the spec's controller)");
  cmd.add_option("--compare", o.compare,
                 "Further gains files run on the same samples (repeatable)");
  cmd.add_option("--samples", o.samples, "Number of samples (overrides robustness.samples)")
      ->check(CLI::Range(std::uint64_t{1}, kMaxSamples));
  cmd.add_option("--seed", o.seed, "Override robustness.seed")
      ->check(CLI::Range(std::uint64_t{0}, kMaxSeed));
  cmd.add_option("--engine", o.engines,
                 "Plant engine(s) every variant runs on (overrides robustness.engines)")
      ->check(CLI::IsMember(EngineNames()));
}

DefinedStudy DefineStudy(const StudyOptions& o) {
  ProblemSpec spec = LoadSpec(o.spec);
  RobustnessSetup setup = MakeRobustnessSetup(spec);
  ApplyOverrides({o.samples, o.seed, o.engines}, setup);
  // The spec's controller (or --gains), then every --compare gains file.
  std::optional<GainsDocument> gains;
  if (!o.gains.empty()) gains = LoadGainsDocument(o.gains);
  std::vector<GainsDocument> compare;
  for (const std::string& path : o.compare) compare.push_back(LoadGainsDocument(path));
  RobustStudy study = MakeRobustStudy(ControllerChoices(spec, gains, compare), setup);
  return {std::move(spec), std::move(study)};
}

}  // namespace tsm::cli
