#include "tsm/io/checkpoint_record.h"

#include <zlib.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <limits>
#include <stdexcept>

#include "tsm/io/joint_metrics_json.h"
#include "tsm/json/json_vec.h"

namespace tsm {
namespace {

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

/// "crc32:" and the 8 hex digits of the CRC-32 (zlib) of the record's JSON text.
std::string Checksum(const nlohmann::json& record) {
  const std::string text = record.dump();
  uLong crc = crc32(0L, Z_NULL, 0);
  crc = crc32(crc, reinterpret_cast<const Bytef*>(text.data()), static_cast<uInt>(text.size()));
  char hex[16];
  std::snprintf(hex, sizeof hex, "%08lx", static_cast<unsigned long>(crc));
  return std::string("crc32:") + hex;
}

}  // namespace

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

}  // namespace tsm
