#include "tsm/control/law_descriptor.h"

#include <cmath>

#include "tsm/common/error.h"

namespace tsm {

LawParameter PositiveGain(std::string name, std::string unit, Interval box, std::string margin) {
  LawParameter p;
  p.name = std::move(name);
  p.unit = std::move(unit);
  p.log_scale = true;
  p.box = box;
  p.margin = std::move(margin);
  return p;
}

LawParameter OpenRange(std::string name, std::string unit, double lo, double hi, Interval box) {
  LawParameter p;
  p.name = std::move(name);
  p.unit = std::move(unit);
  p.lo = lo;
  p.hi = hi;
  p.box = box;
  return p;
}

bool LawParameter::Allows(double v) const {
  if (!std::isfinite(v)) return false;
  const bool above = lo_closed ? v >= lo : v > lo;
  const bool below = hi_closed ? v <= hi : v < hi;
  return above && below;
}

std::string LawParameter::RangeText() const {
  return std::string(lo_closed ? "[" : "(") + FormatValue(lo) + ", " + FormatValue(hi) +
         (hi_closed ? "]" : ")");
}

void LawParameter::Check(const std::string& field, double value) const {
  if (Allows(value)) return;
  // Today's message shapes: "must be finite and > 0" for half-lines, "is
  // outside the allowed range (0, 1)" for intervals.
  if (std::isinf(hi)) {
    if (lo_closed) RequireAtLeast(field, value, lo);
    RequireGreater(field, value, lo);
  }
  if (!lo_closed && !hi_closed) RequireOpenInterval(field, value, lo, hi);
  throw InvalidArgument(field, FormatValue(value) + " is outside the allowed range " + RangeText());
}

void LawParameter::CheckAll(const Vec& values) const {
  for (int i = 0; i < values.size(); ++i) Check(name + "[" + std::to_string(i) + "]", values(i));
}

const LawParameter* LawDescriptor::Find(const std::string& key) const {
  for (const LawParameter& p : parameters) {
    if (p.name == key) return &p;
  }
  return nullptr;
}

std::vector<std::string> LawDescriptor::ParameterNames() const {
  std::vector<std::string> names;
  for (const LawParameter& p : parameters) names.push_back(p.name);
  return names;
}

std::string LawDescriptor::ParameterList() const {
  std::string list;
  for (const LawParameter& p : parameters) list += (list.empty() ? "" : ", ") + p.name;
  return list;
}

const Vec& GainOf(const LawGains& gains, const std::string& name) {
  const auto it = gains.find(name);
  if (it == gains.end()) throw InvalidArgument(name, "missing");
  return it->second;
}

}  // namespace tsm
