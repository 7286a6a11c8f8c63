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

}  // namespace tsm
