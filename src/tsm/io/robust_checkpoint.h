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
// Envelope values are stored as round(100·log10(x)), x clamped to
// [1e-30, 1e30] (NaN as 1e30): 0.01-decade
// (2.3 %) resolution, integers, so the file stays small and exact.
#include <array>
#include <cstdint>
#include <functional>
#include <nlohmann/json.hpp>
#include <optional>
#include <set>
#include <string>
#include <vector>

#include "tsm/robust/sample_run.h"

namespace tsm {

/// `--shard K/N`: the samples i with i mod N = K − 1 (K in 1..N).
struct Shard {
  std::uint64_t k = 1, n = 1;
  bool Owns(std::uint64_t index) const { return index % n == k - 1; }
  std::string ToString() const { return std::to_string(k) + "/" + std::to_string(n); }
};
/// Parses "K/N" (1 <= K <= N); throws InvalidArgument("--shard", ...).
Shard ParseShard(const std::string& text);

struct VariantRecord {
  std::string status;
  std::vector<JointMetrics> joints;
  Vec max_lumped_disturbance;
  /// envelope[joint][signal][bin], quantized (see above).
  std::vector<std::array<std::vector<int>, kEnvelopeSignals>> envelope;
};

struct SampleRecord {
  std::uint64_t index = 0;
  nlohmann::json sample;  ///< the drawn parameters (for the report)
  std::vector<VariantRecord> variants;
  std::string line;               ///< the checkpoint line it was read from
  std::uint64_t source_line = 0;  ///< its line number in the file (1-based; 0: not read)
};

/// A checkpoint line that is no record (malformed, or failing its checksum):
/// its sample is recomputed, never trusted.
struct RejectedLine {
  std::string message;  ///< "DIR/samples.jsonl: line 6 (sample 4): checksum mismatch ..."
  std::optional<std::uint64_t> index;  ///< the sample it names, when it names one
};

/// The quantized envelope value of x >= 0, and back.
int QuantizeEnvelope(double x);
double EnvelopeValue(int quantized);

/// The checkpoint record of a finished sample, as JSON.
nlohmann::json SampleRecordJson(const SampleOutcome& outcome);
/// One checkpoint line (no newline) for a finished sample.
std::string SampleRecordLine(const SampleOutcome& outcome);
/// The record of a finished sample, equal to ParseSampleRecord of its line
/// (values JSON cannot hold read back as +inf), without parsing it.
SampleRecord MakeSampleRecord(const SampleOutcome& outcome);
/// The record of a line; throws std::runtime_error when malformed.
SampleRecord ParseSampleRecord(const std::string& line);
/// The checkpoint line (no newline) of a record's JSON: `record` with a
/// "checksum" over the rest of it.
std::string ChecksummedLine(nlohmann::json record);

struct CheckpointContent {
  nlohmann::json header;
  std::vector<SampleRecord> records;   ///< sorted by index, one per index
  std::vector<RejectedLine> rejected;  ///< lines that are no record (ReadCheckpoint)
};

/// The checkpoint text of `content`: its header, then its records' lines.
std::string CheckpointText(const CheckpointContent& content);

/// Reads a checkpoint, parsing its lines on `threads` threads; throws
/// SpecError naming the file when it is not one (no header of this format).
/// A torn (unterminated) last line is ignored; a line that is no record goes
/// to `rejected`, a duplicated record is read once.
CheckpointContent ReadCheckpoint(const std::string& path, int threads = 1);
/// The same for a checkpoint's content (`path` is used in messages).
CheckpointContent ParseCheckpoint(const std::string& text, const std::string& path,
                                  int threads = 1);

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

/// Where two JSON values first differ ("/robustness/seed is 5 there but 6
/// here"), or "" when they are equal; `there` is what a file holds.
std::string FirstDifference(const nlohmann::json& there, const nlohmann::json& here);

/// The header line of a study.
nlohmann::json CheckpointHeader(const nlohmann::json& config, const Shard& shard);

}  // namespace tsm
