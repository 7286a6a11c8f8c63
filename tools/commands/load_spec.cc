#include "load_spec.h"

#include <iostream>

namespace tsm::cli {

ProblemSpec LoadSpec(const std::string& path) {
  ProblemSpec spec = LoadProblemSpec(path);
  for (const std::string& w : spec.warnings) std::cerr << "tsm-tune: warning: " << w << "\n";
  return spec;
}

}  // namespace tsm::cli
