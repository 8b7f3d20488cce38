// `spacearm compare` through the real executable, on reports of 0.5 s cases made once by the
// compare_command_reports fixture: identical reports, one gain changed, a case missing, bad
// input, the output folder's rules, tolerance files.
#include <gtest/gtest.h>
#include <sys/stat.h>

#include <nlohmann/json.hpp>

#include "cli/Spacearm.h"

namespace spacearm::testing {
namespace {

namespace fs = std::filesystem;

const fs::path kReports = SPACEARM_COMPARE_DIR;

std::string q(const fs::path& p) {
  return "'" + p.string() + "'";
}

Result compare(const fs::path& a, const fs::path& b, const std::string& more = "") {
  return spacearm("compare " + q(a) + " " + q(b) + (more.empty() ? "" : " " + more));
}

nlohmann::json json(const fs::path& p) {
  return nlohmann::json::parse(readFile(p));
}

TEST(CompareCommand, TheReportsFilesCarryTheFormatVersion) {
  const nlohmann::json summary = json(kReports / "base/summary.json");
  EXPECT_EQ(summary["format_version"], 2);
  const std::string commit = summary["program"]["commit"];
  EXPECT_FALSE(commit.empty());
  for (const char* run : {"fsmpid", "pid"}) {
    const nlohmann::json m = json(kReports / "base/gain-case" / run / "metrics.json");
    EXPECT_EQ(m["format_version"], 2) << run;
    EXPECT_EQ(m["program"]["commit"], commit) << run;
    EXPECT_EQ(m["program"]["version"], summary["program"]["version"]) << run;
  }
  // The stamp is the file's: the summary's runs and the case page show the metrics alone.
  for (const auto& r : summary["runs"]) EXPECT_FALSE(r.contains("format_version"));
  EXPECT_EQ(readFile(kReports / "base/gain-case/index.html").find("format_version"),
            std::string::npos);
}

TEST(CompareCommand, IdenticalReportsExitZeroAndListNothing) {
  const fs::path out = freshDir("compare", "same") / "out";
  const Result r = compare(kReports / "base", kReports / "base", "--out " + q(out));
  EXPECT_EQ(r.status, 0) << r.out;
  EXPECT_TRUE(has(r, "nothing moved beyond tolerance (2 runs, ")) << r.out;
  EXPECT_FALSE(has(r, "\n  ")) << r.out;  // no line of the table
  const nlohmann::json j = json(out / "compare.json");
  EXPECT_EQ(j["moved"], false);
  EXPECT_EQ(j["format_version"], 2);
  EXPECT_EQ(j["compared"]["runs"], 2);
  EXPECT_GT(j["compared"]["images"].get<int>(), 10);
  for (const char* k :
       {"metrics", "trace_columns", "time_grids", "claims", "images", "one_side_only"})
    EXPECT_TRUE(j[k].empty()) << k;
  const std::string page = readFile(out / "index.html");
  EXPECT_NE(page.find("<style>"), std::string::npos);
  EXPECT_NE(page.find("Nothing moved beyond tolerance."), std::string::npos);
  EXPECT_EQ(page.find("http"), std::string::npos);
  EXPECT_TRUE(fs::exists(out / ".spacearm-output"));

  const Result quiet = compare(kReports / "base", kReports / "base", "--quiet");
  EXPECT_EQ(quiet.status, 0);
  EXPECT_EQ(quiet.out, "");
}

TEST(CompareCommand, OneGainChangedMovesThatControllersMetricsAndFigures) {
  const fs::path out = freshDir("compare", "gain") / "out";
  const Result r = compare(kReports / "base", kReports / "gain", "--out " + q(out));
  EXPECT_EQ(r.status, 1) << r.out;
  EXPECT_TRUE(has(r, "\n  metric        gain-case/pid: joints.2.iae  ")) << r.out;
  EXPECT_TRUE(has(r, "\n  trace column  gain-case/pid: tau2  ")) << r.out;
  EXPECT_TRUE(has(r, "\n  trace column  gain-case/pid: u2  ")) << r.out;
  EXPECT_TRUE(has(r, "\n  image         gain-case/compare-u.png  ")) << r.out;
  EXPECT_FALSE(has(r, "gain-case/fsmpid")) << r.out;  // the other controller did not move

  // The values listed are those of the two metrics.json files.
  const nlohmann::json j = json(out / "compare.json");
  EXPECT_EQ(j["moved"], true);
  const double iae_base = json(kReports / "base/gain-case/pid/metrics.json")["joints"]["2"]["iae"];
  const double iae_gain = json(kReports / "gain/gain-case/pid/metrics.json")["joints"]["2"]["iae"];
  ASSERT_NE(iae_base, iae_gain);
  bool found = false;
  for (const auto& m : j["metrics"])
    if (m["run"] == "gain-case/pid" && m["metric"] == "joints.2.iae") {
      found = true;
      EXPECT_EQ(m["baseline"].get<double>(), iae_base);
      EXPECT_EQ(m["new"].get<double>(), iae_gain);
    }
  EXPECT_TRUE(found);

  // Each moved image: baseline, new and difference beside it, PNG files the page shows.
  ASSERT_FALSE(j["images"].empty());
  const std::string page = readFile(out / "index.html");
  for (const auto& im : j["images"]) {
    for (const char* k : {"baseline_copy", "new_copy", "difference"}) {
      const std::string rel = im[k];
      EXPECT_EQ(readFile(out / rel).substr(1, 3), "PNG") << rel;
      EXPECT_NE(page.find("src=\"" + rel + "\""), std::string::npos) << rel;
    }
    EXPECT_EQ(readFile(out / im["baseline_copy"].get<std::string>()),
              readFile(kReports / "base" / im["path"].get<std::string>()));
    EXPECT_GT(im["differing_pixels"].get<int>(), 0);
  }
  EXPECT_NE(page.find(std::to_string(iae_base).substr(0, 6)), std::string::npos);
}

TEST(CompareCommand, RunOutputsCompareLikeReportsButNotWithThem) {
  const fs::path d = freshDir("compare", "runs");
  const std::string cases = std::string(SPACEARM_SOURCE_DIR) + "/tests/cli/";
  ASSERT_EQ(spacearm("run " + cases + "compare-base.toml --out " + q(d / "base")).status, 0);
  ASSERT_EQ(spacearm("run " + cases + "compare-gain.toml --out " + q(d / "gain")).status, 0);
  const Result same = compare(d / "base", d / "base");
  EXPECT_EQ(same.status, 0) << same.out;
  EXPECT_TRUE(has(same, "nothing moved beyond tolerance (2 runs, ")) << same.out;
  const Result moved = compare(d / "base", d / "gain");
  EXPECT_EQ(moved.status, 1) << moved.out;
  EXPECT_TRUE(has(moved, "\n  metric        pid: joints.2.iae  ")) << moved.out;
  EXPECT_FALSE(has(moved, "fsmpid")) << moved.out;
  const Result mixed = compare(d / "base", kReports / "base");
  EXPECT_EQ(mixed.status, 2);
  EXPECT_TRUE(has(mixed, (d / "base").string() + ": the output of spacearm run, compared with a "
                                                 "report"))
      << mixed.out;
}

TEST(CompareCommand, ACaseOnOneSideIsListed) {
  const Result fewer = compare(kReports / "two", kReports / "base");
  EXPECT_EQ(fewer.status, 1) << fewer.out;
  EXPECT_TRUE(has(fewer, "\n  only baseline case other-case")) << fewer.out;
  EXPECT_FALSE(has(fewer, "gain-case/")) << fewer.out;
  const Result more = compare(kReports / "base", kReports / "two");
  EXPECT_EQ(more.status, 1) << more.out;
  EXPECT_TRUE(has(more, "\n  only new      case other-case")) << more.out;
}

TEST(CompareCommand, BadInputIsExitTwoNamingThePathAndLeavesTheOutputAlone) {
  const fs::path d = freshDir("compare", "bad");
  const fs::path out = d / "out";
  ASSERT_EQ(compare(kReports / "base", kReports / "base", "--out " + q(out)).status, 0);
  const auto before = treeOf(out);

  const Result missing = compare(d / "nope", kReports / "base", "--out " + q(out));
  EXPECT_EQ(missing.status, 2);
  EXPECT_EQ(missing.out, "spacearm: compare: " + (d / "nope").string() + ": no such folder\n");

  fs::create_directories(d / "foreign");
  std::ofstream(d / "foreign" / "notes.txt") << "not a report\n";
  const Result foreign = compare(kReports / "base", d / "foreign", "--out " + q(out));
  EXPECT_EQ(foreign.status, 2);
  EXPECT_TRUE(has(foreign, (d / "foreign").string() + ": neither a spacearm report"))
      << foreign.out;

  fs::copy(kReports / "base", d / "v2", fs::copy_options::recursive);
  nlohmann::json summary = json(d / "v2" / "summary.json");
  summary["format_version"] = 3;
  std::ofstream(d / "v2" / "summary.json") << summary.dump(2);
  const Result v2 = compare(kReports / "base", d / "v2", "--out " + q(out));
  EXPECT_EQ(v2.status, 2);
  EXPECT_TRUE(has(v2, (d / "v2" / "summary.json").string() +
                          ": format version 3, this spacearm compares format version 2"))
      << v2.out;
  EXPECT_EQ(treeOf(out), before);

  // A folder of the user's files is not taken.
  fs::create_directories(d / "mine");
  std::ofstream(d / "mine" / "thesis.tex") << "x";
  const Result mine = compare(kReports / "base", kReports / "base", "--out " + q(d / "mine"));
  EXPECT_EQ(mine.status, 2);
  EXPECT_FALSE(fs::exists(d / "mine" / "index.html"));
}

TEST(CompareCommand, ATolerancesFileOverridesAndItsBadKeysAreLocated) {
  const fs::path d = freshDir("compare", "tol");
  std::ofstream(d / "loose.toml") << "[metrics]\niae = { rtol = 1 }\n[images]\nmax_channel = 255\n";
  const Result loose =
      compare(kReports / "base", kReports / "gain", "--tolerances " + q(d / "loose.toml"));
  EXPECT_EQ(loose.status, 1) << loose.out;
  EXPECT_FALSE(has(loose, ": joints.2.iae ")) << loose.out;
  EXPECT_TRUE(has(loose, "gain-case/pid: joints.2.ise ")) << loose.out;
  EXPECT_FALSE(has(loose, "\n  image ")) << loose.out;

  std::ofstream(d / "bad.toml") << "[metrics]\n\"joints.2.iea\" = { rtol = 1 }\n";
  const Result bad =
      compare(kReports / "base", kReports / "gain", "--tolerances " + q(d / "bad.toml"));
  EXPECT_EQ(bad.status, 2);
  EXPECT_TRUE(has(bad, "spacearm: compare: " + (d / "bad.toml").string() +
                           ":2:1: metrics.joints.2.iea: not a metric of metrics.json"))
      << bad.out;
}

TEST(CompareCommand, NanTolerancesAreRefusedByTheirOption) {
  const Result nan = compare(kReports / "base", kReports / "gain", "--rtol nan --image-share nan");
  EXPECT_EQ(nan.status, 2);
  // The command line's check of every numeric option answers first; the library's own
  // (compare_test, NanInfAndNegativeTolerancesAreRefusedByName) stays behind it.
  EXPECT_EQ(nan.out,
            "--rtol: must be a finite number (got 'nan')\nRun with --help for more information.\n");
  const Result share = compare(kReports / "base", kReports / "gain", "--image-share nan");
  EXPECT_EQ(share.status, 2);
  EXPECT_EQ(share.out,
            "--image-share: must be a finite number (got 'nan')\nRun with --help for more "
            "information.\n");
  const Result inf = compare(kReports / "base", kReports / "gain", "--atol inf");
  EXPECT_EQ(inf.status, 2);
  EXPECT_TRUE(has(inf, "--atol: Value inf not in range")) << inf.out;  // CLI11's range check
}

TEST(CompareCommand, HostileFilesAreRefusedByNameAndLeaveNoOutput) {
  const fs::path d = freshDir("compare", "hostile");
  const fs::path out = d / "out";
  // A pipe as --tolerances: refused, not waited on.
  ASSERT_EQ(::mkfifo((d / "tol.toml").c_str(), 0600), 0);
  const Result fifo = compare(kReports / "base", kReports / "base",
                              "--tolerances " + q(d / "tol.toml") + " --out " + q(out));
  EXPECT_EQ(fifo.status, 2);
  EXPECT_EQ(fifo.out, "spacearm: compare: " + (d / "tol.toml").string() +
                          ": is a pipe (FIFO), not a regular file; refusing to read it\n");
  // metrics.json nested 200,000 deep.
  fs::copy(kReports / "base", d / "deep", fs::copy_options::recursive);
  const fs::path metrics = d / "deep" / "gain-case" / "pid" / "metrics.json";
  ASSERT_TRUE(fs::exists(metrics));
  std::ofstream(metrics) << std::string(200000, '[') << std::string(200000, ']');
  const Result deep = compare(kReports / "base", d / "deep", "--out " + q(out));
  EXPECT_EQ(deep.status, 2);
  EXPECT_EQ(deep.out, "spacearm: compare: " + metrics.string() +
                          ": arrays and objects nested deeper than 64 levels (at byte 64); not a "
                          "file spacearm wrote\n");
  // A claim's text that is a number.
  fs::copy(kReports / "base", d / "B", fs::copy_options::recursive);
  nlohmann::json summary = json(d / "B" / "summary.json");
  ASSERT_GE(summary["claims"].size(), 2u);
  summary["claims"][1]["claim"] = 3;
  std::ofstream(d / "B" / "summary.json") << summary.dump(2);
  const Result claim = compare(kReports / "base", d / "B", "--out " + q(out));
  EXPECT_EQ(claim.status, 2);
  EXPECT_EQ(claim.out, "spacearm: compare: " + (d / "B" / "summary.json").string() +
                           ": /claims/1/claim: expected a string, got a number\n");
  // A PNG that says it is 20000 x 20000: refused from its header, at once.
  fs::copy(kReports / "base", d / "big", fs::copy_options::recursive);
  std::string png;
  for (const auto& e : fs::recursive_directory_iterator(d / "big"))
    if (e.path().extension() == ".png") {
      png = e.path().string();
      break;
    }
  ASSERT_FALSE(png.empty());
  std::string bytes = readFile(png);
  for (int i = 0; i < 8; ++i) bytes[16 + i] = "\x00\x00\x4e\x20\x00\x00\x4e\x20"[i];
  std::ofstream(png, std::ios::binary) << bytes;
  const Result big = compare(kReports / "base", d / "big", "--out " + q(out));
  EXPECT_EQ(big.status, 2);
  EXPECT_EQ(big.out, "spacearm: compare: " + png +
                         ": a PNG of 20000 x 20000 pixels, over the 16384 pixels a side and 32 "
                         "Mpixel in all that compare decodes; not a figure spacearm wrote\n");
  // A message quoting a file's control characters is echoed with them escaped.
  fs::create_directories(d / "esc" / "pid");
  std::ofstream(d / "esc" / "pid" / "trace.csv") << "t,q2\n0,\x1b[31mred\n";
  fs::create_directories(d / "esc2" / "pid");
  std::ofstream(d / "esc2" / "pid" / "trace.csv") << "t,q2\n0,1\n";
  const Result esc = compare(d / "esc", d / "esc2");
  EXPECT_EQ(esc.status, 2);
  EXPECT_EQ(esc.out, "spacearm: compare: " + (d / "esc" / "pid" / "trace.csv").string() +
                         ":2: q2: '\\e[31mred' is not a number\n");
  EXPECT_FALSE(fs::exists(out));
  fs::remove_all(d);
}

}  // namespace
}  // namespace spacearm::testing
