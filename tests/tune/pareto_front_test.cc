// Figures of a front (src/tsm/tune/pareto_front.h) on hand-made points with
// closed-form answers.
#include "tsm/tune/pareto_front.h"

#include <gtest/gtest.h>

namespace tsm {
namespace {

TEST(ParetoFrontTest, HypervolumeOfTwoPointsIsTheirUnionOfBoxes) {
  // [1, 3] × [2, 3] ∪ [2, 3] × [1, 3]: 2 + 1.
  EXPECT_DOUBLE_EQ(Hypervolume({{1, 2}, {2, 1}}, {3, 3}), 3.0);
  EXPECT_EQ(Hypervolume({}, {3, 3}), 0.0);
}

TEST(ParetoFrontTest, ReferencePointIsTheWorstPlusATenthOfTheRange) {
  const Objectives ref = ReferencePoint({{1, 2}, {2, 1}}, {{4, 0}});
  EXPECT_DOUBLE_EQ(ref[0], 4.0 + 0.3);  // range [1, 4]
  EXPECT_DOUBLE_EQ(ref[1], 2.0 + 0.2);  // range [0, 2]
  const Objectives flat = ReferencePoint({{5, 0}, {5, 0}}, {});
  EXPECT_DOUBLE_EQ(flat[0], 5.05);  // no range: 1 % of |worst|
  EXPECT_DOUBLE_EQ(flat[1], 1.0);   // neither
}

TEST(ParetoFrontTest, TheKneeIsFarthestBelowTheLineThroughTheExtremes) {
  // Scaled, the extremes are (0, 1) and (1, 0): the line x + y = 1. Distances
  // below it: 0, 0.5/√2, 0.05/√2, 0.
  EXPECT_EQ(KneeIndex({{0, 10}, {2, 3}, {5, 4.5}, {10, 0}}), 1u);
  // Three objectives: the extremes span the plane x + y + z = 2; 0.9 is farther below it than 1.2.
  EXPECT_EQ(KneeIndex({{0, 1, 1}, {1, 0, 1}, {1, 1, 0}, {0.3, 0.3, 0.3}, {0.5, 0.5, 0.2}}), 3u);
}

TEST(ParetoFrontTest, DominatedNeedsNoWorseEverywhereAndBetterSomewhere) {
  EXPECT_TRUE(Dominated({{1, 2}, {2, 1}}, {2, 2}));
  EXPECT_FALSE(Dominated({{1, 2}, {2, 1}}, {1, 2}));  // equal is not dominated
  EXPECT_FALSE(Dominated({{1, 2}}, {0.5, 3}));
}

}  // namespace
}  // namespace tsm
