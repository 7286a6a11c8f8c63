#pragma once
// Reading a problem spec on behalf of a command: LoadProblemSpec, then the
// spec's warnings on stderr as "tsm-tune: warning: ...".
#include <string>

#include "tsm/spec/problem_spec.h"

namespace tsm::cli {

ProblemSpec LoadSpec(const std::string& path);

}  // namespace tsm::cli
