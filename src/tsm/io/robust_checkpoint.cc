#include "tsm/io/robust_checkpoint.h"

#include <fcntl.h>
#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <cmath>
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
#include "tsm/spec/json_vec.h"
#include "tsm/spec/spec_error.h"

namespace tsm {
namespace {

constexpr const char* kFormat = "tsm-robust/1";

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

VariantRecord ParseVariant(const nlohmann::json& j) {
  VariantRecord v;
  v.status = j.at("status").get<std::string>();
  const nlohmann::json& joints = j.at("joints");
  v.max_lumped_disturbance = Vec::Zero(static_cast<Eigen::Index>(joints.size()));
  for (size_t i = 0; i < joints.size(); ++i) {
    v.joints.push_back(JointMetricsFromJson(joints[i]));
    const nlohmann::json& d = joints[i].at("max_lumped_disturbance");
    v.max_lumped_disturbance(static_cast<Eigen::Index>(i)) =
        d.is_null() ? std::numeric_limits<double>::infinity() : d.get<double>();
  }
  for (const nlohmann::json& signals : j.at("envelope")) {
    std::array<std::vector<int>, kEnvelopeSignals> e;
    if (signals.size() != kEnvelopeSignals) throw std::runtime_error("bad envelope");
    for (int k = 0; k < kEnvelopeSignals; ++k) e[k] = signals[k].get<std::vector<int>>();
    v.envelope.push_back(std::move(e));
  }
  if (v.envelope.size() != v.joints.size()) throw std::runtime_error("bad envelope");
  return v;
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

nlohmann::json ParseHeader(const std::string& path, const std::vector<std::string>& lines) {
  nlohmann::json header;
  try {
    if (!lines.empty()) header = nlohmann::json::parse(lines.front());
  } catch (const nlohmann::json::exception&) {
  }
  if (!header.is_object() || header.value("checkpoint", "") != kFormat) {
    throw SpecError(path, "line 1",
                    std::string("expected a robustness checkpoint header {\"checkpoint\": \"") +
                        kFormat + "\", ...}; not a checkpoint of this tool");
  }
  return header;
}

/// The record on line i (0-based) of a checkpoint holding `variants` variants;
/// SpecError naming the file and line when it is malformed.
SampleRecord ParseLine(const std::string& path, const std::vector<std::string>& lines, size_t i,
                       size_t variants) {
  try {
    SampleRecord r = ParseSampleRecord(lines[i]);
    if (r.variants.size() != variants) throw std::runtime_error("wrong variant count");
    return r;
  } catch (const std::runtime_error& e) {
    throw SpecError(path, "line " + std::to_string(i + 1), e.what());
  }
}

/// Where two headers first differ, for the message.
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

}  // namespace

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
  return SampleRecordJson(outcome).dump();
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
  r.line = j.dump();
  return r;
}

SampleRecord ParseSampleRecord(const std::string& line) {
  try {
    const nlohmann::json j = nlohmann::json::parse(line);
    SampleRecord r;
    r.index = j.at("index").get<std::uint64_t>();
    r.sample = j.at("sample");
    for (const nlohmann::json& v : j.at("variants")) r.variants.push_back(ParseVariant(v));
    r.line = line;
    return r;
  } catch (const nlohmann::json::exception& e) {
    throw std::runtime_error(std::string("malformed sample record: ") + e.what());
  }
}

std::string CheckpointText(const CheckpointContent& content) {
  std::string text = content.header.dump() + "\n";
  for (const SampleRecord& r : content.records) text += r.line + "\n";
  return text;
}

CheckpointContent ReadCheckpoint(const std::string& path, int threads) {
  const std::string text = ReadAll(path);
  if (text.empty()) {
    throw SpecError(path, "line 1",
                    "no robustness checkpoint here (missing or empty file): expected a folder "
                    "written by tsm-tune robust");
  }
  const std::vector<std::string> lines = CompleteLines(text);
  CheckpointContent c;
  c.header = ParseHeader(path, lines);
  const size_t expected_variants = c.header.at("config").at("variants").size();
  std::vector<std::uint64_t> line_numbers;
  for (std::uint64_t i = 1; i < lines.size(); ++i) line_numbers.push_back(i);
  std::vector<SampleRecord> parsed(lines.size());
  const std::function<SampleRecord(std::uint64_t)> parse = [&](std::uint64_t i) {
    return ParseLine(path, lines, i, expected_variants);
  };
  const std::function<void(std::uint64_t, SampleRecord &&)> keep =
      [&](std::uint64_t i, SampleRecord&& r) { parsed[i] = std::move(r); };
  ThreadPool pool(threads);
  ForEachIndex(pool, line_numbers, parse, keep);
  std::map<std::uint64_t, SampleRecord> by_index;
  for (size_t i = 1; i < parsed.size(); ++i)
    by_index.emplace(parsed[i].index, std::move(parsed[i]));
  for (auto& [index, r] : by_index) c.records.push_back(std::move(r));
  return c;
}

nlohmann::json CheckpointHeader(const nlohmann::json& config, const Shard& shard) {
  return {{"checkpoint", kFormat}, {"config", config}, {"shard", shard.ToString()}};
}

CheckpointWriter::CheckpointWriter(const std::string& path, const nlohmann::json& header)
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
    const size_t variants = found.at("config").at("variants").size();
    for (size_t i = 1; i < lines.size(); ++i) {
      SampleRecord r = ParseLine(path, lines, i, variants);
      if (done_.insert(r.index).second) resumed_.push_back(std::move(r));
    }
    if (complete < text.size() && truncate(path.c_str(), static_cast<off_t>(complete)) != 0) {
      throw OutputError("cannot cut the torn last line of " + path + ": " + std::strerror(errno));
    }
  }
  fd_ = open(path.c_str(), O_WRONLY | O_APPEND | O_CREAT | O_CLOEXEC, 0644);
  if (fd_ < 0) throw OutputError("cannot write " + path + ": " + std::strerror(errno));
  if (text.empty()) Append(header.dump());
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
