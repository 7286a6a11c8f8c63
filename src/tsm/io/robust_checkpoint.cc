#include "tsm/io/robust_checkpoint.h"

#include <fcntl.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>
#include <optional>

#include "tsm/common/error.h"
#include "tsm/io/atomic_file.h"
#include "tsm/json/json_text.h"
#include "tsm/json/spec_error.h"

namespace tsm {

nlohmann::json CheckpointHeader(const nlohmann::json& config, const Shard& shard) {
  return {
      {"checkpoint", checkpoint_lines::kFormat}, {"config", config}, {"shard", shard.ToString()}};
}

CheckpointWriter::CheckpointWriter(const std::string& path, const nlohmann::json& header,
                                   const std::function<bool(std::uint64_t)>& owns)
    : path_(path) {
  using namespace checkpoint_lines;
  const std::string text = ReadAll(path);
  if (!text.empty()) {
    const std::vector<std::string> lines = CompleteLines(text);
    const nlohmann::json found = ParseHeader(path, lines);
    const std::string diff = FirstDifference(found, header);
    if (!diff.empty()) {
      throw SpecError(
          path, "line 1",
          "this folder holds another study (" + diff + "); use another output folder or remove it");
    }
    const size_t complete = text.rfind('\n') + 1;
    const RecordShape shape = ShapeOf(path, found);
    std::string kept = lines.front() + "\n";
    for (size_t i = 1; i < lines.size(); ++i) {
      std::string why;
      std::optional<SampleRecord> r = TryParseLine(lines, i, shape, why);
      if (r && !owns(r->index)) r.reset(), why = "not a sample of this study's shard";
      if (!r) {  // a sample is a pure function of (seed, index): it runs again
        rejected_.push_back(Rejected(path, lines, i, why));
        continue;
      }
      if (!done_.insert(r->index).second) continue;  // a duplicate: the first is kept
      kept += lines[i] + "\n";
      resumed_.push_back(std::move(*r));
    }
    // Drop what is not kept (a torn last line, rejected records, duplicates) at once.
    if (complete < text.size() || kept.size() != complete) WriteFileAtomically(path, kept);
  }
  fd_ = open(path.c_str(), O_WRONLY | O_APPEND | O_CREAT | O_CLOEXEC, 0644);
  if (fd_ < 0) throw OutputError("cannot write " + path + ": " + std::strerror(errno));
  if (text.empty()) Append(JsonText(header));
}

CheckpointWriter::~CheckpointWriter() {
  if (fd_ >= 0) close(fd_);
}

void CheckpointWriter::Append(const std::string& line) {
  const std::string data = line + "\n";
  size_t written = 0;
  while (written < data.size()) {
    const ssize_t n = write(fd_, data.data() + written, data.size() - written);
    if (n < 0 && errno == EINTR) continue;
    if (n <= 0) throw OutputError("cannot append to " + path_ + ": " + std::strerror(errno));
    written += static_cast<size_t>(n);
  }
}

}  // namespace tsm
