// Tests for actuator saturation (tsm/model/torque_limit.h): τ clipped to
// [−limit, limit] per joint, +inf meaning no limit.
#include "tsm/model/torque_limit.h"

#include <gtest/gtest.h>

#include <limits>
#include <string>

#include "support/expect_invalid.h"
#include "support/test_vectors.h"
#include "tsm/common/error.h"

namespace {

using tsm::TorqueLimit;
using tsm::Vec;

constexpr double kInf = std::numeric_limits<double>::infinity();

using tsm::test::Vec2;

TEST(TorqueLimitTest, ClipsEachJointToItsLimit) {
  const TorqueLimit limit(Vec2(10.0, 5.0));
  EXPECT_TRUE(limit.active());
  EXPECT_EQ(limit.Apply(Vec2(12.0, -7.0)), Vec2(10.0, -5.0));
  EXPECT_EQ(limit.Apply(Vec2(-2000.0, 2000.0)), Vec2(-10.0, 5.0));
  EXPECT_EQ(limit.Apply(Vec2(3.5, -4.0)), Vec2(3.5, -4.0));    // inside: unchanged
  EXPECT_EQ(limit.Apply(Vec2(10.0, -5.0)), Vec2(10.0, -5.0));  // on the limit: unchanged
  EXPECT_EQ(limit.limit(), Vec2(10.0, 5.0));
}

TEST(TorqueLimitTest, SaturatesOnlyBeyondTheLimit) {
  const TorqueLimit limit(Vec2(10.0, 5.0));
  EXPECT_TRUE(limit.Saturates(0, 10.5));
  EXPECT_TRUE(limit.Saturates(0, -10.5));
  EXPECT_FALSE(limit.Saturates(0, 10.0));
  EXPECT_FALSE(limit.Saturates(0, -9.0));
  EXPECT_TRUE(limit.Saturates(1, 6.0));  // joint 1 has its own limit
  EXPECT_FALSE(limit.Saturates(1, -5.0));
}

TEST(TorqueLimitTest, NoneNeverClips) {
  const TorqueLimit none = TorqueLimit::None(3);
  EXPECT_FALSE(none.active());
  Vec tau(3);
  tau << 1e300, -1e300, 0.0;
  EXPECT_EQ(none.Apply(tau), tau);
  for (int i = 0; i < 3; ++i) {
    EXPECT_FALSE(none.Saturates(i, 1e300));
    EXPECT_EQ(none.limit()(i), kInf);
  }
}

TEST(TorqueLimitTest, InfiniteLimitMeansNoLimitOnThatJoint) {
  const TorqueLimit limit(Vec2(kInf, 5.0));
  EXPECT_TRUE(limit.active());
  EXPECT_EQ(limit.Apply(Vec2(-1e6, 1e6)), Vec2(-1e6, 5.0));
  EXPECT_FALSE(limit.Saturates(0, 1e12));
  EXPECT_TRUE(limit.Saturates(1, 1e12));
  // Every limit infinite is the same as None.
  EXPECT_FALSE(TorqueLimit(Vec2(kInf, kInf)).active());
}

void ExpectInvalid(const Vec& limit, const std::string& field, const std::string& value_text) {
  tsm::test::ExpectInvalid([&] { TorqueLimit t(limit); }, field, value_text,
                           tsm::test::Message::kContains);
}

TEST(TorqueLimitTest, NonPositiveLimitThrows) {
  ExpectInvalid(Vec2(0.0, 5.0), "torque_limit[0]", "0");
  ExpectInvalid(Vec2(10.0, -5.0), "torque_limit[1]", "-5");
  ExpectInvalid(Vec2(10.0, -kInf), "torque_limit[1]", "-inf");
  ExpectInvalid(Vec2(std::numeric_limits<double>::quiet_NaN(), 5.0), "torque_limit[0]", "NaN");
}

}  // namespace
