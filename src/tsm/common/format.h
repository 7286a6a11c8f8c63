#pragma once
// Short number formatting for messages and reports.
#include <cstdio>
#include <string>
#include <vector>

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

/// "a, b, c": the allowed names in a message.
inline std::string JoinNames(const std::vector<std::string>& names) {
  std::string out;
  for (const std::string& n : names) out += (out.empty() ? "" : ", ") + n;
  return out;
}

}  // namespace tsm
