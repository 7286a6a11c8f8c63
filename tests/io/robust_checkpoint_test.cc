// The robustness checkpoint format (tsm/io/robust_checkpoint.h): envelope
// quantization, shards, records built from an outcome equal to records
// parsed from its line, and records and headers that are refused.
#include "tsm/io/robust_checkpoint.h"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>

#include "tsm/common/error.h"
#include "tsm/json/spec_error.h"

namespace tsm {
namespace {

TEST(RobustCheckpointTest, EnvelopeQuantizationIsAHundredthOfADecade) {
  EXPECT_EQ(QuantizeEnvelope(1.0), 0);
  EXPECT_EQ(QuantizeEnvelope(10.0), 100);
  EXPECT_EQ(QuantizeEnvelope(3.2e-4), -349);  // 100 log10(3.2e-4) = -349.48
  EXPECT_EQ(QuantizeEnvelope(0.0), -3000);    // floored at 1e-30
  EXPECT_EQ(QuantizeEnvelope(1e-40), -3000);
  EXPECT_DOUBLE_EQ(EnvelopeValue(0), 1.0);
  EXPECT_NEAR(EnvelopeValue(-50), 1.0 / std::sqrt(10.0), 1e-15);
  for (double x : {1e-9, 3e-5, 0.00032, 0.7, 42.0, 1.5e6}) {
    EXPECT_NEAR(EnvelopeValue(QuantizeEnvelope(x)) / x, 1.0, 0.0116) << x;  // 10^0.005 − 1
  }
}

TEST(RobustCheckpointTest, ParseShard) {
  const Shard s = ParseShard("2/8");
  EXPECT_EQ(s.k, 2u);
  EXPECT_EQ(s.n, 8u);
  EXPECT_EQ(s.ToString(), "2/8");
  EXPECT_TRUE(s.Owns(1));
  EXPECT_TRUE(s.Owns(9));
  EXPECT_FALSE(s.Owns(2));
  EXPECT_TRUE(Shard{}.Owns(12345));
  for (const char* bad : {"", "3/2", "0/4", "x", "1/0", "1/", "/2", " 1/2", "1/2/3", "-1/2"}) {
    try {
      ParseShard(bad);
      ADD_FAILURE() << "\"" << bad << "\" accepted";
    } catch (const InvalidArgument& e) {
      EXPECT_EQ(e.field(), "--shard") << bad;
    }
  }
}

/// An outcome with the values JSON cannot hold: +inf, NaN, an unheld time.
SampleOutcome AwkwardOutcome() {
  constexpr double kInf = std::numeric_limits<double>::infinity();
  const double nan = std::nan("");
  SampleOutcome o;
  o.sample.index = 7;
  o.sample.link_factors = Vec::Constant(2, 1.05);
  o.sample.amplitude_fraction = Vec::Constant(2, 0.5);
  o.sample.q0_offset = o.sample.qdot0_offset = Vec::Zero(2);
  o.sample.noise_sigma_q = o.sample.noise_sigma_qdot = Vec::Zero(2);
  for (SimulationStatus status : {SimulationStatus::kOk, SimulationStatus::kDiverged}) {
    VariantOutcome v;
    v.status = status;
    JointMetrics a, b;
    a.settle_time_q = 2.5;
    a.final_abs_q_error = 1.0 / 3.0;
    a.peak_torque = kInf;
    b.chattering_index = nan;
    b.reach_time_s = 0.125;
    v.joints = {a, b};
    v.max_lumped_disturbance = Vec(2);
    v.max_lumped_disturbance << 2.75, nan;
    for (int j = 0; j < 2; ++j) {
      std::array<std::vector<double>, kEnvelopeSignals> e;
      for (auto& bins : e) bins = {0.0, 1e-3, kInf, nan};
      v.envelope.push_back(e);
    }
    o.variants.push_back(v);
  }
  return o;
}

void ExpectSame(double a, double b, const char* what) {
  EXPECT_TRUE(a == b || (std::isnan(a) && std::isnan(b))) << what << ": " << a << " vs " << b;
}

TEST(RobustCheckpointTest, RecordOfAnOutcomeEqualsTheRecordOfItsLine) {
  const SampleOutcome outcome = AwkwardOutcome();
  const SampleRecord made = MakeSampleRecord(outcome);
  const SampleRecord parsed = ParseSampleRecord(SampleRecordLine(outcome));
  EXPECT_EQ(made.line, SampleRecordLine(outcome));
  EXPECT_EQ(made.index, parsed.index);
  EXPECT_EQ(made.sample, parsed.sample);
  ASSERT_EQ(made.variants.size(), parsed.variants.size());
  for (size_t v = 0; v < made.variants.size(); ++v) {
    const VariantRecord &a = made.variants[v], &b = parsed.variants[v];
    EXPECT_EQ(a.status, b.status);
    EXPECT_EQ(a.envelope, b.envelope);
    ASSERT_EQ(a.joints.size(), b.joints.size());
    for (size_t j = 0; j < a.joints.size(); ++j) {
      const int i = static_cast<int>(j);
      ExpectSame(a.max_lumped_disturbance(i), b.max_lumped_disturbance(i), "lumped d");
      const JointMetrics &x = a.joints[j], &y = b.joints[j];
      EXPECT_EQ(x.settle_time_q, y.settle_time_q);
      EXPECT_EQ(x.settle_time_qdot, y.settle_time_qdot);
      EXPECT_EQ(x.reach_time_s, y.reach_time_s);
      ExpectSame(x.final_abs_q_error, y.final_abs_q_error, "final |q err|");
      ExpectSame(x.peak_torque, y.peak_torque, "peak torque");
      ExpectSame(x.chattering_index, y.chattering_index, "chattering");
      ExpectSame(x.rms_torque, y.rms_torque, "rms torque");
    }
  }
  // Non-finite values read back as +inf, never NaN.
  EXPECT_EQ(made.variants[0].joints[1].chattering_index, std::numeric_limits<double>::infinity());
  EXPECT_EQ(made.variants[0].max_lumped_disturbance(1), std::numeric_limits<double>::infinity());
}

/// The header of a study whose records look like AwkwardOutcome's: 2
/// variants, 2 joints, 4 envelope bins, index 7 of 10 samples.
nlohmann::json AwkwardHeader() {
  const nlohmann::json config = {{"dof", 2},
                                 {"variants", {nlohmann::json::object(), nlohmann::json::object()}},
                                 {"robustness", {{"samples", 10}, {"trace_bins", 4}}}};
  return CheckpointHeader(config, Shard{});
}

/// The message of the SpecError reading `text` throws at `where`.
std::string Refusal(const std::string& text, const std::string& where) {
  try {
    ParseCheckpoint(text, "samples.jsonl");
    ADD_FAILURE() << "accepted\n" << text;
  } catch (const SpecError& e) {
    EXPECT_EQ(e.json_path(), where) << e.what();
    return e.what();
  }
  return "";
}

/// The message of the one line reading `text` rejects (a sample to recompute).
std::string Rejection(const std::string& text) {
  const CheckpointContent c = ParseCheckpoint(text, "samples.jsonl");
  EXPECT_TRUE(c.records.empty()) << "accepted\n" << text;
  if (c.rejected.size() != 1) {
    ADD_FAILURE() << c.rejected.size() << " lines rejected\n" << text;
    return "";
  }
  EXPECT_EQ(c.rejected[0].index, 7u);
  return c.rejected[0].message;
}

TEST(RobustCheckpointTest, ParsesItsOwnText) {
  const std::string line = SampleRecordLine(AwkwardOutcome());
  const CheckpointContent c = ParseCheckpoint(AwkwardHeader().dump() + "\n" + line + "\n", "x");
  ASSERT_EQ(c.records.size(), 1u);
  EXPECT_EQ(c.records[0].index, 7u);
  EXPECT_EQ(c.records[0].line, line);
}

// A record with a valid checksum that does not fit its header's study (the
// report indexes its joints and bins by the header's): found by fuzzing. It
// is rejected like a record that fails its checksum.
TEST(RobustCheckpointTest, RecordThatDoesNotFitTheHeaderIsRejected) {
  const std::string line = SampleRecordLine(AwkwardOutcome()) + "\n";
  struct Case {
    const char* pointer;
    nlohmann::json value;
    const char* why;
  };
  const Case cases[] = {
      {"/config/dof", 3, "a variant with 2 joints, the header has 3"},
      {"/config/robustness/trace_bins", 5, "an envelope of 4 bins, the header's trace_bins is 5"},
      {"/config/robustness/samples", 5, "sample 7 is beyond the study's 5 samples"},
      {"/config/variants", nlohmann::json::array({nlohmann::json::object()}),
       "wrong variant count"},
  };
  for (const Case& c : cases) {
    nlohmann::json header = AwkwardHeader();
    header[nlohmann::json::json_pointer(c.pointer)] = c.value;
    const std::string m = Rejection(header.dump() + "\n" + line);
    EXPECT_NE(m.find(std::string("samples.jsonl: line 2 (sample 7): ") + c.why), std::string::npos)
        << m;
  }
}

TEST(RobustCheckpointTest, HeaderWithoutItsStudyIsRefused) {
  nlohmann::json header = AwkwardHeader();
  header["config"]["dof"] = 1e30;  // no integer cast of it
  EXPECT_NE(Refusal(header.dump() + "\n", "line 1: /config/dof").find("an integer in [1, 7]"),
            std::string::npos);
  header.erase("config");
  Refusal(header.dump() + "\n", "line 1: /config");
  header = AwkwardHeader();
  header["checkpoint"] = 2;  // not a string: no header either
  Refusal(header.dump() + "\n", "line 1");
}

}  // namespace
}  // namespace tsm
