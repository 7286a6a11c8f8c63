#include "tsm/json/json_file.h"

#include <filesystem>
#include <fstream>
#include <sstream>

#include "tsm/json/spec_error.h"

namespace tsm {

nlohmann::json ReadJsonFile(const std::string& path) {
  std::error_code ec;
  if (std::filesystem::is_directory(path, ec)) {
    throw SpecError(path, "", "is a folder, expected a JSON file");
  }
  std::ifstream in(path, std::ios::binary);
  if (!in) throw SpecError(path, "", "cannot open the file (does it exist and is it readable?)");
  std::stringstream buffer;
  buffer << in.rdbuf();
  return ParseJsonText(buffer.str(), path);
}

nlohmann::json ParseJsonText(const std::string& text, const std::string& path) {
  if (text.find_first_not_of(" \t\r\n") == std::string::npos) {
    throw SpecError(path, "", "expected a JSON object, found an empty file");
  }
  try {
    return nlohmann::json::parse(text);
  } catch (const nlohmann::json::exception& e) {  // also a number beyond double (out_of_range)
    throw SpecError(path, "", std::string("malformed JSON: ") + e.what());
  }
}

}  // namespace tsm
