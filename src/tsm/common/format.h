#pragma once
// Short number formatting for messages and reports.
#include <cstdio>
#include <string>

namespace tsm {

/// `v` with 6 significant digits ("%.6g").
inline std::string FormatShort(double v) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.6g", v);
  return buf;
}

/// `v` with `digits` significant digits ("%.*g"): what a report shows to
/// people, e.g. 2.877 for 2.876764501497308 at 4 digits.
inline std::string FormatDigits(double v, int digits) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.*g", digits, v);
  return buf;
}

}  // namespace tsm
