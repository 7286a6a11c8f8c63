#include "tsm/io/json_diff.h"

namespace tsm {

std::string FirstDifference(const nlohmann::json& a, const nlohmann::json& b) {
  const nlohmann::json patch = nlohmann::json::diff(a, b);
  if (patch.empty()) return "";
  const std::string where = patch[0].value("path", "/");
  std::string found = "(absent)", wanted = "(absent)";
  try {
    found = a.at(nlohmann::json::json_pointer(where)).dump();
  } catch (const nlohmann::json::exception&) {
  }
  try {
    wanted = b.at(nlohmann::json::json_pointer(where)).dump();
  } catch (const nlohmann::json::exception&) {
  }
  return where + " is " + found + " there but " + wanted + " here";
}

}  // namespace tsm
