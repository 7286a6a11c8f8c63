#pragma once
// What one optimiser stage did.
#include <string>

namespace tsm {

struct StageReport {
  std::string name;       ///< "nlopt-global", "nlopt-local", "ceres"
  std::string algorithm;  ///< e.g. "GN_ISRES"
  int evaluations = 0;    ///< simulated evaluations in this stage
  bool found_feasible = false;
  double objective = 0.0;  ///< best feasible objective after the stage
  double seconds = 0.0;
  std::string termination;  ///< the optimiser's own result, in words
  bool improved = false;    ///< the stage improved the best feasible objective
};

}  // namespace tsm
