// `spacearm gjm`: J* at the initial pose against the hand values of the paper's arm, and at a
// run's row against that row's recorded end effector and its motion.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <sstream>
#include <string>
#include <vector>

#include "cli/Spacearm.h"

namespace {

namespace fs = std::filesystem;

using spacearm::testing::Result;
using spacearm::testing::spacearm;

std::vector<std::vector<std::string>> csvLines(const std::string& text) {
  std::vector<std::vector<std::string>> lines;
  std::istringstream in(text);
  for (std::string line; std::getline(in, line);) {
    std::vector<std::string> cells;
    std::stringstream cs(line);
    for (std::string c; std::getline(cs, c, ',');) cells.push_back(c);
    lines.push_back(cells);
  }
  return lines;
}

nlohmann::json jsonOf(const Result& r) {
  // --json prints the one object on stdout; the tests' spacearm() joins stderr, which is empty.
  return nlohmann::json::parse(r.out);
}

// docs/generalized-jacobian.md: the straight arm (q = 0) turns its base at -(2.7, 0.85) dq / 4.1,
// and its end effector moves along y alone.
TEST(GjmCommand, TheStraightPaperArmHasTheHandValues) {
  const Result r = spacearm("gjm --json");
  ASSERT_EQ(r.status, 0) << r.out;
  const auto j = jsonOf(r);
  const auto& J = j["J_star"];
  EXPECT_NEAR(J[1][0].get<double>(), 2 * (-2.7 / 4.1) + 3.0 / 4 + 11.0 / 12, 1e-12);
  EXPECT_NEAR(J[1][1].get<double>(), 2 * (-0.85 / 4.1) + 11.0 / 12, 1e-12);
  EXPECT_NEAR(J[5][0].get<double>(), 1 - 2.7 / 4.1, 1e-12);
  EXPECT_NEAR(J[0][0].get<double>(), 0.0, 1e-12);
  EXPECT_EQ(j["from"], "initial state");
  // Straight, the arm's v_E has rank 1: a kinematic singularity its translational rows show.
  EXPECT_TRUE(j["translational_conditioning"]["condition_number"].is_null());
  const auto& s = j["conditioning"]["singular_values"];
  EXPECT_NEAR(j["conditioning"]["manipulability"].get<double>(),
              s[0].get<double>() * s[1].get<double>(), 1e-12);
}

// A run's row: the end effector J* is taken at is the one the trace recorded there, and J* dq
// (with the row's own momentum) is the recorded end effector's rate by central differences.
TEST(GjmCommand, ARunsRowIsThePoseTheTraceRecorded) {
  const fs::path d = spacearm::testing::freshDir("spacearm-gjm", "row");
  const fs::path sc = d / "swing.toml";
  std::ofstream(sc) << "duration = 1.0\noutput_interval = 0.001\n"
                       "[initial]\nq = [0.4, 0.9]\nbase_attitude = [0.96, 0.0, 0.0, 0.28]\n"
                       "[[torque]]\njoint = 2\nconstant = 0.5\n[[torque]]\njoint = 3\n"
                       "constant = -0.3\n[integrator]\naccuracy = 1e-10\n";
  ASSERT_EQ(spacearm("run " + sc.string() + " --out " + (d / "out").string()).status, 0);
  const Result r = spacearm("gjm " + (d / "out").string() + " --time 0.6 --json");
  ASSERT_EQ(r.status, 0) << r.out;
  const auto j = jsonOf(r);
  EXPECT_EQ(j["t"].get<double>(), 0.6);
  // The trace rows at 0.599, 0.6 and 0.601 (rows 599 to 601 after the header).
  std::ifstream csv(d / "out" / "trace.csv");
  std::string line;
  std::vector<std::vector<double>> rows;
  std::getline(csv, line);
  for (int k = 0; std::getline(csv, line); ++k) {
    if (k < 599 || k > 601) continue;
    std::vector<double> row;
    std::stringstream cells(line);
    for (std::string c; std::getline(cells, c, ',');) row.push_back(std::stod(c));
    rows.push_back(row);
  }
  ASSERT_EQ(rows.size(), 3u);
  const int ee = 12;  // t, q2, q3, dq2, dq3, tau2, tau3, base_yaw, base_q wxyz, then ee_x
  for (int a = 0; a < 3; ++a) {
    EXPECT_NEAR(j["end_effector"][a].get<double>(), rows[1][ee + a], 1e-9);
    const double rate = (rows[2][ee + a] - rows[0][ee + a]) / 0.002;
    EXPECT_NEAR(j["end_effector_velocity"][a].get<double>(), rate, 1e-5);
  }
  // The same pose simulated here: the same J*.
  const Result here = spacearm("gjm " + sc.string() + " --time 0.6 --json");
  ASSERT_EQ(here.status, 0) << here.out;
  EXPECT_EQ(jsonOf(here)["J_star"], j["J_star"]);
  // --along: a line for every row of the trace, the one at 0.6 with the same conditioning.
  const Result along = spacearm("gjm " + (d / "out").string() + " --along");
  ASSERT_EQ(along.status, 0) << along.out;
  const std::vector<std::vector<std::string>> lines = csvLines(along.out);
  ASSERT_EQ(lines.size(), 1u + 1001u);
  EXPECT_EQ(lines[0],
            (std::vector<std::string>{"t", "sigma1", "sigma2", "condition", "manipulability",
                                      "condition_v", "manipulability_v"}));
  EXPECT_EQ(lines[601][0], "0.6");
  const auto& s = j["conditioning"]["singular_values"];
  EXPECT_EQ(std::stod(lines[601][1]), s[0].get<double>());
  EXPECT_EQ(std::stod(lines[601][2]), s[1].get<double>());
  EXPECT_EQ(std::stod(lines[601][4]), j["conditioning"]["manipulability"].get<double>());
}

// Table 4 at rest, straight: every row's manipulability is |det| of J*'s (v_y, w_z) rows by hand,
// (43/123)(65/82) - (247/492)(14/41) = 13/123, and its v_E rows are singular.
TEST(GjmCommand, AlongTheStraightArmAtRestTheManipulabilityIsTheHandValue) {
  const Result r = spacearm("gjm --along");
  ASSERT_EQ(r.status, 0) << r.out;
  const std::vector<std::vector<std::string>> lines = csvLines(r.out);
  ASSERT_GT(lines.size(), 2u);
  for (std::size_t k = 1; k < lines.size(); ++k) {
    ASSERT_EQ(lines[k].size(), 7u);
    EXPECT_NEAR(std::stod(lines[k][4]), 13.0 / 123, 1e-14) << k;
    EXPECT_EQ(lines[k][5], "inf");
  }
}

// A spatial initial state with the base turning: the angular momentum gjm finds from the base
// rate given is the one Simbody's initial state has (the trace's first row), and so is v_E.
TEST(GjmCommand, TheInitialMomentumIsThePlantsOwn) {
  const fs::path d = spacearm::testing::freshDir("spacearm-gjm", "momentum");
  const fs::path sc = d / "turning.toml";
  std::ofstream(sc)
      << "duration = 0.1\noutput_interval = 0.001\n[system]\nurdf = \"" << SPACEARM_SOURCE_DIR
      << "/tests/arms/ur5-on-bus.urdf\"\n"
      << "[initial]\nq = [0.3, -1.2, 1.0, -1.2, -1.57, 0.4]\n"
         "dq = [0.2, -0.1, 0.3, 0.0, 0.5, -0.2]\n"
         "base_attitude = [0.9, 0.3, -0.2, 0.2449489742783178]\n"
         "base_angular_velocity = [0.05, -0.02, 0.1]\n[integrator]\naccuracy = 1e-10\n";
  const Result r = spacearm("gjm " + sc.string() + " --json");
  ASSERT_EQ(r.status, 0) << r.out;
  const auto j = jsonOf(r);
  ASSERT_EQ(spacearm("run " + sc.string() + " --out " + (d / "out").string()).status, 0);
  const Result first = spacearm("gjm " + (d / "out").string() + " --json");
  ASSERT_EQ(first.status, 0) << first.out;
  const auto f = jsonOf(first);  // row 0, read back: L and p_E as Simbody recorded them
  EXPECT_EQ(f["from"], "open-loop run, row 0");
  double scale = 0;
  for (int a = 0; a < 3; ++a)
    scale = std::max(scale, std::abs(f["angular_momentum"][a].get<double>()));
  ASSERT_GT(scale, 1.0);  // the base's rate given carries real momentum
  for (int a = 0; a < 3; ++a) {
    EXPECT_NEAR(j["angular_momentum"][a].get<double>(), f["angular_momentum"][a].get<double>(),
                1e-12 * scale);
    EXPECT_NEAR(j["end_effector"][a].get<double>(), f["end_effector"][a].get<double>(), 1e-12);
  }
  for (int a = 0; a < 6; ++a)
    EXPECT_NEAR(j["end_effector_velocity"][a].get<double>(),
                f["end_effector_velocity"][a].get<double>(), 1e-12);
}

TEST(GjmCommand, ATimeOutsideTheRunIsRefused) {
  const Result r = spacearm("gjm --case step --time 1e4");
  EXPECT_EQ(r.status, 2) << r.out;
  EXPECT_TRUE(spacearm::testing::has(r, "--time 10000 is outside the run (0 to")) << r.out;
}

}  // namespace
