#pragma once
// Robot logs as CSV: time, joint positions, optionally velocities and
// accelerations, and joint torques, one row per sample. The format says which
// column holds what; the reader checks every cell it uses and says where a
// file is wrong (file, line, column).
#include <string>

#include "tsm/identify/joint_log.h"

namespace tsm {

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
