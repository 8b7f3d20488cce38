// Tolerances: the rule, the table against the command line, the file's overrides and its
// located errors.
#include "compare/Tolerances.h"

#include <gtest/gtest.h>

#include <cmath>
#include <fstream>

#include "TempDir.h"
#include "compare/CompareError.h"

namespace spacearm::compare {
namespace {

std::string errorOf(const std::string& toml) {
  test_support::TempDir dir("spacearm-tolerances");
  const auto file = dir.path() / "tol.toml";
  std::ofstream(file) << toml;
  ToleranceSettings s;
  try {
    readToleranceFile(file, s);
  } catch (const CompareError& e) {
    const std::string what = e.what();
    return what.substr(file.string().size());  // what follows the file name
  }
  return "no error";
}

TEST(Tolerance, AdmitsUpToAtolPlusRtolTimesTheBaseline) {
  const Tolerance t{1e-3, 1e-6};
  // 2.0: the bound is 1e-6 + 2e-3 = 0.002001.
  EXPECT_TRUE(t.admits(2.0, 2.002));
  EXPECT_FALSE(t.admits(2.0, 2.0021));
  EXPECT_TRUE(t.admits(0.0, 1e-6));
  EXPECT_FALSE(t.admits(0.0, 2e-6));
  EXPECT_TRUE(t.admits(NAN, NAN));
  EXPECT_FALSE(t.admits(NAN, 0.0));
  EXPECT_TRUE(t.admits(INFINITY, INFINITY));
  EXPECT_FALSE(t.admits(INFINITY, -INFINITY));
}

TEST(Tolerance, TheTableWidensTheCommandLineAndNeverNarrowsIt) {
  ToleranceSettings s;
  s.numbers = {1e-6, 1e-9};
  EXPECT_DOUBLE_EQ(s.forMetric("chattering").rtol, 1e-3);
  EXPECT_DOUBLE_EQ(s.forMetric("dV_rising_share").atol, 1e-3);
  EXPECT_DOUBLE_EQ(s.forMetric("joints.2.iae").rtol, 1e-6);
  s.numbers = {0.1, 1e-9};
  EXPECT_DOUBLE_EQ(s.forMetric("chattering").rtol, 0.1);
}

TEST(ToleranceFile, AnOverrideTakesEffectByLeafPathOrColumnStem) {
  test_support::TempDir dir("spacearm-tolerances");
  const auto file = dir.path() / "tol.toml";
  std::ofstream(file) << "[metrics]\niae = { rtol = 0.01 }\n\"joints.3.iae\" = { atol = 0.5 }\n"
                         "chattering = { rtol = 0 }\n[trace]\ntau = { atol = 2 }\n"
                         "tau3 = { rtol = 0.2 }\n[images]\nmax_channel = 3\nshare = 0.01\n";
  ToleranceSettings s;
  s.numbers = {1e-6, 1e-9};
  readToleranceFile(file, s);
  EXPECT_DOUBLE_EQ(s.forMetric("joints.2.iae").rtol, 0.01);
  EXPECT_DOUBLE_EQ(s.forMetric("joints.2.iae").atol, 1e-9);  // not given: the command line's
  EXPECT_DOUBLE_EQ(s.forMetric("joints.3.iae").atol, 0.5);   // the full path before the leaf
  EXPECT_DOUBLE_EQ(s.forMetric("joints.3.iae").rtol, 1e-6);
  EXPECT_DOUBLE_EQ(s.forMetric("chattering").rtol, 0.0);  // a file's entry replaces the table's
  EXPECT_DOUBLE_EQ(s.forColumn("tau2").atol, 2.0);
  EXPECT_DOUBLE_EQ(s.forColumn("tau3").rtol, 0.2);
  EXPECT_DOUBLE_EQ(s.forColumn("q2").atol, 1e-9);
  EXPECT_EQ(s.images.max_channel, 3);
  EXPECT_DOUBLE_EQ(s.images.share, 0.01);
  EXPECT_FALSE(s.forMetric("joints.2.iae").admits(1.0, 1.02));
  EXPECT_TRUE(s.forMetric("joints.2.iae").admits(1.0, 1.009));
}

TEST(ToleranceFile, BadKeysAreLocated) {
  EXPECT_EQ(errorOf("[metrics]\niae = { rtol = 1e-3 }\niea = { rtol = 1 }\n").substr(0, 50),
            ":3:1: metrics.iea: not a metric of metrics.json (i");
  EXPECT_EQ(errorOf("[metrics]\niae = { rtol = 1e-3, btol = 2 }\n"),
            ":2:22: metrics.iae.btol: unknown key (rtol, atol)");
  EXPECT_EQ(errorOf("[metrics]\niae = { rtol = -1 }\n"),
            ":2:16: metrics.iae.rtol: must be a finite number >= 0");
  EXPECT_EQ(errorOf("[metrics]\niae = 0.1\n"),
            ":2:7: metrics.iae: must be a table { rtol = R, atol = A }");
  EXPECT_EQ(errorOf("[trace]\ntorque = { atol = 1 }\n").substr(0, 34),
            ":2:1: trace.torque: not a trace co");
  EXPECT_EQ(errorOf("[images]\nmax_channel = 2.5\n"),
            ":2:15: images.max_channel: must be an integer 0 to 255");
  EXPECT_EQ(errorOf("\n[image]\nshare = 1\n"),
            ":2:2: image: unknown table (metrics, trace, images)");
  EXPECT_EQ(errorOf("[metrics]\niae = {\n").substr(0, 4), ":2:8");
}

TEST(ToleranceFile, AMissingFileIsNamed) {
  ToleranceSettings s;
  try {
    readToleranceFile("/nonexistent/tol.toml", s);
    FAIL();
  } catch (const CompareError& e) {
    EXPECT_STREQ(e.what(), "/nonexistent/tol.toml: cannot open: No such file or directory");
  }
}

}  // namespace
}  // namespace spacearm::compare
