#pragma once
// Plain-text tables with one column per joint.
#include <cstdio>
#include <functional>
#include <optional>
#include <string>
#include <vector>

#include "tsm/common/format.h"

namespace tsm {

/// A number with 6 significant digits.
inline std::string FormatNumber(double v) { return FormatShort(v); }

/// A number, or `missing` when empty.
inline std::string FormatNumber(const std::optional<double>& v, const char* missing) {
  return v ? FormatNumber(*v) : missing;
}

template <typename T>
struct TableRow {
  const char* label;
  std::function<std::string(const T&)> value;
};

/// Rows of labels, columns "joint 1", "joint 2", ... one per item.
template <typename T>
std::string FormatJointTable(const std::vector<TableRow<T>>& rows, const std::vector<T>& joints,
                             int label_width = 42) {
  std::string out;
  char buf[256];
  std::snprintf(buf, sizeof buf, "%-*s", label_width, "");
  out += buf;
  for (size_t i = 0; i < joints.size(); ++i) {
    std::snprintf(buf, sizeof buf, " %14s", ("joint " + std::to_string(i + 1)).c_str());
    out += buf;
  }
  out += "\n";
  for (const TableRow<T>& row : rows) {
    std::snprintf(buf, sizeof buf, "%-*s", label_width, row.label);
    out += buf;
    for (const T& j : joints) {
      std::snprintf(buf, sizeof buf, " %14s", row.value(j).c_str());
      out += buf;
    }
    out += "\n";
  }
  return out;
}

}  // namespace tsm
