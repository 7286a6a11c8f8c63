#pragma once
// The options that define a robustness study, shared by `robust` (which runs
// it) and `merge` (which recomputes records of it): the same options build
// the same study.
#include <CLI/CLI.hpp>
#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "tsm/spec/problem_spec.h"
#include "tsm/study/robust_study.h"

namespace tsm::cli {

struct StudyOptions {
  std::string spec, gains;
  std::vector<std::string> compare, engines;
  std::optional<std::uint64_t> samples, seed;
};

/// Registers --gains, --compare, --samples, --seed and --engine on `cmd`
/// (the spec is the caller's: positional for robust, --spec for merge).
void AddStudyOptions(CLI::App& cmd, StudyOptions& o);

/// The study the options define, with the spec it was made of. Throws
/// SpecError on bad input.
struct DefinedStudy {
  ProblemSpec spec;
  RobustStudy study;
};
DefinedStudy DefineStudy(const StudyOptions& o);

}  // namespace tsm::cli
