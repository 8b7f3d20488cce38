// Trace columns (the plant's and the closed-loop ones) and CSV numbers.
#include "sim/Trace.h"

#include <gtest/gtest.h>

#include <cstdlib>
#include <random>

#include "sim/ClosedLoopTrace.h"
#include "sim/Simulation.h"

namespace spacearm::sim {
namespace {

TEST(Trace, NumbersReadBackExactly) {
  std::mt19937_64 rng(3);
  std::uniform_real_distribution<double> u(-1e3, 1e3);
  for (int i = 0; i < 1000; ++i) {
    const double x = u(rng) * std::pow(10.0, i % 40 - 20);
    EXPECT_EQ(std::strtod(formatNumber(x).c_str(), nullptr), x);
  }
  EXPECT_EQ(formatNumber(0.1), "0.1");
  EXPECT_EQ(formatNumber(-0.0), "0");
  EXPECT_EQ(formatNumber(2.0), "2");
}

// The columns as the docs/command-line.md lists them ("Trace columns"), for two active joints.
TEST(Trace, ColumnsAsTheReadmeListsThem) {
  const auto c = traceColumns(2);
  const std::vector<std::string> expected{
      "t",       "q2",      "q3",      "dq2",     "dq3",  "tau2", "tau3", "base_yaw",
      "base_qw", "base_qx", "base_qy", "base_qz", "ee_x", "ee_y", "ee_z", "com_x",
      "com_y",   "com_z",   "L_x",     "L_y",     "L_z",  "ke"};
  EXPECT_EQ(c, expected);
  EXPECT_EQ(traceColumns(3)[3], "q4");
}

TEST(Trace, ClosedLoopColumnsAsTheReadmeListsThem) {
  const std::vector<std::string> expected{"qd2", "qd3", "e2", "e3",  "de2",   "de3",  "S2",  "S3",
                                          "V",   "dV",  "VM", "dVM", "Kp2",   "Kd2",  "Ki2", "Kp3",
                                          "Kd3", "Ki3", "u2", "u3",  "dist2", "dist3"};
  EXPECT_EQ(closedLoopColumns(2), expected);
  const auto three = closedLoopColumns(3);
  EXPECT_EQ(three.size(), 3 * 4 + 4 + 3 * 3 + 3 + 3u);
  EXPECT_EQ(three.back(), "dist4");
}

// A closed-loop run's whole trace, one active joint: the plant's columns, then the controller's.
TEST(Trace, ClosedLoopTraceColumnsAsTheReadmeListsThem) {
  const std::vector<std::string> expected{
      "t",       "q2",   "dq2",  "tau2", "base_yaw", "base_qw", "base_qx", "base_qy",
      "base_qz", "ee_x", "ee_y", "ee_z", "com_x",    "com_y",   "com_z",   "L_x",
      "L_y",     "L_z",  "ke",   "qd2",  "e2",       "de2",     "S2",      "V",
      "dV",      "VM",   "dVM",  "Kp2",  "Kd2",      "Ki2",     "u2",      "dist2"};
  EXPECT_EQ(closedLoopTraceColumns(1), expected);
  EXPECT_EQ(closedLoopTraceColumns(3).size(),
            1 + 3 * 3 + 5 + 3 * 3 + 1 + 3 * 4 + 4 + 3 * 3 + 3 + 3u);
}

// Grid points are the decimals they stand for, not accumulated or multiplied-out binary sums.
TEST(Trace, GridPointsAreTheirDecimals) {
  EXPECT_NE(35 * 0.02, 0.7);  // what a plain product gives
  EXPECT_EQ(gridPoint(0.0, 0.02, 35), 0.7);
  EXPECT_EQ(formatNumber(gridPoint(0.0, 0.02, 35)), "0.7");
  EXPECT_EQ(formatNumber(gridPoint(-1.2, 0.1, 1)), "-1.1");  // not -1.0999999999999999
  EXPECT_EQ(gridPoint(-1.2, 0.1, 12), 0.0);
  EXPECT_EQ(gridPoint(0.0, 1e-3, 2001), 2.001);
  EXPECT_EQ(decimalsOf(0.02), 2);
  EXPECT_EQ(decimalsOf(1e-5), 5);
  EXPECT_EQ(decimalsOf(2.5e-7), 8);
  EXPECT_EQ(decimalsOf(40.0), 0);
  // Every point of a 0.02 s grid over 40 s writes as at most two decimals.
  for (long k = 0; k <= 2000; ++k) {
    const std::string s = formatNumber(gridPoint(0.0, 0.02, k));
    const auto dot = s.find('.');
    EXPECT_TRUE(dot == std::string::npos || s.size() - dot - 1 <= 2) << s;
  }
  // A step without a short decimal (1/3) is left as the plain product.
  EXPECT_EQ(gridPoint(0.0, 1.0 / 3, 7), 7 * (1.0 / 3));
}

TEST(Trace, LastRowKeepsTheColumnsAndTheFinalValues) {
  Trace t({"t", "S2"});
  EXPECT_EQ(t.lastRow().rowCount(), 0u);
  EXPECT_EQ(t.lastRow().columns(), t.columns());
  t.appendRow({0.0, 1.5});
  t.appendRow({0.1, -0.25});
  const Trace last = t.lastRow();
  EXPECT_EQ(last.columns(), t.columns());
  ASSERT_EQ(last.rowCount(), 1u);
  EXPECT_EQ(last.column("t").front(), 0.1);
  EXPECT_EQ(last.column("S2").front(), -0.25);
  EXPECT_EQ(t.rowCount(), 2u);  // the record itself is left as it was
}

TEST(Trace, CsvHasHeaderAndRows) {
  Trace t({"t", "x"});
  t.appendRow({0, 1.5});
  t.appendRow({0.01, -2});
  EXPECT_EQ(t.toCsv(), "t,x\n0,1.5\n0.01,-2\n");
  EXPECT_THROW(t.appendRow({1}), std::invalid_argument);
  EXPECT_THROW(t.column("y"), std::out_of_range);
}

}  // namespace
}  // namespace spacearm::sim
