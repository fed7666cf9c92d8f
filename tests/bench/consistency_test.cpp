// The consistency score of sequences without ground truth: small for the true motion, larger for a wrong one.
#include "tools/bench/consistency.hpp"

#include <gtest/gtest.h>

#include "core/io/sequence.hpp"
#include "core/types/error.hpp"
#include "tests/support/synthetic_sequence.hpp"
#include "tests/support/test_data.hpp"

namespace canyon::bench {
namespace {

TEST(Consistency, TheTrueMotionScoresBetterThanAWrongOne) {
  const auto dir = test::temp_dir("bench_consistency");
  test::write_street_sequence(dir, 3);
  const Sequence sequence = open_sequence(dir);
  const Trajectory truth = *sequence.ground_truth;
  Trajectory wrong = truth;
  for (std::size_t k = 1; k < wrong.size(); ++k) wrong.poses[k].translation().y() += 0.3 * double(k);

  const ConsistencyScore good = consistency_score(sequence, truth, 0.5f, 120.0f);
  const ConsistencyScore bad = consistency_score(sequence, wrong, 0.5f, 120.0f);
  ASSERT_EQ(good.per_pair.size(), 2u);
  EXPECT_NEAR(good.mean, (good.per_pair[0] + good.per_pair[1]) / 2.0, 1e-15);
  EXPECT_LT(good.mean, 0.1);  // 2 cm range noise and the scene's sampling
  EXPECT_GT(bad.mean, good.mean + 0.05);
  Trajectory one;
  one.push_back(0.0, truth.poses[0]);
  EXPECT_THROW(consistency_score(sequence, one, 0.5f, 120.0f), InputError);
}

}  // namespace
}  // namespace canyon::bench
