// Monte-Carlo sampling of a robustness study (tsm/robust/sampling.h): drawn
// parameters stay within their declared ranges, DrawSample is a pure
// function of (seed, index), every family is reachable, and
// SamplingConfig::Validate names the offending field.
#include "tsm/robust/sampling.h"

#include <gtest/gtest.h>

#include <cmath>
#include <functional>
#include <map>
#include <set>
#include <string>

#include "tsm/common/error.h"

namespace tsm {
namespace {

constexpr double kHorizon = 2.0;
constexpr double kSlack = 1e-12;  // relative, for sums of weighted amplitudes

Vec V2(double a, double b) {
  Vec v(2);
  v << a, b;
  return v;
}

// A two-joint configuration with every range non-trivial.
SamplingConfig TestConfig() {
  SamplingConfig c;
  c.link_scale = 0.2;
  c.amplitude_min = 0.3;
  c.amplitude_max = 0.9;
  c.frequency_min_hz = 0.1;
  c.frequency_max_hz = 3.0;
  c.max_sinusoids = 4;
  c.band_low_hz = 1.0;
  c.band_high_hz = 5.0;
  c.band_components = 5;
  c.q0_offset = V2(0.1, 0.05);
  c.qdot0_offset = V2(0.2, 0.0);
  c.noise_q_min = V2(1e-4, 0.0);
  c.noise_q_max = V2(2e-4, 0.0);
  c.noise_qdot_min = V2(1e-3, 1e-3);
  c.noise_qdot_max = V2(5e-3, 1e-3);
  return c;
}

const Vec kBound = V2(3.0, -2.0);  // a negative entry: amplitudes use |bound|

TEST(DrawSampleTest, ParametersStayWithinTheirRanges) {
  const SamplingConfig c = TestConfig();
  c.Validate(2);
  std::map<DisturbanceFamily, int> seen;
  for (std::uint64_t i = 0; i < 400; ++i) {
    const Sample s = DrawSample(c, kBound, kHorizon, 7, i);
    SCOPED_TRACE("sample " + std::to_string(i) + " (" + ToString(s.family) + ")");
    EXPECT_EQ(s.index, i);
    ++seen[s.family];
    ASSERT_EQ(s.link_factors.size(), 2);
    ASSERT_EQ(s.amplitude_fraction.size(), 2);
    for (int j = 0; j < 2; ++j) {
      EXPECT_GE(s.link_factors(j), 1.0 - c.link_scale);
      EXPECT_LE(s.link_factors(j), 1.0 + c.link_scale);
      EXPECT_GE(s.amplitude_fraction(j), c.amplitude_min);
      EXPECT_LE(s.amplitude_fraction(j), c.amplitude_max);
      EXPECT_LE(std::abs(s.q0_offset(j)), c.q0_offset(j));
      EXPECT_LE(std::abs(s.qdot0_offset(j)), c.qdot0_offset(j));
      EXPECT_GE(s.noise_sigma_q(j), c.noise_q_min(j));
      EXPECT_LE(s.noise_sigma_q(j), c.noise_q_max(j));
      EXPECT_GE(s.noise_sigma_qdot(j), c.noise_qdot_min(j));
      EXPECT_LE(s.noise_sigma_qdot(j), c.noise_qdot_max(j));
    }
    // The declared bounds of the signals add up to a·|bound| per joint, and
    // their sum stays within it on a time grid.
    ASSERT_FALSE(s.signals.empty());
    Vec declared = Vec::Zero(2);
    for (const auto& signal : s.signals) {
      ASSERT_EQ(signal->dof(), 2);
      declared += signal->Bound();
    }
    const Vec amplitude = s.amplitude_fraction.cwiseProduct(kBound.cwiseAbs());
    for (int j = 0; j < 2; ++j) {
      EXPECT_LE(declared(j), amplitude(j) * (1.0 + kSlack));
      EXPECT_LE(declared(j), c.amplitude_max * std::abs(kBound(j)) * (1.0 + kSlack));
    }
    for (double t = 0.0; t <= kHorizon; t += kHorizon / 200.0) {
      Vec sum = Vec::Zero(2);
      for (const auto& signal : s.signals) sum += signal->Evaluate(t);
      for (int j = 0; j < 2; ++j) {
        ASSERT_LE(std::abs(sum(j)), declared(j) * (1.0 + kSlack)) << "t = " << t;
      }
    }
    switch (s.family) {
      case DisturbanceFamily::kConstant:
        // |c| = a·bound exactly.
        ASSERT_EQ(s.signals.size(), 1u);
        for (int j = 0; j < 2; ++j) {
          EXPECT_NEAR(std::abs(s.signals[0]->Evaluate(0.3)(j)), amplitude(j), 1e-12);
        }
        break;
      case DisturbanceFamily::kSinusoids:
        EXPECT_GE(s.signals.size(), 1u);
        EXPECT_LE(s.signals.size(), static_cast<size_t>(c.max_sinusoids));
        for (int j = 0; j < 2; ++j) EXPECT_NEAR(declared(j), amplitude(j), 1e-12);
        break;
      case DisturbanceFamily::kStep: {
        // One step per joint, zero before its time (>= 0), full value by the horizon.
        ASSERT_EQ(s.signals.size(), 2u);
        for (const auto& signal : s.signals) {
          EXPECT_EQ(signal->Evaluate(-1e-9).cwiseAbs().maxCoeff(), 0.0);
          EXPECT_EQ(signal->Evaluate(kHorizon), signal->Evaluate(kHorizon + 1.0));
          EXPECT_NEAR(signal->Evaluate(kHorizon).cwiseAbs().sum(), signal->Bound().cwiseAbs().sum(),
                      1e-12);
        }
        break;
      }
      case DisturbanceFamily::kBandLimited:
        ASSERT_EQ(s.signals.size(), 1u);
        for (int j = 0; j < 2; ++j) EXPECT_NEAR(declared(j), amplitude(j), 1e-12);
        break;
    }
  }
  // 400 draws from 4 equally likely families: each appears (P(miss) ~ 4·0.75^400).
  EXPECT_EQ(seen.size(), 4u);
  for (const auto& [family, count] : seen) EXPECT_GT(count, 50) << ToString(family);
}

TEST(DrawSampleTest, StepTimesLieWithinTheHorizon) {
  const SamplingConfig c = TestConfig();
  SamplingConfig steps = c;
  steps.families = {DisturbanceFamily::kStep};
  for (std::uint64_t i = 0; i < 100; ++i) {
    const Sample s = DrawSample(steps, kBound, kHorizon, 3, i);
    ASSERT_EQ(s.family, DisturbanceFamily::kStep);
    for (const auto& signal : s.signals) {
      // The switch time by bisection on [−1, horizon]: zero before, non-zero from it on.
      ASSERT_GT(signal->Evaluate(kHorizon).cwiseAbs().maxCoeff(), 0.0) << "sample " << i;
      double lo = -1.0, hi = kHorizon;
      for (int k = 0; k < 60; ++k) {
        const double mid = 0.5 * (lo + hi);
        (signal->Evaluate(mid).cwiseAbs().maxCoeff() > 0.0 ? hi : lo) = mid;
      }
      EXPECT_GE(hi, 0.0) << "sample " << i;
      EXPECT_LE(hi, kHorizon) << "sample " << i;
    }
  }
}

TEST(DrawSampleTest, OnlyEnabledFamiliesAreDrawn) {
  SamplingConfig c = TestConfig();
  c.families = {DisturbanceFamily::kSinusoids, DisturbanceFamily::kBandLimited};
  std::set<DisturbanceFamily> seen;
  for (std::uint64_t i = 0; i < 200; ++i) seen.insert(DrawSample(c, kBound, kHorizon, 1, i).family);
  EXPECT_EQ(seen, (std::set<DisturbanceFamily>{DisturbanceFamily::kSinusoids,
                                               DisturbanceFamily::kBandLimited}));
}

TEST(DrawSampleTest, ZeroWidthRangesGiveTheirValue) {
  SamplingConfig c = TestConfig();
  c.link_scale = 0.0;
  c.amplitude_min = c.amplitude_max = 1.0;
  c.q0_offset = c.qdot0_offset = Vec::Zero(2);
  const Sample s = DrawSample(c, kBound, kHorizon, 5, 11);
  EXPECT_EQ(s.link_factors, Vec::Ones(2));
  EXPECT_EQ(s.amplitude_fraction, Vec::Ones(2));
  EXPECT_EQ(s.q0_offset, Vec::Zero(2));
  EXPECT_EQ(s.qdot0_offset, Vec::Zero(2));
  EXPECT_EQ(s.noise_sigma_q(1), 0.0);
  EXPECT_EQ(s.noise_sigma_qdot(1), 1e-3);
}

// Everything of a sample that the simulation sees, as numbers.
std::vector<double> Fingerprint(const Sample& s) {
  std::vector<double> out;
  auto add = [&out](const Vec& v) { out.insert(out.end(), v.data(), v.data() + v.size()); };
  out.push_back(static_cast<double>(s.family));
  add(s.link_factors);
  add(s.amplitude_fraction);
  add(s.q0_offset);
  add(s.qdot0_offset);
  add(s.noise_sigma_q);
  add(s.noise_sigma_qdot);
  out.push_back(static_cast<double>(s.noise_seed >> 11));
  out.push_back(static_cast<double>(s.signals.size()));
  for (const auto& signal : s.signals) {
    add(signal->Bound());
    for (double t = 0.0; t <= kHorizon; t += 0.1) add(signal->Evaluate(t));
  }
  return out;
}

TEST(DrawSampleTest, IsAPureFunctionOfSeedAndIndex) {
  const SamplingConfig c = TestConfig();
  // The same (seed, index) in any order gives identical values.
  std::vector<std::vector<double>> forward, backward(50);
  for (std::uint64_t i = 0; i < 50; ++i)
    forward.push_back(Fingerprint(DrawSample(c, kBound, kHorizon, 42, i)));
  for (std::uint64_t i = 50; i-- > 0;)
    backward[i] = Fingerprint(DrawSample(c, kBound, kHorizon, 42, i));
  EXPECT_EQ(forward, backward);
  // Another index or another seed gives another sample.
  const std::vector<double> a = Fingerprint(DrawSample(c, kBound, kHorizon, 42, 0));
  EXPECT_NE(a, Fingerprint(DrawSample(c, kBound, kHorizon, 42, 1)));
  EXPECT_NE(a, Fingerprint(DrawSample(c, kBound, kHorizon, 43, 0)));
  const Sample s0 = DrawSample(c, kBound, kHorizon, 42, 0),
               s1 = DrawSample(c, kBound, kHorizon, 42, 1);
  EXPECT_NE(s0.link_factors, s1.link_factors);
  EXPECT_NE(s0.noise_seed, s1.noise_seed);
  std::set<std::uint64_t> noise_seeds;
  for (std::uint64_t i = 0; i < 200; ++i)
    noise_seeds.insert(DrawSample(c, kBound, kHorizon, 42, i).noise_seed);
  EXPECT_EQ(noise_seeds.size(), 200u);
}

// Validate throws InvalidArgument whose field() is `field`, ends in ".field"
// (a section prefix, e.g. "disturbance.band_hz" for "band_hz"), or is
// `spec_name` (the field as the spec's robustness section spells it).
::testing::AssertionResult RejectsWithField(const std::function<void(SamplingConfig&)>& edit,
                                            const std::string& field,
                                            const std::string& spec_name = "") {
  SamplingConfig c = TestConfig();
  edit(c);
  try {
    c.Validate(2);
  } catch (const InvalidArgument& e) {
    const std::string& f = e.field();
    if (f == field || (!spec_name.empty() && f == spec_name) ||
        (f.size() > field.size() && f.compare(f.size() - field.size(), field.size(), field) == 0 &&
         f[f.size() - field.size() - 1] == '.')) {
      return ::testing::AssertionSuccess();
    }
    return ::testing::AssertionFailure()
           << "field " << e.field() << ", expected " << field << ": " << e.what();
  }
  return ::testing::AssertionFailure() << "accepted; expected a rejection of " << field;
}

TEST(SamplingConfigTest, ValidateAcceptsTheTestConfigAndDefaultsWithZeroBoxes) {
  EXPECT_NO_THROW(TestConfig().Validate(2));
  SamplingConfig d;
  d.q0_offset = d.qdot0_offset = Vec::Zero(2);
  d.noise_q_min = d.noise_q_max = d.noise_qdot_min = d.noise_qdot_max = Vec::Zero(2);
  EXPECT_NO_THROW(d.Validate(2));
}

TEST(SamplingConfigTest, ValidateNamesTheOffendingField) {
  EXPECT_TRUE(RejectsWithField([](SamplingConfig& c) { c.link_scale = 1.0; }, "link_scale",
                               "link_scale_percent"));
  EXPECT_TRUE(RejectsWithField([](SamplingConfig& c) { c.link_scale = -0.1; }, "link_scale",
                               "link_scale_percent"));
  EXPECT_TRUE(RejectsWithField([](SamplingConfig& c) { c.link_scale = std::nan(""); }, "link_scale",
                               "link_scale_percent"));
  EXPECT_TRUE(RejectsWithField([](SamplingConfig& c) { c.families.clear(); }, "families"));
  EXPECT_TRUE(RejectsWithField(
      [](SamplingConfig& c) {
        c.amplitude_min = 0.9;
        c.amplitude_max = 0.5;
      },
      "amplitude_fraction"));
  EXPECT_TRUE(
      RejectsWithField([](SamplingConfig& c) { c.amplitude_max = 1.5; }, "amplitude_fraction"));
  EXPECT_TRUE(
      RejectsWithField([](SamplingConfig& c) { c.amplitude_min = -0.1; }, "amplitude_fraction"));
  EXPECT_TRUE(
      RejectsWithField([](SamplingConfig& c) { c.frequency_min_hz = 0.0; }, "frequency_hz"));
  EXPECT_TRUE(
      RejectsWithField([](SamplingConfig& c) { c.frequency_max_hz = 0.05; }, "frequency_hz"));
  EXPECT_TRUE(RejectsWithField([](SamplingConfig& c) { c.band_low_hz = -1.0; }, "band_hz"));
  EXPECT_TRUE(RejectsWithField([](SamplingConfig& c) { c.band_high_hz = 0.5; }, "band_hz"));
  EXPECT_TRUE(RejectsWithField([](SamplingConfig& c) { c.max_sinusoids = 0; }, "max_sinusoids"));
  EXPECT_TRUE(
      RejectsWithField([](SamplingConfig& c) { c.band_components = 0; }, "band_components"));
  EXPECT_TRUE(
      RejectsWithField([](SamplingConfig& c) { c.q0_offset = Vec::Zero(3); }, "initial_state.q"));
  EXPECT_TRUE(RejectsWithField([](SamplingConfig& c) { c.qdot0_offset(1) = -0.1; },
                               "initial_state.qdot[1]"));
  EXPECT_TRUE(RejectsWithField([](SamplingConfig& c) { c.noise_q_max = Vec(); },
                               "measurement_noise.q.max"));
  EXPECT_TRUE(RejectsWithField([](SamplingConfig& c) { c.noise_qdot_min(0) = -1.0; },
                               "measurement_noise.qdot.min[0]"));
  EXPECT_TRUE(RejectsWithField([](SamplingConfig& c) { c.noise_q_min(0) = 1.0; },
                               "measurement_noise.q[0]"));
}

}  // namespace
}  // namespace tsm
