#pragma once
// Where two JSON values differ, for messages.
#include <nlohmann/json.hpp>
#include <string>

namespace tsm {

/// Where two JSON values first differ ("/robustness/seed is 5 there but 6
/// here"), or "" when they are equal; `there` is what a file holds.
std::string FirstDifference(const nlohmann::json& there, const nlohmann::json& here);

}  // namespace tsm
