#pragma once
// A robot log as data: which columns of a file hold what (LogFormat), and the
// samples read from it (JointLog). The reader is tsm/io/log_csv.h.
#include <Eigen/Core>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "tsm/common/types.h"

namespace tsm {

/// One column of a log, named by its header text (`name`) or by its 0-based
/// position (`index`): exactly one of the two is set.
struct LogColumn {
  std::string name;
  int index = -1;
};

/// Which columns hold what. `q` and `tau` have one column per joint; `qdot`
/// and `qddot` one per joint, or none when the log lacks them.
struct LogColumns {
  LogColumn t;                                 ///< time [s]
  std::vector<LogColumn> q, qdot, qddot, tau;  ///< [rad, rad/s, rad/s², N·m] per joint
};

/// How to read a log.
struct LogFormat {
  LogColumns columns;
  /// The first non-blank line holds the column names; without it, columns are
  /// named by index only.
  bool header = true;
  /// Per-joint factor applied to tau (e.g. motor current to N·m); empty = 1.
  Vec tau_scale;
  /// [first, last] data rows to read, 0-based and inclusive, counted after the
  /// header; rows outside are skipped unchecked (e.g. a line cut off when
  /// the logger stopped). Unset: every row.
  std::optional<std::pair<long, long>> rows;
  /// Each row's tau is a command held until the next row (a digital
  /// controller's zero-order hold) rather than the torque at that instant.
  bool tau_held = false;
};

/// A robot log: rows are samples, columns joints.
struct JointLog {
  std::string file;
  Eigen::VectorXd t;                    ///< [s], strictly increasing
  Eigen::MatrixXd q, qdot, qddot, tau;  ///< qdot, qddot 0 x 0 when not logged; tau scaled
};

}  // namespace tsm
