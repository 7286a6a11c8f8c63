#pragma once
// Robot logs as CSV: time, joint positions, optionally velocities and
// accelerations, and joint torques, one row per sample. The format says which
// column holds what; the reader checks every cell it uses and says where a
// file is wrong (file, line, column).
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
};

/// A robot log: rows are samples, columns joints.
struct JointLog {
  std::string file;
  Eigen::VectorXd t;                    ///< [s], strictly increasing
  Eigen::MatrixXd q, qdot, qddot, tau;  ///< qdot, qddot 0 x 0 when not logged; tau scaled
};

/// Reads the log at `path` (comma-separated, quotes as RFC 4180, blank lines
/// skipped) for `joints` joints. Throws InvalidArgument naming the format
/// field for an inconsistent `format` (counts other than `joints`, a column
/// with both or neither of name and index, a name without a header, a bad
/// tau_scale or rows), and naming the file, the line (1-based) and the column
/// (header name and 1-based position) for a missing or malformed file: a
/// named column not in the header, an index beyond the row, a cell that is
/// empty, not a number or not finite, a row with another number of fields
/// than the header (or the first row), time not strictly increasing, rows
/// beyond the file, fewer than 2 rows.
JointLog ReadJointLog(const std::string& path, const LogFormat& format, int joints);

}  // namespace tsm
