// `spacearm run`: its line per run and its summary.json, against the run's own metrics.json and
// the report's summary.json of the same case.
#include <gtest/gtest.h>

#include <fstream>

#include <array>
#include <cstdio>
#include <filesystem>
#include <nlohmann/json.hpp>
#include <sstream>
#include <string>

#include "cli/Spacearm.h"

namespace {

namespace fs = std::filesystem;

using spacearm::testing::freshDir;
using spacearm::testing::readFile;
using spacearm::testing::Result;
using spacearm::testing::spacearm;

const std::string kCase = std::string(SPACEARM_SOURCE_DIR) + "/tests/cli/short-case.toml";

std::string g4(double x) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.4g", x);
  return buf;
}

// The file's SHA-256 by the system's sha256sum: a second implementation.
std::string sha256sum(const fs::path& file) {
  FILE* p = popen(("sha256sum '" + file.string() + "'").c_str(), "r");
  std::array<char, 65> hex{};
  const std::size_t n = fread(hex.data(), 1, 64, p);
  pclose(p);
  return std::string(hex.data(), n);
}

class RunSummary : public ::testing::Test {
 protected:
  void SetUp() override { dir_ = freshDir("spacearm-run-summary", "t"); }
  void TearDown() override { fs::remove_all(dir_); }
  fs::path dir_;
};

TEST_F(RunSummary, OneLinePerRunWithItsMetrics) {
  const Result r = spacearm("run " + kCase + " --out " + (dir_ / "o").string());
  ASSERT_EQ(r.status, 0) << r.out;
  std::istringstream lines(r.out);
  std::vector<std::string> got;
  for (std::string line; std::getline(lines, line);) got.push_back(line);
  ASSERT_EQ(got.size(), 3u) << r.out;  // fsmpid, pid, the tally: nothing else
  int settled = 0, not_settled = 0;
  for (std::size_t i = 0; i < 2; ++i) {
    const std::string c = i == 0 ? "fsmpid" : "pid";
    const auto m = nlohmann::json::parse(readFile(dir_ / "o" / c / "metrics.json"));
    // The verdict as metrics.json has it, in the line's words: "settled at T s", "not settled".
    const auto& v = m["verdict"];
    std::string verdict = v["verdict"];
    (verdict == "settled" ? settled : not_settled)++;
    if (verdict == "not-settled") verdict = "not settled";
    if (!v["settling_time_s"].is_null()) {
      char at[32];
      std::snprintf(at, sizeof at, " at %.3g s", v["settling_time_s"].get<double>());
      verdict += at;
    }
    const auto& j2 = m["joints"]["2"];
    const auto& j3 = m["joints"]["3"];
    const std::string want =
        "short-case / " + c + ": " + verdict + ", iae " + g4(j2["iae"]) + " " + g4(j3["iae"]) +
        " rad s, overshoot_pct " + g4(j2["overshoot_pct"]) + " " +
        (j3["overshoot_pct"].is_null() ? "-" : g4(j3["overshoot_pct"])) +
        " %, steady_state_error_tail max " +
        g4(std::max(j2["steady_state_error_tail"].get<double>(),
                    j3["steady_state_error_tail"].get<double>())) +
        " rad, peak_torque max " +
        g4(std::max(j2["peak_torque"].get<double>(), j3["peak_torque"].get<double>())) +
        " N m, effort " + g4(m["effort"]) + " N^2 m^2 s -> " + (dir_ / "o" / c).string();
    EXPECT_EQ(got[i], want);
  }
  EXPECT_EQ(got[2], "2 runs: " + std::to_string(settled) + " settled, " +
                        std::to_string(not_settled) + " not settled, 0 diverging, 0 failed");
}

TEST_F(RunSummary, SummaryJsonIsTheReportsWhereItApplies) {
  ASSERT_EQ(spacearm("run " + kCase + " --out " + (dir_ / "o").string() + " --quiet").status, 0);
  const auto s = nlohmann::json::parse(readFile(dir_ / "o" / "summary.json"));
  const auto m = nlohmann::json::parse(readFile(dir_ / "o" / "fsmpid" / "metrics.json"));
  EXPECT_EQ(s["format_version"], m["format_version"]);
  EXPECT_EQ(s["program"]["version"], m["program"]["version"]);
  ASSERT_EQ(s["scenarios"].size(), 1u);
  EXPECT_EQ(s["scenarios"][0]["name"], "short-case");
  EXPECT_EQ(s["scenarios"][0]["source"], kCase);
  EXPECT_EQ(s["scenarios"][0]["sha256"], sha256sum(kCase));
  ASSERT_EQ(s["runs"].size(), 2u);
  nlohmann::json metrics = m;
  metrics.erase("format_version");
  metrics.erase("program");
  EXPECT_EQ(s["runs"][0], metrics);
  // The report of the same case (the report_command fixture) has the same scenario entry and
  // the same runs, field for field; it adds the claims and the model section.
  fs::path report = fs::path(SPACEARM_REPORTS_DIR) / "a";
  if (!fs::exists(report / "summary.json")) {
    report = dir_ / "report";
    ASSERT_EQ(spacearm("report " + kCase + " --out " + report.string() + " -q").status, 0);
  }
  const auto rs = nlohmann::json::parse(readFile(report / "summary.json"));
  EXPECT_EQ(rs["format_version"], s["format_version"]);
  // The report also lists the three.js it copies into js/ for its pages; a run writes no page.
  nlohmann::json report_program = rs["program"];
  auto& deps = report_program["dependencies"];
  ASSERT_FALSE(deps.empty());
  EXPECT_EQ(deps.back()["name"], "three.js");
  deps.erase(deps.size() - 1);
  EXPECT_EQ(report_program, s["program"]);
  EXPECT_EQ(rs["scenarios"], s["scenarios"]);
  EXPECT_EQ(rs["runs"], s["runs"]);
  // And the resolved scenario beside the runs, as the report's case folder has it.
  EXPECT_EQ(readFile(dir_ / "o" / "scenario.toml"), readFile(report / "short-case/scenario.toml"));
}

TEST_F(RunSummary, AFailedRunSaysSoAndExitsWithOne) {
  // Far too little wall time for the 3 s case.
  const Result r =
      spacearm("run " + kCase + " --out " + (dir_ / "o").string() + " --max-wall 0.001");
  ASSERT_EQ(r.status, 1) << r.out;
  EXPECT_NE(r.out.find("short-case / fsmpid: FAILED"), std::string::npos) << r.out;
  const auto s = nlohmann::json::parse(readFile(dir_ / "o" / "summary.json"));
  EXPECT_FALSE(s["runs"][0]["ok"].get<bool>());
  EXPECT_TRUE(s["runs"][0]["failure"].is_string());
}

// The 7-joint arm under pid with its default gains is unstable (K_D K_P = 40 < J K_I): its run
// completes, so the default exit status is 0; --fail-on diverging makes it 1, after writing. Its
// URDF's efforts are only checked here (saturate = false), so that fsmpid and ctc settle.
TEST_F(RunSummary, FailOnSetsTheExitStatusFromTheVerdicts) {
  const std::string arms = std::string(SPACEARM_SOURCE_DIR) + "/tests/arms/";
  std::string text = readFile(arms + "ssrms-step.toml");
  const std::string urdf = "urdf = \"ssrms-like.urdf\"";
  ASSERT_NE(text.find(urdf), std::string::npos);
  text.replace(text.find(urdf), urdf.size(), "urdf = \"" + arms + "ssrms-like.urdf\"");
  const std::string arm = (dir_ / "ssrms-step.toml").string();
  std::ofstream(arm) << text << "\n[control]\nsaturate = false\n";
  const Result plain = spacearm("run " + arm + " --out " + (dir_ / "a").string());
  ASSERT_EQ(plain.status, 0) << plain.out;
  EXPECT_NE(plain.out.find("ssrms-step / pid: diverging"), std::string::npos) << plain.out;
  EXPECT_NE(plain.out.find("3 runs: 2 settled, 0 not settled, 1 diverging, 0 failed"),
            std::string::npos)
      << plain.out;
  // The warning before the runs names the alpha that would meet the condition.
  EXPECT_NE(plain.out.find("warning: ssrms-step: pid's gains"), std::string::npos) << plain.out;
  EXPECT_NE(plain.out.find("alpha above"), std::string::npos) << plain.out;
  const auto s = nlohmann::json::parse(readFile(dir_ / "a" / "summary.json"));
  ASSERT_EQ(s["runs"].size(), 3u);
  EXPECT_EQ(s["runs"][1]["verdict"]["verdict"], "diverging");
  EXPECT_FALSE(s["runs"][1]["verdict"]["reasons"].empty());
  EXPECT_EQ(s["runs"][0]["verdict"]["verdict"], "settled");
  EXPECT_TRUE(s["runs"][0]["verdict"]["settling_time_s"].is_number());

  const Result strict =
      spacearm("run " + arm + " --out " + (dir_ / "b").string() + " --fail-on failed,diverging");
  EXPECT_EQ(strict.status, 1) << strict.out;
  EXPECT_NE(strict.out.find("--fail-on diverging: ssrms-step / pid: diverging"), std::string::npos)
      << strict.out;
  EXPECT_TRUE(fs::exists(dir_ / "b" / "summary.json"));  // everything written first
  EXPECT_TRUE(fs::exists(dir_ / "b" / "ctc" / "metrics.json"));
  // A condition no run meets: 0; the efforts the URDF gives are passed (checked, not clipped): 1.
  EXPECT_EQ(spacearm("run " + arm + " --out " + (dir_ / "c").string() + " --fail-on not-settled -q")
                .status,
            0);
  EXPECT_EQ(
      spacearm("run " + arm + " --out " + (dir_ / "s").string() + " --fail-on saturated -q").status,
      1);
  // Not a condition: bad input, nothing run.
  const Result bad = spacearm("run " + arm + " --out " + (dir_ / "d").string() + " --fail-on late");
  EXPECT_EQ(bad.status, 2) << bad.out;
  EXPECT_FALSE(fs::exists(dir_ / "d"));
}

TEST_F(RunSummary, EachDefaultFolderHasItsOwnSummary) {
  ASSERT_EQ(spacearm("run --case open-loop-coast-dem -q", dir_).status, 0);
  const fs::path d = dir_ / "runs" / "open-loop-coast-dem";
  const auto s = nlohmann::json::parse(readFile(d / "summary.json"));
  EXPECT_EQ(s["scenarios"][0]["source"], "embedded:open-loop-coast-dem");
  ASSERT_EQ(s["runs"].size(), 1u);
  EXPECT_EQ(s["runs"][0]["controller"], "open-loop");
  EXPECT_TRUE(s["runs"][0]["effort"].is_null());  // no tracking metrics in open loop
  EXPECT_TRUE(fs::exists(d / "trace.csv"));
  EXPECT_TRUE(fs::exists(d / "scenario.toml"));
}

}  // namespace
