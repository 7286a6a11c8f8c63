#include "tsm/io/robust_checkpoint.h"

#include <fcntl.h>
#include <unistd.h>
#include <zlib.h>

#include <algorithm>
#include <cerrno>
#include <cmath>
#include <cstdlib>
#include <cstring>
#include <fstream>
#include <limits>
#include <map>
#include <optional>
#include <sstream>

#include "tsm/common/error.h"
#include "tsm/common/thread_pool.h"
#include "tsm/io/atomic_file.h"
#include "tsm/io/joint_metrics_json.h"
#include "tsm/json/json_node.h"
#include "tsm/json/json_text.h"
#include "tsm/json/json_vec.h"
#include "tsm/robust/sampling.h"
#include "tsm/json/spec_error.h"

namespace tsm {
namespace {

// Version 2 gave every record a checksum (version 1 folders are refused).
constexpr const char* kFormat = "tsm-robust/2";

nlohmann::json SampleJson(const Sample& s) {
  return {{"family", ToString(s.family)},
          {"link_factors", ToJson(s.link_factors)},
          {"amplitude_fraction", ToJson(s.amplitude_fraction)},
          {"q0_offset", ToJson(s.q0_offset)},
          {"qdot0_offset", ToJson(s.qdot0_offset)},
          {"noise_sigma_q", ToJson(s.noise_sigma_q)},
          {"noise_sigma_qdot", ToJson(s.noise_sigma_qdot)}};
}

nlohmann::json VariantJson(const VariantOutcome& v) {
  nlohmann::json joints = nlohmann::json::array(), envelope = nlohmann::json::array();
  for (size_t j = 0; j < v.joints.size(); ++j) {
    nlohmann::json m = ToJson(v.joints[j]);
    m["max_lumped_disturbance"] = v.max_lumped_disturbance(static_cast<int>(j));
    joints.push_back(std::move(m));
    nlohmann::json signals = nlohmann::json::array();
    for (const std::vector<double>& bins : v.envelope[j]) {
      std::vector<int> q(bins.size());
      for (size_t b = 0; b < bins.size(); ++b) q[b] = QuantizeEnvelope(bins[b]);
      signals.push_back(q);
    }
    envelope.push_back(std::move(signals));
  }
  return {{"status", ToString(v.status)}, {"joints", joints}, {"envelope", envelope}};
}

/// A quantized envelope value: an integer within the range QuantizeEnvelope
/// gives (a cast of a larger JSON number to int is undefined).
int EnvelopeInt(const nlohmann::json& j) {
  constexpr std::int64_t kLimit = 3000;  // 100·log10(1e30)
  const bool ok = j.is_number_unsigned()  ? j.get<std::uint64_t>() <= kLimit
                  : j.is_number_integer() ? std::abs(j.get<std::int64_t>()) <= kLimit
                                          : false;
  if (!ok) throw std::runtime_error("bad envelope: expected integers in [-3000, 3000]");
  return static_cast<int>(j.get<std::int64_t>());
}

VariantRecord ParseVariant(const nlohmann::json& j) {
  VariantRecord v;
  v.status = j.at("status").get<std::string>();
  const nlohmann::json& joints = j.at("joints");
  if (!joints.is_array() || joints.size() > static_cast<size_t>(kMaxDof)) {
    throw std::runtime_error("bad joints: expected a list of 1 to " + std::to_string(kMaxDof));
  }
  v.max_lumped_disturbance = Vec::Zero(static_cast<Eigen::Index>(joints.size()));
  for (size_t i = 0; i < joints.size(); ++i) {
    v.joints.push_back(JointMetricsFromJson(joints[i]));
    const nlohmann::json& d = joints[i].at("max_lumped_disturbance");
    v.max_lumped_disturbance(static_cast<Eigen::Index>(i)) =
        d.is_null() ? std::numeric_limits<double>::infinity() : d.get<double>();
  }
  for (const nlohmann::json& signals : j.at("envelope")) {
    std::array<std::vector<int>, kEnvelopeSignals> e;
    if (!signals.is_array() || signals.size() != kEnvelopeSignals) {
      throw std::runtime_error("bad envelope");
    }
    for (int k = 0; k < kEnvelopeSignals; ++k) {
      if (!signals[k].is_array()) throw std::runtime_error("bad envelope");
      for (const nlohmann::json& x : signals[k]) e[k].push_back(EnvelopeInt(x));
    }
    v.envelope.push_back(std::move(e));
  }
  if (v.envelope.size() != v.joints.size()) throw std::runtime_error("bad envelope");
  return v;
}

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
RecordShape ShapeOf(const std::string& path, const nlohmann::json& header) {
  const JsonNode config = JsonNode(header, path, "line 1: ").At("config");
  return {
      static_cast<std::uint64_t>(
          config.At("robustness").At("samples").Integer(1, static_cast<long long>(kMaxSamples))),
      config.At("variants").ArraySize(), static_cast<size_t>(config.At("dof").Integer(1, kMaxDof)),
      static_cast<size_t>(config.At("robustness").At("trace_bins").Integer(1, 10000))};
}

/// Why record `r` does not fit `shape`, or "" when it does.
std::string Misfit(const SampleRecord& r, const RecordShape& shape) {
  const auto count = [](size_t n, const char* what) {
    return std::to_string(n) + " " + what + (n == 1 ? "" : "s");
  };
  if (r.index >= shape.samples) {
    return "sample " + std::to_string(r.index) + " is beyond the study's " +
           std::to_string(shape.samples) + " samples";
  }
  if (r.variants.size() != shape.variants) {
    return "wrong variant count: " + count(r.variants.size(), "variant") + ", the header has " +
           std::to_string(shape.variants);
  }
  for (const VariantRecord& v : r.variants) {
    if (v.joints.size() != shape.joints) {
      return "a variant with " + count(v.joints.size(), "joint") + ", the header has " +
             std::to_string(shape.joints);
    }
    for (const auto& signals : v.envelope) {
      for (const std::vector<int>& bins : signals) {
        if (bins.size() != shape.bins) {
          return "an envelope of " + count(bins.size(), "bin") + ", the header's trace_bins is " +
                 std::to_string(shape.bins);
        }
      }
    }
  }
  if (r.sample.at("link_factors").size() != shape.joints) {
    return "sample.link_factors for another joint count than the header's " +
           count(shape.joints, "joint");
  }
  return "";
}

std::string ReadAll(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

/// The complete (newline-terminated) lines of `text`.
std::vector<std::string> CompleteLines(const std::string& text) {
  std::vector<std::string> lines;
  size_t start = 0;
  for (size_t end; (end = text.find('\n', start)) != std::string::npos; start = end + 1) {
    lines.push_back(text.substr(start, end - start));
  }
  return lines;
}

/// "crc32:" and the 8 hex digits of the CRC-32 (zlib) of the record's JSON text.
std::string Checksum(const nlohmann::json& record) {
  const std::string text = record.dump();
  uLong crc = crc32(0L, Z_NULL, 0);
  crc = crc32(crc, reinterpret_cast<const Bytef*>(text.data()), static_cast<uInt>(text.size()));
  char hex[16];
  std::snprintf(hex, sizeof hex, "%08lx", static_cast<unsigned long>(crc));
  return std::string("crc32:") + hex;
}

/// The sample index a line names, if it parses far enough to name one.
std::optional<std::uint64_t> IndexOf(const std::string& line) {
  const nlohmann::json j = nlohmann::json::parse(line, nullptr, /*allow_exceptions=*/false);
  if (j.is_object() && j.contains("index") && j["index"].is_number_unsigned())
    return j["index"].get<std::uint64_t>();
  return std::nullopt;
}

/// Line i (0-based) of `path` as a rejected line: "PATH: line 17 (sample 15): WHY".
RejectedLine Rejected(const std::string& path, const std::vector<std::string>& lines, size_t i,
                      const std::string& why) {
  RejectedLine r{path + ": line " + std::to_string(i + 1), IndexOf(lines[i])};
  if (r.index) r.message += " (sample " + std::to_string(*r.index) + ")";
  r.message += ": " + why;
  return r;
}

nlohmann::json ParseHeader(const std::string& path, const std::vector<std::string>& lines) {
  nlohmann::json header;
  try {
    if (!lines.empty()) header = nlohmann::json::parse(lines.front());
  } catch (const nlohmann::json::exception&) {
  }
  const auto format = [&] {  // "" unless a string ("checkpoint": 1 is no header either)
    return header.is_object() && header.contains("checkpoint") && header["checkpoint"].is_string()
               ? header["checkpoint"].get<std::string>()
               : std::string();
  };
  if (format() == "tsm-robust/1") {
    throw SpecError(path, "line 1",
                    "a checkpoint of an earlier tsm-tune (tsm-robust/1, records without "
                    "checksums); run the study into a new folder");
  }
  if (format() != kFormat) {
    throw SpecError(path, "line 1",
                    std::string("expected a robustness checkpoint header {\"checkpoint\": \"") +
                        kFormat + "\", ...}; not a checkpoint of this tool");
  }
  return header;
}

/// The record on line i (0-based) of a checkpoint whose records have
/// `shape`; empty, with the reason in `why`, when it is malformed, fails its
/// checksum or does not fit the shape.
std::optional<SampleRecord> TryParseLine(const std::vector<std::string>& lines, size_t i,
                                         const RecordShape& shape, std::string& why) {
  try {
    SampleRecord r = ParseSampleRecord(lines[i]);
    r.source_line = i + 1;
    why = Misfit(r, shape);
    if (why.empty()) return r;
  } catch (const std::runtime_error& e) {
    why = e.what();
  }
  return std::nullopt;
}

}  // namespace

std::string FirstDifference(const nlohmann::json& a, const nlohmann::json& b) {
  const nlohmann::json patch = nlohmann::json::diff(a, b);
  if (patch.empty()) return "";
  const std::string where = patch[0].value("path", "/");
  std::string found = "(absent)", wanted = "(absent)";
  try {
    found = a.at(nlohmann::json::json_pointer(where)).dump();
  } catch (const nlohmann::json::exception&) {
  }
  try {
    wanted = b.at(nlohmann::json::json_pointer(where)).dump();
  } catch (const nlohmann::json::exception&) {
  }
  return where + " is " + found + " there but " + wanted + " here";
}

namespace {

/// A decimal integer of 1 to 9 digits, or nothing.
std::optional<std::uint64_t> Digits(const std::string& text) {
  if (text.empty() || text.size() > 9) return std::nullopt;
  std::uint64_t value = 0;
  for (char c : text) {
    if (c < '0' || c > '9') return std::nullopt;
    value = 10 * value + static_cast<std::uint64_t>(c - '0');
  }
  return value;
}

}  // namespace

Shard ParseShard(const std::string& text) {
  const size_t slash = text.find('/');
  if (slash != std::string::npos) {
    const auto k = Digits(text.substr(0, slash)), n = Digits(text.substr(slash + 1));
    if (k && n && *n >= 1 && *k >= 1 && *k <= *n) return Shard{*k, *n};
  }
  throw InvalidArgument("--shard",
                        "expected K/N with 1 <= K <= N (e.g. 2/8), found \"" + text + "\"");
}

int QuantizeEnvelope(double x) {
  const double clamped = std::isnan(x) ? 1e30 : std::clamp(x, 1e-30, 1e30);
  return static_cast<int>(std::lround(100.0 * std::log10(clamped)));
}

double EnvelopeValue(int quantized) { return std::pow(10.0, quantized / 100.0); }

nlohmann::json SampleRecordJson(const SampleOutcome& outcome) {
  nlohmann::json variants = nlohmann::json::array();
  for (const VariantOutcome& v : outcome.variants) variants.push_back(VariantJson(v));
  return {{"index", outcome.sample.index},
          {"sample", SampleJson(outcome.sample)},
          {"variants", variants}};
}

std::string SampleRecordLine(const SampleOutcome& outcome) {
  return ChecksummedLine(SampleRecordJson(outcome));
}

SampleRecord MakeSampleRecord(const SampleOutcome& outcome) {
  const nlohmann::json j = SampleRecordJson(outcome);
  SampleRecord r;
  r.index = outcome.sample.index;
  r.sample = j.at("sample");
  for (const VariantOutcome& v : outcome.variants) {
    VariantRecord vr;
    vr.status = ToString(v.status);
    for (const JointMetrics& m : v.joints) vr.joints.push_back(AsStored(m));
    vr.max_lumped_disturbance = v.max_lumped_disturbance.unaryExpr(
        [](double x) { return std::isfinite(x) ? x : std::numeric_limits<double>::infinity(); });
    for (const auto& signals : v.envelope) {
      std::array<std::vector<int>, kEnvelopeSignals> e;
      for (int k = 0; k < kEnvelopeSignals; ++k) {
        for (double x : signals[k]) e[k].push_back(QuantizeEnvelope(x));
      }
      vr.envelope.push_back(std::move(e));
    }
    r.variants.push_back(std::move(vr));
  }
  r.line = ChecksummedLine(j);
  return r;
}

std::string ChecksummedLine(nlohmann::json record) {
  record["checksum"] = Checksum(record);
  return record.dump();
}

SampleRecord ParseSampleRecord(const std::string& line) {
  try {
    nlohmann::json j = nlohmann::json::parse(line);
    const std::string stored = j.at("checksum").get<std::string>();
    j.erase("checksum");
    if (Checksum(j) != stored) {
      throw std::runtime_error("checksum mismatch (" + stored + " stored, " + Checksum(j) +
                               " of the content): the record was changed after it was written");
    }
    SampleRecord r;
    // Unsigned integers only: a cast of 1e30 or of -1 is no index.
    if (!j.at("index").is_number_unsigned()) throw std::runtime_error("bad index");
    r.index = j.at("index").get<std::uint64_t>();
    r.sample = j.at("sample");
    // What the report shows of a sample (report/robust_report.cc).
    r.sample.at("family").get<std::string>();
    r.sample.at("link_factors").get<std::vector<double>>();
    for (const nlohmann::json& v : j.at("variants")) r.variants.push_back(ParseVariant(v));
    r.line = line;
    return r;
  } catch (const nlohmann::json::exception& e) {
    throw std::runtime_error(std::string("malformed sample record: ") + e.what());
  }
}

std::string CheckpointText(const CheckpointContent& content) {
  std::string text = JsonText(content.header) + "\n";
  for (const SampleRecord& r : content.records) text += r.line + "\n";
  return text;
}

CheckpointContent ReadCheckpoint(const std::string& path, int threads) {
  return ParseCheckpoint(ReadAll(path), path, threads);
}

CheckpointContent ParseCheckpoint(const std::string& text, const std::string& path, int threads) {
  if (text.empty()) {
    throw SpecError(path, "line 1",
                    "no robustness checkpoint here (missing or empty file): expected a folder "
                    "written by tsm-tune robust");
  }
  const std::vector<std::string> lines = CompleteLines(text);
  CheckpointContent c;
  c.header = ParseHeader(path, lines);
  const RecordShape shape = ShapeOf(path, c.header);
  std::vector<std::uint64_t> line_numbers;
  for (std::uint64_t i = 1; i < lines.size(); ++i) line_numbers.push_back(i);
  struct Parsed {
    std::optional<SampleRecord> record;
    std::string why;
  };
  std::vector<Parsed> parsed(lines.size());
  const std::function<Parsed(std::uint64_t)> parse = [&](std::uint64_t i) {
    Parsed p;
    p.record = TryParseLine(lines, i, shape, p.why);
    return p;
  };
  const std::function<void(std::uint64_t, Parsed &&)> keep = [&](std::uint64_t i, Parsed&& p) {
    parsed[i] = std::move(p);
  };
  ThreadPool pool(threads);
  ForEachIndex(pool, line_numbers, parse, keep);
  std::map<std::uint64_t, SampleRecord> by_index;
  for (size_t i = 1; i < parsed.size(); ++i) {
    if (parsed[i].record) {
      by_index.emplace(parsed[i].record->index, std::move(*parsed[i].record));
    } else {
      c.rejected.push_back(Rejected(path, lines, i, parsed[i].why));
    }
  }
  for (auto& [index, r] : by_index) c.records.push_back(std::move(r));
  return c;
}

nlohmann::json CheckpointHeader(const nlohmann::json& config, const Shard& shard) {
  return {{"checkpoint", kFormat}, {"config", config}, {"shard", shard.ToString()}};
}

CheckpointWriter::CheckpointWriter(const std::string& path, const nlohmann::json& header,
                                   const std::function<bool(std::uint64_t)>& owns)
    : path_(path) {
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
