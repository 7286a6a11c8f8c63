#pragma once
// Input errors: thrown at the edges when a caller-supplied value is invalid.
// The message names the parameter, the offending value and what was expected.
#include <stdexcept>
#include <string>

namespace tsm {

/// A caller-supplied value is invalid (bad input, exit code 2 at the CLI).
class InvalidArgument : public std::invalid_argument {
 public:
  /// `field` names the parameter (e.g. "gamma[1]"), `message` says what was
  /// expected and what was found.
  InvalidArgument(std::string field, const std::string& message)
      : std::invalid_argument(field + ": " + message), field_(std::move(field)) {}
  const std::string& field() const { return field_; }

 private:
  std::string field_;
};

/// Formats a double for messages with enough digits to be unambiguous.
std::string FormatValue(double value);

/// Throws InvalidArgument unless lo < value < hi (open interval).
void RequireOpenInterval(const std::string& field, double value, double lo, double hi);
/// Throws InvalidArgument unless value > lo.
void RequireGreater(const std::string& field, double value, double lo);
/// Throws InvalidArgument unless value >= lo.
void RequireAtLeast(const std::string& field, double value, double lo);

}  // namespace tsm
