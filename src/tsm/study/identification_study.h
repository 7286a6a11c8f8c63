#pragma once
// `tsm-tune identify`'s flow: read the logs, filter them and take the
// derivatives they lack, identify, and measure the torque residual of the
// URDF as given and of the identified model on the identification and the
// validation logs. Typed results; the files are written by
// tsm/report/identification_report.h.
#include <atomic>
#include <functional>
#include <string>
#include <vector>

#include "tsm/identify/identification.h"
#include "tsm/spec/identification_spec.h"

namespace tsm {

/// A log after filtering and differentiation, ready for the regressor.
struct PreparedLog {
  std::string file;
  Eigen::VectorXd t;            ///< [s]
  MotionSamples samples;        ///< filtered q, q̇, q̈, τ
  double sample_rate_hz = 0.0;  ///< from the median sample interval
};

/// One model's residual on one set of logs.
struct ModelResidual {
  /// "urdf" (as given), "linear" (the least-squares estimate before the
  /// refinement: the best fit, not necessarily rigid bodies) or "identified".
  std::string model;
  std::string logs;  ///< "identify" or "validate"
  ResidualStatistics stats;
};

/// Measured and predicted torques along one log (every `stride`-th sample), for figures.
struct TorqueTrace {
  std::string file;
  Eigen::VectorXd t;                           ///< [s]
  Eigen::MatrixXd measured, urdf, identified;  ///< [N·m], samples x joints
};

struct IdentificationStudy {
  std::vector<PreparedLog> identify, validate;
  IdentificationResult result;
  std::vector<ModelResidual> residuals;
  /// Residuals of the URDF and of the identified model on the validation logs
  /// (the identification logs without), per sample: samples x joints [N·m].
  Eigen::MatrixXd urdf_residual, identified_residual;
  TorqueTrace trace;         ///< the first validation log (else identification log)
  bool interrupted = false;  ///< stopped by the flag: the rest is incomplete
};

/// Reads and prepares one log: the spec's filter on q, τ (and q̇, q̈ when
/// logged); central differences for what is missing; at each end max(2,
/// f_s / f_c) samples dropped (one-sided differences, the filter's edge transient).
PreparedLog PrepareLog(const LogSpec& log, int joints, const FilterSpec& filter);

/// The whole flow. `progress` (optional) is told the step being done; `stop`
/// (optional) set ends it before the next step, with `interrupted` set.
IdentificationStudy RunIdentification(const IdentificationSpec& spec,
                                      const std::function<void(const std::string&)>& progress = {},
                                      const std::atomic<bool>* stop = nullptr);

}  // namespace tsm
