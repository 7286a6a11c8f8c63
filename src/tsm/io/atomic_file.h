#pragma once
// Output files are written whole or not at all: the content goes to a
// temporary file in the same folder, which is then renamed over the target.
#include <stdexcept>
#include <string>

namespace tsm {

/// The output path cannot be written (bad input, exit code 2 at the CLI).
class OutputError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

/// Writes `content` to `path` atomically; throws OutputError naming the path
/// and the reason, leaving no partial file behind.
void WriteFileAtomically(const std::string& path, const std::string& content);

/// Throws OutputError unless a file could be created at `path` (the folder
/// exists and is writable); creates nothing. Used to fail before long work.
void CheckWritable(const std::string& path);
/// Creates the folder `dir` (and its parents) unless it exists, and checks a
/// file can be written in it; throws OutputError naming the folder and the
/// reason otherwise.
void MakeOutputFolder(const std::string& dir);

}  // namespace tsm
