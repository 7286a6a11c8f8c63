#pragma once
// Bad input in a problem spec or gains file (exit code 2 at the CLI). The
// message names the file, the JSON path, what was expected and what was found.
#include <stdexcept>
#include <string>

namespace tsm {

class SpecError : public std::runtime_error {
 public:
  SpecError(const std::string& file, const std::string& json_path, const std::string& message)
      : std::runtime_error(file + ": " + (json_path.empty() ? "/" : json_path) + ": " + message),
        file_(file),
        json_path_(json_path) {}
  const std::string& file() const { return file_; }
  const std::string& json_path() const { return json_path_; }

 private:
  std::string file_, json_path_;
};

}  // namespace tsm
