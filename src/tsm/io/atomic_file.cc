#include "tsm/io/atomic_file.h"

#include <unistd.h>

#include <cerrno>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <fstream>

namespace tsm {
namespace {

std::string Folder(const std::string& path) {
  const std::filesystem::path parent = std::filesystem::path(path).parent_path();
  return parent.empty() ? "." : parent.string();
}

}  // namespace

void CheckWritable(const std::string& path) {
  if (path.empty()) throw OutputError("output path is empty");
  std::error_code ec;
  if (std::filesystem::is_directory(path, ec)) {
    throw OutputError(path + ": is a folder, expected a file path");
  }
  const std::string folder = Folder(path);
  if (!std::filesystem::is_directory(folder, ec)) {
    throw OutputError(
        path + ": folder " + folder +
        (std::filesystem::exists(folder, ec) ? " is not a folder" : " does not exist"));
  }
  if (access(folder.c_str(), W_OK) != 0) {
    throw OutputError(path + ": folder " + folder + " is not writable (" + std::strerror(errno) +
                      ")");
  }
}

void WriteFileAtomically(const std::string& path, const std::string& content) {
  CheckWritable(path);
  const std::string tmp = path + ".tmp." + std::to_string(getpid());
  {
    std::ofstream out(tmp, std::ios::binary | std::ios::trunc);
    if (!out)
      throw OutputError(path + ": cannot create " + tmp + " (" + std::strerror(errno) + ")");
    out << content;
    out.flush();
    if (!out) {
      out.close();
      std::remove(tmp.c_str());
      throw OutputError(path + ": write failed (disk full?)");
    }
  }
  if (std::rename(tmp.c_str(), path.c_str()) != 0) {
    const std::string why = std::strerror(errno);
    std::remove(tmp.c_str());
    throw OutputError(path + ": cannot rename the temporary file into place (" + why + ")");
  }
}

void MakeOutputFolder(const std::string& dir) {
  std::error_code ec;
  std::filesystem::create_directories(dir, ec);
  if (ec || !std::filesystem::is_directory(dir)) {
    throw OutputError("cannot create the output folder " + dir + ": " +
                      (ec ? ec.message() : "it exists and is not a folder"));
  }
  CheckWritable((std::filesystem::path(dir) / "probe").string());
}

}  // namespace tsm
