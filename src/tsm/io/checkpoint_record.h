#pragma once
// The record of one finished sample of a robustness study, as its
// checkpoint line holds it: JSON with a "checksum" (CRC-32 of the rest of
// it), written from a sample's outcome and parsed back.
//
// Envelope values are stored as round(100·log10(x)), x clamped to
// [1e-30, 1e30] (NaN as 1e30): 0.01-decade
// (2.3 %) resolution, integers, so the file stays small and exact.
#include <array>
#include <cstdint>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "tsm/robust/sample_run.h"

namespace tsm {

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

}  // namespace tsm
