// The report's robustness and tuning section through the executable, each part against a second
// path: the sweep's rows against `spacearm sweep`, the tuned gains against `spacearm tune` with
// the command the page prints, and the compared numbers against the runs' own metrics.json and
// a `spacearm run` of the tuned scenario.
#include <gtest/gtest.h>

#include <nlohmann/json.hpp>

#include "Spacearm.h"

namespace spacearm {
namespace {

namespace fs = std::filesystem;
using nlohmann::json;
using testing::freshDir;
using testing::has;
using testing::readFile;
using testing::spacearm;

const std::string kDir = std::string(SPACEARM_SOURCE_DIR) + "/tests/cli/";

// One report of the short case with the small sweep, made once for the tests below.
const fs::path& report() {
  static const fs::path dir = [] {
    const fs::path d = freshDir("robustness", "report");
    const auto r = spacearm("report '" + kDir + "robustness-case.toml' --robustness '" + kDir +
                            "robustness-sweep.toml' --out '" + (d / "out").string() +
                            "' --no-animation --quiet");
    EXPECT_EQ(r.status, 0) << r.out;
    return d / "out";
  }();
  return dir;
}

json summary() {
  return json::parse(readFile(report() / "summary.json"));
}

// The CSV without its last column (wall_s).
std::string withoutWallTimes(const std::string& csv) {
  std::string out;
  std::size_t start = 0;
  while (start < csv.size()) {
    const std::size_t end = csv.find('\n', start);
    const std::string line = csv.substr(start, end - start);
    out += line.substr(0, line.rfind(',')) + "\n";
    start = end + 1;
  }
  return out;
}

TEST(ReportRobustness, TheSweepsRowsAreThoseOfSpacearmSweep) {
  const fs::path d = freshDir("robustness", "sweep");
  const auto r = spacearm("sweep '" + kDir + "robustness-sweep.toml' --format csv --out '" +
                          (d / "s").string() + "' --quiet");
  ASSERT_EQ(r.status, 0) << r.out;
  const std::string mine = readFile(report() / "robustness/runs.csv");
  ASSERT_FALSE(mine.empty());
  EXPECT_EQ(mine, withoutWallTimes(readFile(d / "s/runs.csv")));
  EXPECT_EQ(mine.find("wall_s"), std::string::npos);
  // Its page and figures beside it, linked from the index.
  EXPECT_TRUE(fs::exists(report() / "robustness/sweep/index.html"));
  EXPECT_TRUE(fs::exists(report() / "robustness/sweep/iae.png"));
  const std::string index = readFile(report() / "index.html");
  EXPECT_NE(index.find("<section id=\"robustness\">"), std::string::npos);
  EXPECT_NE(index.find("href=\"robustness/sweep/index.html\""), std::string::npos);
  EXPECT_NE(index.find("src=\"robustness/sweep/iae.png\""), std::string::npos);
  const json s = summary()["robustness"]["sweep"];
  EXPECT_EQ(s["runs"], 4);
  EXPECT_EQ(s["controllers"]["fsmpid"]["finished"], 4);
}

TEST(ReportRobustness, TheTunedGainsAreThoseOfSpacearmTune) {
  const json t = summary().at("robustness").at("tunings");
  ASSERT_EQ(t.size(), 1u);
  EXPECT_EQ(t[0]["case"], "robustness-case");
  // 10 s after the last event (the disturbance at 2 s), within the 4 s case.
  EXPECT_EQ(t[0]["judged_duration"], 4.0);
  // The limit: fsmpid's largest peak torque in the case.
  const json f = json::parse(readFile(report() / "robustness-case/fsmpid/metrics.json"));
  const double peak = std::max(f["joints"]["2"]["peak_torque"].get<double>(),
                               f["joints"]["3"]["peak_torque"].get<double>());
  EXPECT_EQ(t[0]["peak_torque_limit"].get<double>(), peak);
  // The command the page prints, run: the same gains, bit for bit.
  const std::string index = readFile(report() / "index.html");
  const std::string start = "from <code>spacearm tune ";
  const std::size_t at = index.find(start);
  ASSERT_NE(at, std::string::npos);
  std::string command =
      index.substr(at + start.size(), index.find("</code>", at) - at - start.size());
  for (const auto& [entity, c] : {std::pair<std::string, std::string>{"&apos;", "'"},
                                  {"&#39;", "'"},
                                  {"&lt;", "<"},
                                  {"&gt;", ">"},
                                  {"&quot;", "\""},
                                  {"&amp;", "&"}})
    for (std::size_t q; (q = command.find(entity)) != std::string::npos;)
      command.replace(q, entity.size(), c);
  // The case is named by its file, as given to the report: the command runs as printed.
  ASSERT_EQ(command.rfind(kDir + "robustness-case.toml ", 0), 0u) << command;
  const fs::path d = freshDir("robustness", "tune");
  const auto r = spacearm("tune " + command + " --out '" + (d / "t.toml").string() + "' --quiet");
  ASSERT_EQ(r.status, 0) << command << "\n" << r.out;
  auto gains = [](const std::string& toml) {
    std::string out;
    for (const char* key : {"KPN = ", "KDN = ", "alpha = "}) {
      // The [control.smpid] table's values.
      const std::size_t table = toml.find("[control.smpid]");
      const std::size_t k = toml.find(key, table);
      out += toml.substr(k, toml.find('\n', k) - k) + "\n";
    }
    return out;
  };
  const std::string tuned = readFile(report() / "robustness/tuned-robustness-case-smpid.toml");
  EXPECT_EQ(gains(tuned), gains(readFile(d / "t.toml")));
  EXPECT_NE(gains(tuned).find("KPN = "), std::string::npos);
}

double iaeSum(const json& m) {
  return m["joints"]["2"]["iae"].get<double>() + m["joints"]["3"]["iae"].get<double>();
}

TEST(ReportRobustness, TheComparedNumbersAreTheRunsOwn) {
  const json all_summary = summary();
  const json& c = all_summary["robustness"]["comparisons"];
  const json* iae = nullptr;
  for (const auto& e : c)
    if (e["metric"] == "iae") iae = &e;
  ASSERT_NE(iae, nullptr);
  const json f = json::parse(readFile(report() / "robustness-case/fsmpid/metrics.json"));
  const json centre = json::parse(readFile(report() / "robustness-case/smpid/metrics.json"));
  EXPECT_EQ((*iae)["fsmpid"].get<double>(), iaeSum(f));
  EXPECT_EQ((*iae)["centre"].get<double>(), iaeSum(centre));
  // The tuned scenario, run as a user would: the same IAE.
  const fs::path d = freshDir("robustness", "rerun");
  const auto r =
      spacearm("run '" + (report() / "robustness/tuned-robustness-case-smpid.toml").string() +
               "' --out '" + (d / "r").string() + "' --quiet");
  ASSERT_EQ(r.status, 0) << r.out;
  EXPECT_EQ((*iae)["tuned"].get<double>(),
            iaeSum(json::parse(readFile(d / "r/smpid/metrics.json"))));
  // The audit uses the study: the sweep's plants in the uncertainty claim.
  bool cited = false;
  const json all = summary();
  for (const auto& claim : all["claims"])
    cited =
        cited || claim["evidence"].get<std::string>().find("Over 4 plants") != std::string::npos;
  EXPECT_TRUE(cited);
}

TEST(ReportRobustness, LeftOutWhenNotAskedForOrRefused) {
  const fs::path d = freshDir("robustness", "without");
  const auto r = spacearm("report '" + kDir + "robustness-case.toml' --out '" + (d / "a").string() +
                          "' --only pages --no-animation --quiet");
  ASSERT_EQ(r.status, 0) << r.out;
  EXPECT_FALSE(fs::exists(d / "a/robustness"));
  EXPECT_TRUE(json::parse(readFile(d / "a/summary.json"))["robustness"].is_null());
  EXPECT_EQ(readFile(d / "a/index.html").find("id=\"robustness\""), std::string::npos);
  // An open-loop scenario cannot be swept: refused before anything is written.
  const auto bad = spacearm("report '" + kDir +
                            "robustness-case.toml' --robustness "
                            "open-loop-step-dem --out '" +
                            (d / "b").string() + "'");
  EXPECT_EQ(bad.status, 2) << bad.out;
  EXPECT_TRUE(has(bad, "--robustness: a sweep needs a closed-loop controller")) << bad.out;
  EXPECT_FALSE(fs::exists(d / "b"));
}

}  // namespace
}  // namespace spacearm
