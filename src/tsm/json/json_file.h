#pragma once
// JSON files and text read with messages that name the file: what every
// reader of a spec, gains file, checkpoint or report starts from.
#include <nlohmann/json.hpp>
#include <string>

namespace tsm {

/// Reads a JSON file; throws SpecError for a missing, empty or malformed file.
nlohmann::json ReadJsonFile(const std::string& path);
/// The same for the file's content (`path` is used in messages).
nlohmann::json ParseJsonText(const std::string& text, const std::string& path);

}  // namespace tsm
