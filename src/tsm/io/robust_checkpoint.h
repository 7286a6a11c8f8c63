#pragma once
// The checkpoint of a robustness study: DIR/samples.jsonl, JSON lines. The
// first line is the header {"checkpoint": "tsm-robust/2", "config": ...,
// "shard": "K/N"}; each further line is one finished sample with a
// "checksum" (CRC-32 of the rest of its JSON), appended with a single write
// as soon as it completes (so kill -9 loses at most the samples in flight).
// On resume a torn last line, a duplicate, or a line that does not parse or
// fails its checksum is dropped and its sample runs again. Reports are always
// built from the records as read back, so an interrupted and resumed study,
// a merged set of shards and one uninterrupted run give the same report.
//
// The pieces, each in its own header, included here: the record of a sample
// and its envelope values (tsm/io/checkpoint_record.h), reading the lines back
// (tsm/io/checksummed_lines.h), the shard of a run (tsm/io/shard.h) and the
// difference of two headers (tsm/io/json_diff.h).
#include <cstdint>
#include <functional>
#include <nlohmann/json.hpp>
#include <set>
#include <string>
#include <vector>

#include "tsm/io/checkpoint_record.h"
#include "tsm/io/checksummed_lines.h"
#include "tsm/io/json_diff.h"
#include "tsm/io/shard.h"

namespace tsm {

/// An open checkpoint to append to.
class CheckpointWriter {
 public:
  /// Creates `path` with `header`, or resumes it: the header must be equal
  /// (else SpecError saying what differs). A torn last line, a duplicated
  /// record and a line that is no record (rejected()), or the record of a
  /// sample `owns` says is not the study's, are dropped from the file
  /// (rewritten atomically).
  CheckpointWriter(const std::string& path, const nlohmann::json& header,
                   const std::function<bool(std::uint64_t)>& owns);
  ~CheckpointWriter();
  CheckpointWriter(const CheckpointWriter&) = delete;
  CheckpointWriter& operator=(const CheckpointWriter&) = delete;

  /// Indices already in the file.
  const std::set<std::uint64_t>& done() const { return done_; }
  /// The records already in the file (in file order); moved out by the caller.
  std::vector<SampleRecord>& resumed() { return resumed_; }
  /// Lines dropped on resume because they are no record. Their samples are
  /// not in done(), so they run again.
  const std::vector<RejectedLine>& rejected() const { return rejected_; }
  /// Appends one record line (one write(2)).
  void Append(const std::string& line);

 private:
  std::string path_;
  int fd_ = -1;
  std::set<std::uint64_t> done_;
  std::vector<SampleRecord> resumed_;
  std::vector<RejectedLine> rejected_;
};

/// The header line of a study.
nlohmann::json CheckpointHeader(const nlohmann::json& config, const Shard& shard);

}  // namespace tsm
