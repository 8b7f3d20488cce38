// Reading a side: its kind, runs and images; what it refuses, by path.
#include "compare/ReportSide.h"

#include <gtest/gtest.h>

#include <fstream>

#include "TempDir.h"
#include "compare/CompareError.h"
#include "compare/CompareReports.h"

namespace spacearm::compare {
namespace {

namespace fs = std::filesystem;

void write(const fs::path& p, const std::string& text) {
  fs::create_directories(p.parent_path());
  std::ofstream(p) << text;
}

std::string errorOf(const fs::path& root) {
  try {
    readReportSide(root);
  } catch (const CompareError& e) {
    return e.what();
  }
  return "no error";
}

TEST(ReportSide, AReportsRunsAndImages) {
  test_support::TempDir d("spacearm-side");
  write(d.path() / "summary.json", R"({"format_version": 2, "claims": []})");
  write(d.path() / "case" / "pid" / "metrics.json", R"({"format_version": 2})");
  write(d.path() / "case" / "pid" / "trace.csv", "t\n0\n");
  write(d.path() / "case" / "pid" / "fig.png", "");
  write(d.path() / "model" / "a.png", "");
  write(d.path() / ".case.spacearm-staging-1" / "x" / "trace.csv", "t\n");
  write(d.path() / "compare" / "compare.json", "{}");  // a compare output kept inside
  write(d.path() / "compare" / "images" / "1-x-difference.png", "");
  const ReportSide s = readReportSide(d.path());
  EXPECT_TRUE(s.report);
  ASSERT_EQ(s.runs.size(), 1u);
  EXPECT_EQ(s.runs.begin()->first, "case/pid");
  EXPECT_EQ(s.images, (std::vector<std::string>{"case/pid/fig.png", "model/a.png"}));
}

TEST(ReportSide, MissingForeignAndOtherFormatsAreRefusedByPath) {
  test_support::TempDir d("spacearm-side");
  EXPECT_EQ(errorOf(d.path() / "nope"), (d.path() / "nope").string() + ": no such folder");
  write(d.path() / "file", "x");
  EXPECT_EQ(errorOf(d.path() / "file"), (d.path() / "file").string() + ": not a folder");
  write(d.path() / "foreign" / "notes.txt", "x");
  EXPECT_EQ(errorOf(d.path() / "foreign"),
            (d.path() / "foreign").string() +
                ": neither a spacearm report (no summary.json) nor the output of spacearm run (no "
                "trace.csv or metrics.json)");
  write(d.path() / "v2" / "summary.json", R"({"format_version": 3})");
  EXPECT_EQ(errorOf(d.path() / "v2"),
            (d.path() / "v2" / "summary.json").string() +
                ": format version 3, this spacearm compares format version 2: make both with the "
                "same spacearm");
  write(d.path() / "old" / "pid" / "metrics.json", R"({"case": "c"})");
  EXPECT_EQ(errorOf(d.path() / "old").substr(0, (d.path() / "old").string().size() + 36),
            (d.path() / "old" / "pid" / "metrics.json").string() + ": no format_version");
}

TEST(ReportSide, AReportIsNotComparedWithARunOutput) {
  test_support::TempDir d("spacearm-side");
  write(d.path() / "r" / "summary.json", R"({"format_version": 2, "claims": []})");
  write(d.path() / "o" / "pid" / "trace.csv", "t\n0\n");
  // `run` writes a summary.json too, without the claims audit: still a run output.
  write(d.path() / "o" / "summary.json", R"({"format_version": 2, "runs": []})");
  EXPECT_FALSE(readReportSide(d.path() / "o").report);
  try {
    compareReports(d.path() / "r", d.path() / "o", ToleranceSettings{});
    FAIL();
  } catch (const CompareError& e) {
    EXPECT_EQ(std::string(e.what()).substr(0, (d.path() / "o").string().size() + 30),
              (d.path() / "o").string() + ": the output of spacearm run, ");
  }
}

}  // namespace
}  // namespace spacearm::compare
