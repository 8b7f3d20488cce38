// Drives the real spacearm executable: dem, run, and the exit status and message of bad input.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <sstream>

#include "cli/Spacearm.h"

namespace {

namespace fs = std::filesystem;

using spacearm::testing::readFile;
using spacearm::testing::Result;
using spacearm::testing::spacearm;

fs::path tempDir(const std::string& name) {
  return spacearm::testing::freshDir("spacearm-cli", name);
}

TEST(Cli, DemJsonIsTable5Unrounded) {
  const Result r = spacearm("dem --json");
  ASSERT_EQ(r.status, 0) << r.out;
  const auto j = nlohmann::json::parse(r.out);
  ASSERT_EQ(j["links"].size(), 3u);
  EXPECT_DOUBLE_EQ(j["links"][0]["W"].get<double>(), 1.0 / 3);
  EXPECT_DOUBLE_EQ(j["links"][1]["W"].get<double>(), 0.75);
  EXPECT_DOUBLE_EQ(j["links"][2]["W"].get<double>(), 11.0 / 12);
  EXPECT_DOUBLE_EQ(j["links"][1]["lc"].get<double>(), 1.0 / 3);
  EXPECT_DOUBLE_EQ(j["links"][2]["lc"].get<double>(), 5.0 / 12);
  EXPECT_DOUBLE_EQ(j["links"][1]["m"].get<double>(), 1.8);
  EXPECT_DOUBLE_EQ(j["links"][2]["m"].get<double>(), 1.2);
  EXPECT_DOUBLE_EQ(j["links"][0]["I"].get<double>(), 0.4);
}

TEST(Cli, DemTablesShowThePrintedTable5) {
  const Result r = spacearm("dem");
  ASSERT_EQ(r.status, 0) << r.out;
  EXPECT_NE(r.out.find("0.916666667"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("printed"), std::string::npos);
  EXPECT_NE(r.out.find("0.917"), std::string::npos);
}

TEST(Cli, RunWritesTheTrace) {
  const fs::path d = tempDir("run");
  const fs::path sc = d / "short.toml";
  std::ofstream(sc) << "duration = 0.5\n[[torque]]\njoint = 2\nconstant = 1.0\n";
  const Result r = spacearm("run " + sc.string() + " --out " + (d / "out").string());
  ASSERT_EQ(r.status, 0) << r.out;
  const std::string csv = readFile(d / "out" / "trace.csv");
  EXPECT_EQ(
      csv.rfind("t,q2,q3,dq2,dq3,tau2,tau3,base_yaw,base_qw,base_qx,base_qy,base_qz,ee_x,ee_y,"
                "ee_z,com_x,com_y,com_z,L_x,L_y,L_z,ke\n",
                0),
      0u);
  EXPECT_EQ(std::count(csv.begin(), csv.end(), '\n'), 1 + 51);  // header + t = 0, 0.01, ..., 0.5
  // From rest under +1 N m on joint 2, theta2 grows and the base turns negative (docs/readings.md).
  std::istringstream lines(csv);
  std::string line, last;
  while (std::getline(lines, line)) last = line;
  std::vector<double> v;
  std::stringstream cells(last);
  for (std::string cell; std::getline(cells, cell, ',');) v.push_back(std::stod(cell));
  EXPECT_DOUBLE_EQ(v[0], 0.5);
  EXPECT_GT(v[1], 0.01);  // q2
  EXPECT_LT(v[7], 0);     // base_yaw
  EXPECT_DOUBLE_EQ(v[5], 1.0);
}

// A sampled controller whose trace is coarser than its control period: a warning on the terminal
// and, in a report, on the run's page; none when the trace has a row per period.
TEST(Cli, ACoarseTraceOfASampledControllerIsWarnedOf) {
  const fs::path d = tempDir("sampled");
  const std::string body =
      "duration = 0.3\ncontrollers = [\"fsmpid\"]\n[control]\nmode = \"sampled\"\nrate = 100.0\n"
      "[[reference]]\njoint = 2\nkind = \"step\"\nvalue = 0.2\n";
  std::ofstream(d / "coarse.toml") << "name = \"coarse\"\noutput_interval = 0.02\n" << body;
  std::ofstream(d / "fine.toml") << "name = \"fine\"\noutput_interval = 0.01\n" << body;
  const std::string warning =
      "the output interval 0.02 s is longer than the control period 0.01 s (100 Hz)";
  const Result coarse =
      spacearm("run " + (d / "coarse.toml").string() + " --out " + (d / "run-coarse").string());
  ASSERT_EQ(coarse.status, 0) << coarse.out;
  EXPECT_TRUE(spacearm::testing::has(
      coarse, "spacearm: warning: " + (d / "coarse.toml").string() + ": " + warning))
      << coarse.out;
  const Result fine =
      spacearm("run " + (d / "fine.toml").string() + " --out " + (d / "run-fine").string());
  ASSERT_EQ(fine.status, 0) << fine.out;
  EXPECT_FALSE(spacearm::testing::has(fine, "warning")) << fine.out;
  const Result report = spacearm("report " + (d / "coarse.toml").string() + " --out " +
                                 (d / "report").string() + " --jobs 1");
  ASSERT_EQ(report.status, 0) << report.out;
  EXPECT_TRUE(spacearm::testing::has(report, warning)) << report.out;
  const std::string page = readFile(d / "report" / "coarse" / "index.html");
  EXPECT_NE(page.find("Sampled control: " + warning), std::string::npos);
}

TEST(Cli, RunAnEmbeddedCase) {
  const fs::path d = tempDir("case");
  const Result r = spacearm("run --case open-loop-coast-dem --out " + d.string());
  ASSERT_EQ(r.status, 0) << r.out;
  EXPECT_TRUE(fs::exists(d / "trace.csv"));
  const Result bad = spacearm("run --case nope --out " + d.string());
  EXPECT_EQ(bad.status, 2);
  EXPECT_NE(bad.out.find("open-loop-coast-dem"), std::string::npos) << bad.out;
}

// Each kind of bad input: status 2, a message with file:line:column and the key, nothing written.
TEST(Cli, BadScenariosExitWithStatusTwoAndLeaveTheOutputIntact) {
  const fs::path d = tempDir("bad");
  const fs::path good = d / "good.toml";
  std::ofstream(good) << "duration = 0.1\n";
  ASSERT_EQ(spacearm("run " + good.string() + " --out " + (d / "out").string()).status, 0);
  const std::string before = readFile(d / "out" / "trace.csv");

  const std::vector<std::pair<std::string, std::string>> cases = {
      {"duration = 1\ncolour = 3\n", ":2:1: colour: unknown key"},
      {"duration = \"x\"\n", ":1:12: duration: must be a number, not a string"},
      {"[[system.body]]\nmass = -4\n[[system.body]]\n",
       ":2:8: system.body[0].mass: must be in (0, 1e+09] kg (got -4)"},
      {"[[system.body]]\n[[system.body]]\ninertia = 0\n",
       ":3:11: system.body[1].inertia: must be in (0, 1e+12] kg m^2 (got 0)"},
      {"duration = 0\n", ":1:12: duration: must be in (0, 100000] s (got 0)"},
      {"output_interval = -0.01\n", ":1:19: output_interval: must be in [1e-06, 100000] s"},
      {"duration = [\n", ":"}};
  for (std::size_t i = 0; i < cases.size(); ++i) {
    const fs::path f = d / ("bad" + std::to_string(i) + ".toml");
    std::ofstream(f) << cases[i].first;
    const Result r = spacearm("run " + f.string() + " --out " + (d / "out").string());
    EXPECT_EQ(r.status, 2) << r.out;
    EXPECT_NE(r.out.find(f.string() + cases[i].second), std::string::npos) << r.out;
    EXPECT_EQ(readFile(d / "out" / "trace.csv"), before);
  }
  EXPECT_EQ(spacearm("run /nonexistent.toml --out " + (d / "out").string()).status, 2);
  EXPECT_EQ(spacearm("dem " + (d / "bad0.toml").string()).status, 2);
  EXPECT_EQ(spacearm("frobnicate").status, 2);
}

}  // namespace

namespace {

std::vector<std::string> splitLine(const std::string& line) {
  std::vector<std::string> cells;
  std::stringstream s(line);
  for (std::string c; std::getline(s, c, ',');) cells.push_back(c);
  return cells;
}

// The paper's step case from the embedded default: a folder per controller with its trace and
// metrics; every law with integral action reaches zero steady-state error, after an overshoot.
TEST(Cli, RunThePaperStepCase) {
  const fs::path d = tempDir("paper-step");
  const Result r = spacearm("run --case step --out " + d.string());
  ASSERT_EQ(r.status, 0) << r.out;
  for (const char* c : {"fsmpid", "smpid", "pid", "ctc", "fsmpid-literal"}) {
    const std::string csv = readFile(d / c / "trace.csv");
    const std::vector<std::string> header = splitLine(csv.substr(0, csv.find('\n')));
    for (const char* col :
         {"qd2", "qd3", "e2",  "e3",  "de2", "de3", "S2",  "S3",  "V",     "dV",
          "VM",  "dVM", "Kp2", "Kd2", "Ki2", "Kp3", "Kd3", "Ki3", "dist2", "dist3"})
      EXPECT_NE(std::find(header.begin(), header.end(), col), header.end()) << c << " " << col;
    const auto m = nlohmann::json::parse(readFile(d / c / "metrics.json"));
    EXPECT_EQ(m["case"], "paper-step");
    EXPECT_EQ(m["controller"], c);
    EXPECT_TRUE(m["ok"].get<bool>());
    for (const char* key :
         {"effort", "chattering", "base_rotation_max", "base_rotation_final", "disturbance_peak",
          "recovery_time_s", "time_outside_boundary_s", "dV_rising_share", "dVM_rising_share"})
      EXPECT_TRUE(m.contains(key)) << key;
    EXPECT_TRUE(m["disturbance_peak"].is_null());  // no disturbance in this case
    for (const char* j : {"2", "3"}) {
      const auto& jm = m["joints"][j];
      for (const char* key : {"iae", "ise", "itae", "overshoot_pct", "settling_time_s",
                              "steady_state_error_tail", "peak_torque"})
        EXPECT_TRUE(jm.contains(key)) << key;
      EXPECT_LT(jm["steady_state_error_tail"].get<double>(), 1e-4) << c << " joint " << j;
      // No gravity, no friction: the integral of K_I e must vanish, so every law overshoots.
      EXPECT_GT(jm["overshoot_pct"].get<double>(), 10.0) << c;
      EXPECT_LT(jm["overshoot_pct"].get<double>(), 30.0) << c;
    }
    // The base turns by up to about 1 rad during the step (docs/readings.md).
    EXPECT_GT(m["base_rotation_max"].get<double>(), 0.3) << c;
    EXPECT_LT(m["base_rotation_max"].get<double>(), 1.5) << c;
  }
}

TEST(Cli, FuzzyMapCsv) {
  const Result r = spacearm("fuzzy --step 0.5 --range 1");
  ASSERT_EQ(r.status, 0) << r.out;
  std::istringstream lines(r.out);
  std::string line;
  std::getline(lines, line);
  EXPECT_EQ(line, "e,de,kp,kd,alpha");
  std::vector<std::vector<double>> rows;
  while (std::getline(lines, line)) {
    std::vector<double> v;
    for (const auto& c : splitLine(line)) v.push_back(std::stod(c));
    rows.push_back(v);
  }
  ASSERT_EQ(rows.size(), 25u);
  EXPECT_EQ(rows[0][0], -1.0);  // e outer, de inner, ascending
  EXPECT_EQ(rows[1][1], -0.5);
  EXPECT_EQ(rows[5][0], -0.5);
  // The reference values of docs/readings.md at (0, 0), (1, 0), (0, 1).
  const auto& c = rows[12];
  EXPECT_NEAR(c[2], 0.715414193622600, 1e-12);
  EXPECT_NEAR(c[3], 0.715425940985099, 1e-12);
  EXPECT_NEAR(c[4], 1.751844152816588, 1e-12);
  EXPECT_NEAR(rows[22][2], 0.991353282027222, 1e-12);
  EXPECT_NEAR(rows[14][3], 0.993458612735066, 1e-12);
  // Clamping: at the grid's corner beyond the universe, clamped equals the value at the edge.
  const Result wide = spacearm("fuzzy --step 0.5 --range 1.5");
  const Result raw = spacearm("fuzzy --step 0.5 --range 1.5 --no-clamp");
  ASSERT_EQ(wide.status, 0);
  ASSERT_EQ(raw.status, 0);
  EXPECT_NE(wide.out, raw.out);
  EXPECT_EQ(spacearm("fuzzy --step 0").status, 2);
  // The default grid's points as their decimals: -1.1, not -1.0999999999999999.
  const Result grid = spacearm("fuzzy");
  ASSERT_EQ(grid.status, 0);
  EXPECT_NE(grid.out.find("\n-1.1,-1.2,"), std::string::npos);
  EXPECT_NE(grid.out.find("\n0.7,-0.1,"), std::string::npos);
  std::istringstream all(grid.out);
  std::getline(all, line);
  while (std::getline(all, line))
    for (const auto& c :
         std::vector<std::string>{line.substr(0, line.find(',')), splitLine(line)[1]}) {
      const auto dot = c.find('.');
      EXPECT_TRUE(dot == std::string::npos || c.size() - dot - 1 == 1) << line;  // one decimal
    }
}

}  // namespace
