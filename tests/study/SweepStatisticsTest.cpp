// Box-plot statistics and ECDF steps against values worked by hand.
#include <gtest/gtest.h>

#include "study/SweepStatistics.h"

namespace spacearm::study {
namespace {

TEST(SweepStatistics, QuantilesInterpolateBetweenOrderStatistics) {
  // numpy.quantile([1, 2, 3, 4], [0.25, 0.5, 0.75]) = 1.75, 2.5, 3.25.
  const std::vector<double> v = {1, 2, 3, 4};
  EXPECT_DOUBLE_EQ(quantile(v, 0.25), 1.75);
  EXPECT_DOUBLE_EQ(quantile(v, 0.5), 2.5);
  EXPECT_DOUBLE_EQ(quantile(v, 0.75), 3.25);
  EXPECT_DOUBLE_EQ(quantile(v, 0), 1);
  EXPECT_DOUBLE_EQ(quantile(v, 1), 4);
  EXPECT_DOUBLE_EQ(quantile({5}, 0.5), 5);
}

TEST(SweepStatistics, WhiskersStopAtTheFencesAndTheRestAreOutliers) {
  // Quartiles 2.5 and 6.5 (IQR 4, fences -3.5 and 12.5): 30 is an outlier, 9 the top whisker.
  const BoxStatistics b = boxStatistics({30, 1, 2, 3, 4, 5, 6, 7, 9});
  EXPECT_DOUBLE_EQ(b.q1, 3);
  EXPECT_DOUBLE_EQ(b.median, 5);
  EXPECT_DOUBLE_EQ(b.q3, 7);
  EXPECT_DOUBLE_EQ(b.whisker_lo, 1);
  EXPECT_DOUBLE_EQ(b.whisker_hi, 9);
  EXPECT_EQ(b.outliers, std::vector<double>{30});
  const BoxStatistics flat = boxStatistics({2, 2, 2});
  EXPECT_EQ(flat.whisker_lo, 2);
  EXPECT_EQ(flat.whisker_hi, 2);
  EXPECT_TRUE(flat.outliers.empty());
}

TEST(SweepStatistics, TheEcdfRisesByOneOverNAtEachValue) {
  std::vector<double> x, y;
  ecdfSteps({3, 1, 2, 2}, x, y);
  EXPECT_EQ(x, (std::vector<double>{1, 1, 2, 2, 2, 2, 3, 3}));
  EXPECT_EQ(y, (std::vector<double>{0, 0.25, 0.25, 0.5, 0.5, 0.75, 0.75, 1}));
}

}  // namespace
}  // namespace spacearm::study
