#pragma once
// Reading a robustness checkpoint back: its header line, then one record a
// line, each checked against its checksum and the header's shape; a line
// that is no record is rejected, never trusted.
#include <cstdint>
#include <nlohmann/json.hpp>
#include <optional>
#include <string>
#include <vector>

#include "tsm/io/checkpoint_record.h"

namespace tsm {

/// A checkpoint line that is no record (malformed, or failing its checksum):
/// its sample is recomputed, never trusted.
struct RejectedLine {
  std::string message;  ///< "DIR/samples.jsonl: line 6 (sample 4): checksum mismatch ..."
  std::optional<std::uint64_t> index;  ///< the sample it names, when it names one
};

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

/// The pieces of the reader that the writer's resume (CheckpointWriter)
/// takes a checkpoint's lines with; not for other callers.
namespace checkpoint_lines {

// Version 2 gave every record a checksum (version 1 folders are refused).
constexpr const char* kFormat = "tsm-robust/2";

/// What every record of a checkpoint has as its header says: an index below
/// the study's samples, its variants, joints and envelope bins (the report
/// indexes them).
struct RecordShape {
  std::uint64_t samples = 0;
  size_t variants = 0;
  size_t joints = 0;
  size_t bins = 0;
};

/// The shape of the records of `header`; SpecError at line 1 when the
/// header's configuration does not give one.
RecordShape ShapeOf(const std::string& path, const nlohmann::json& header);

std::string ReadAll(const std::string& path);

/// The complete (newline-terminated) lines of `text`.
std::vector<std::string> CompleteLines(const std::string& text);

/// Line i (0-based) of `path` as a rejected line: "PATH: line 17 (sample 15): WHY".
RejectedLine Rejected(const std::string& path, const std::vector<std::string>& lines, size_t i,
                      const std::string& why);

nlohmann::json ParseHeader(const std::string& path, const std::vector<std::string>& lines);

/// The record on line i (0-based) of a checkpoint whose records have
/// `shape`; empty, with the reason in `why`, when it is malformed, fails its
/// checksum or does not fit the shape.
std::optional<SampleRecord> TryParseLine(const std::vector<std::string>& lines, size_t i,
                                         const RecordShape& shape, std::string& why);

}  // namespace checkpoint_lines

}  // namespace tsm
