// JSON documents as text, at the edge where they are printed or written.
#pragma once

#include <nlohmann/json.hpp>
#include <string>

namespace tsm {

/// `j` (a nlohmann::json or ordered_json, which keeps its key order) as
/// text (`indent` < 0: one line). A string that is not UTF-8 — a file name
/// from the command line — is written with U+FFFD for its invalid bytes
/// instead of failing the whole output.
template <typename Json>
std::string JsonText(const Json& j, int indent = -1) {
  return j.dump(indent, ' ', false, Json::error_handler_t::replace);
}

}  // namespace tsm
