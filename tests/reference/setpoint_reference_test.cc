// Tests for the constant set-point reference (tsm/reference/setpoint_reference.h):
// q_d = q*, q̇_d = q̈_d = 0 at every instant.
#include "tsm/reference/setpoint_reference.h"

#include <gtest/gtest.h>

namespace {

using tsm::ReferenceSample;
using tsm::SetpointReference;
using tsm::Vec;

TEST(SetpointReferenceTest, ConstantWithZeroDerivatives) {
  Vec target(3);
  target << 0.6, -1.0, 3.0;
  const SetpointReference ref(target);
  EXPECT_EQ(ref.dof(), 3);
  for (double t : {0.0, 0.385, 2.56, 1e6}) {
    const ReferenceSample r = ref.Evaluate(t);
    EXPECT_EQ(r.q, target);
    ASSERT_EQ(r.qdot.size(), 3);
    ASSERT_EQ(r.qddot.size(), 3);
    EXPECT_EQ(r.qdot, Vec::Zero(3));
    EXPECT_EQ(r.qddot, Vec::Zero(3));
  }
}

TEST(SetpointReferenceTest, DofFollowsTarget) {
  EXPECT_EQ(SetpointReference(Vec::Zero(2)).dof(), 2);
  EXPECT_EQ(SetpointReference(Vec::Zero(6)).dof(), 6);
}

}  // namespace
