#include "tsm/common/error.h"

#include <cmath>
#include <sstream>

namespace tsm {

std::string FormatValue(double value) {
  if (std::isnan(value)) return "NaN";
  if (std::isinf(value)) return value > 0 ? "inf" : "-inf";
  std::ostringstream out;
  out.precision(12);
  out << value;
  return out.str();
}

void RequireOpenInterval(const std::string& field, double value, double lo, double hi) {
  if (!(value > lo && value < hi)) {
    throw InvalidArgument(field, FormatValue(value) + " is outside the allowed range (" +
                                     FormatValue(lo) + ", " + FormatValue(hi) + ")");
  }
}

void RequireGreater(const std::string& field, double value, double lo) {
  if (!(value > lo) || std::isinf(value)) {
    throw InvalidArgument(field, FormatValue(value) + " must be finite and > " + FormatValue(lo));
  }
}

void RequireAtLeast(const std::string& field, double value, double lo) {
  if (!(value >= lo) || std::isinf(value)) {
    throw InvalidArgument(field, FormatValue(value) + " must be finite and >= " + FormatValue(lo));
  }
}

}  // namespace tsm
