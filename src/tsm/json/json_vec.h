#pragma once
// Joint vectors as JSON arrays.
#include <nlohmann/json.hpp>
#include <optional>
#include <vector>

#include "tsm/common/types.h"

namespace tsm {

inline nlohmann::json ToJson(const Vec& v) {
  return std::vector<double>(v.data(), v.data() + v.size());
}

/// A value, or null when empty (JSON has no NaN; "not reached" is null).
inline nlohmann::json ToJson(const std::optional<double>& v) {
  return v ? nlohmann::json(*v) : nlohmann::json(nullptr);
}

}  // namespace tsm
