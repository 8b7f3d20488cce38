// Eq. (11) against Table 5: exact fractions by hand, and the printed 3-digit values.
#include "model/DemParameters.h"

#include <gtest/gtest.h>

namespace spacearm::model {
namespace {

// By hand from Table 4 (M = 6, S_1 = 4, S_2 = 5, S_3 = 6):
//   W1 = 0.5*4/6 = 1/3, W2 = (0.5*5 + 0.5*4)/6 = 3/4, W3 = (0.5*6 + 0.5*5)/6 = 11/12,
//   lc2 = 0.5*4/6 = 1/3, lc3 = 0.5*5/6 = 5/12, m'2 = 36/(4*5) = 9/5, m'3 = 36/(5*6) = 6/5.
TEST(DemParameters, Table5ExactFromTable4) {
  const DemParameters dem = mapToDem(table4());
  ASSERT_EQ(dem.links.size(), 3u);
  const double W[] = {1.0 / 3, 3.0 / 4, 11.0 / 12}, lc[] = {0, 1.0 / 3, 5.0 / 12},
               m[] = {4, 9.0 / 5, 6.0 / 5}, I[] = {0.4, 0.1, 0.1};
  for (int i = 0; i < 3; ++i) {
    EXPECT_NEAR(dem.links[i].W.x(), W[i], 1e-15) << "W" << i + 1;
    EXPECT_NEAR(dem.links[i].lc.x(), lc[i], 1e-15) << "lc" << i + 1;
    EXPECT_NEAR(dem.links[i].mass, m[i], 1e-14) << "m'" << i + 1;
    EXPECT_DOUBLE_EQ(dem.links[i].inertia(2, 2), I[i]);
    EXPECT_EQ(dem.links[i].W.tail<2>().norm(), 0.0);
  }
}

TEST(DemParameters, MatchesPrintedTable5ToItsRounding) {
  const DemParameters dem = mapToDem(table4());
  const auto printed = printedTable5();
  for (int i = 0; i < 3; ++i) {
    EXPECT_LE(std::abs(dem.links[i].W.x() - printed[i].W), 0.0005 + 1e-12);
    EXPECT_LE(std::abs(dem.links[i].lc.x() - printed[i].lc), 0.0005 + 1e-12);
    EXPECT_LE(std::abs(dem.links[i].mass - printed[i].m), 0.05 + 1e-12);
    EXPECT_LE(std::abs(dem.links[i].inertia(2, 2) - printed[i].I), 0.05 + 1e-12);
  }
}

// The DEM end effector is the free-floating one: at zero angles sum W_i = 2.0 m, the distance
// from C0 (at x = 0) to the end effector (docs/readings.md: C1 = -0.5, ..., end effector = 2.0).
TEST(DemParameters, LinkLengthsSumToEndEffectorDistance) {
  const DemParameters dem = mapToDem(table4());
  double sum = 0;
  for (const auto& l : dem.links) sum += l.W.x();
  EXPECT_NEAR(sum, 2.0, 1e-15);
}

// The reading docs/readings.md rejects (R_i S_i / S_{i-1}) would give W2 = 0.958, so ours must not.
TEST(DemParameters, RejectsTheOtherReadingOfEq11) {
  const DemParameters dem = mapToDem(table4());
  EXPECT_GT(std::abs(dem.links[1].W.x() - (0.5 * 5 / 4 + 0.5 * 4 / 6.0)), 0.2);
}

TEST(DemParameters, GeneralVectorsMapComponentwise) {
  ManipulatorParameters p = planarChain(3);
  p.bodies[2].L = Eigen::Vector3d(0.3, 0.1, -0.2);
  p.bodies[2].R = Eigen::Vector3d(0.2, -0.1, 0.05);
  const DemParameters dem = mapToDem(p);
  // M = 7, S_1 = 4, S_2 = 5, S_3 = 6: link 3' (index 2) has W = (R*6 + L*5)/7, lc = L*5/7.
  EXPECT_TRUE(dem.links[2].W.isApprox((p.bodies[2].R * 6 + p.bodies[2].L * 5) / 7, 1e-15));
  EXPECT_TRUE(dem.links[2].lc.isApprox(p.bodies[2].L * 5 / 7, 1e-15));
  EXPECT_NEAR(dem.links[3].mass, 1.0 * 49 / (6 * 7), 1e-14);
}

}  // namespace
}  // namespace spacearm::model
