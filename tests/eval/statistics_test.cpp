#include "core/eval/statistics.hpp"

#include <gtest/gtest.h>

#include <cmath>

#include "core/types/error.hpp"

namespace canyon::eval {
namespace {

TEST(Statistics, MatchNumpyOnASmallSample) {
  const Statistics s = compute_statistics({4.0, 1.0, 3.0, 2.0});
  EXPECT_DOUBLE_EQ(s.mean, 2.5);
  EXPECT_DOUBLE_EQ(s.median, 2.5);  // the mean of the two middle values
  EXPECT_DOUBLE_EQ(s.std, std::sqrt(1.25));  // population std, ddof = 0
  EXPECT_DOUBLE_EQ(s.sse, 30.0);
  EXPECT_DOUBLE_EQ(s.rmse, std::sqrt(7.5));
  EXPECT_DOUBLE_EQ(s.min, 1.0);
  EXPECT_DOUBLE_EQ(s.max, 4.0);
  EXPECT_EQ(s.count, 4u);
  EXPECT_DOUBLE_EQ(median({5.0, 1.0, 3.0}), 3.0);
}

TEST(Statistics, PercentilesInterpolateLinearlyAndFlagTukeyOutliers) {
  const std::vector<double> sample{0.12, 0.35, 0.2, 0.9, 0.33, 0.41, 0.27, 1.8, 0.3, 0.25};
  EXPECT_NEAR(percentile(sample, 25.0), 0.255, 1e-15);
  EXPECT_NEAR(percentile(sample, 75.0), 0.395, 1e-15);
  EXPECT_DOUBLE_EQ(percentile(sample, 0.0), 0.12);
  EXPECT_DOUBLE_EQ(percentile(sample, 100.0), 1.8);
  EXPECT_DOUBLE_EQ(percentile(sample, 50.0), median(sample));

  const TukeyOutliers t = tukey_outliers(sample);
  EXPECT_NEAR(t.q1, 0.255, 1e-15);
  EXPECT_NEAR(t.q3, 0.395, 1e-15);
  EXPECT_NEAR(t.threshold, 0.605, 1e-15);
  EXPECT_EQ(t.count(), 2u);
  EXPECT_EQ(t.indices, (std::vector<std::size_t>{3, 7}));  // 0.9 and 1.8
}

TEST(Statistics, EmptySamplesAndBadPercentilesAreErrors) {
  EXPECT_THROW(compute_statistics({}), InputError);
  EXPECT_THROW(median({}), InputError);
  EXPECT_THROW(percentile({1.0}, 101.0), InputError);
  EXPECT_THROW(tukey_outliers({}), InputError);
}

}  // namespace
}  // namespace canyon::eval
