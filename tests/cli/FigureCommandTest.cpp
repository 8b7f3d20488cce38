// `spacearm figure` and `spacearm frame` end to end: the report's own bytes from a scenario and
// from run folders, bad names and times, sizes, and the output beside other files.
#include <gtest/gtest.h>

#include <filesystem>
#include <nlohmann/json.hpp>
#include <string>

#include "cli/Spacearm.h"

namespace {

namespace fs = std::filesystem;

using spacearm::testing::freshDir;
using spacearm::testing::has;
using spacearm::testing::readFile;
using spacearm::testing::Result;
using spacearm::testing::spacearm;

const std::string kCase = std::string(SPACEARM_SOURCE_DIR) + "/tests/cli/short-case.toml";

// The report of tests/cli/short-case.toml that the ctest fixture report_command_reports made (or
// made here when the test runs on its own).
fs::path reportDir() {
  const fs::path root = fs::path(SPACEARM_REPORTS_DIR) / "a";
  if (!fs::exists(root / "index.html")) {
    const Result r = spacearm("report " + kCase + " --out " + root.string() + " --jobs 2");
    EXPECT_EQ(r.status, 0) << r.out;
  }
  return root;
}

// Width and height from a PNG's IHDR chunk (bytes 16-23, big-endian).
std::pair<unsigned, unsigned> pngSize(const std::string& png) {
  auto be = [&](std::size_t i) {
    return (unsigned(static_cast<unsigned char>(png[i])) << 24) |
           (unsigned(static_cast<unsigned char>(png[i + 1])) << 16) |
           (unsigned(static_cast<unsigned char>(png[i + 2])) << 8) |
           unsigned(static_cast<unsigned char>(png[i + 3]));
  };
  return {be(16), be(20)};
}

class FigureCommand : public ::testing::Test {
 protected:
  void SetUp() override { dir_ = freshDir("spacearm-figure", "t"); }
  void TearDown() override { fs::remove_all(dir_); }
  fs::path dir_;
};

TEST_F(FigureCommand, FromAScenarioIsTheReportsFile) {
  const fs::path run = reportDir() / "short-case" / "fsmpid";
  for (const std::string name : {"fig12-sliding-surface", "fig15-disturbance"})
    for (const std::string format : {"png", "svg"}) {
      const fs::path out = dir_ / (name + "." + format);
      const Result r = spacearm("figure " + kCase + " " + name + " --format " + format + " --out " +
                                out.string());
      ASSERT_EQ(r.status, 0) << r.out;
      ASSERT_FALSE(readFile(out).empty());
      EXPECT_TRUE(readFile(out) == readFile(run / (name + "." + format))) << name << "." << format;
    }
}

TEST_F(FigureCommand, FromARunFolderIsTheReportsFile) {
  const fs::path report = reportDir();
  // The report's run folder, and its case folder with --controller.
  for (const std::string format : {"png", "svg"}) {
    const fs::path out = dir_ / ("a." + format);
    Result r = spacearm("figure " + (report / "short-case" / "fsmpid").string() +
                        " fig09-trajectory --out " + out.string());
    ASSERT_EQ(r.status, 0) << r.out;
    EXPECT_TRUE(readFile(out) ==
                readFile(report / ("short-case/fsmpid/fig09-trajectory." + format)))
        << format;
    const fs::path out_pid = dir_ / ("pid." + format);
    r = spacearm("figure " + (report / "short-case").string() + " fig10-error --controller pid " +
                 "--out " + out_pid.string());
    ASSERT_EQ(r.status, 0) << r.out;
    EXPECT_TRUE(readFile(out_pid) == readFile(report / ("short-case/pid/fig10-error." + format)));
  }
  // A folder of `spacearm run`: its trace.csv and scenario.toml give the report's figure too.
  const fs::path runs = dir_ / "runs";
  ASSERT_EQ(spacearm("run " + kCase + " --out " + runs.string() + " --quiet").status, 0);
  const Result r = spacearm("figure " + (runs / "fsmpid").string() +
                            " fig11-torque --format svg --out " + (dir_ / "t.svg").string());
  ASSERT_EQ(r.status, 0) << r.out;
  EXPECT_TRUE(readFile(dir_ / "t.svg") == readFile(report / "short-case/fsmpid/fig11-torque.svg"));
}

TEST_F(FigureCommand, UnknownNameListsTheNamesAndWritesNothing) {
  const Result r = spacearm("figure " + kCase + " fig99-nothing", dir_);
  EXPECT_EQ(r.status, 2);
  EXPECT_TRUE(has(r, "no figure 'fig99-nothing'")) << r.out;
  for (const std::string name : {"fig08-gains", "fig15-disturbance", "phase-portrait", "momentum"})
    EXPECT_TRUE(has(r, name)) << name;
  EXPECT_TRUE(fs::is_empty(dir_));
}

TEST_F(FigureCommand, BadSourcesAndLeftOutFiguresAreBadInput) {
  Result r = spacearm("figure " + (dir_ / "missing.toml").string() + " fig10-error");
  EXPECT_EQ(r.status, 2);
  EXPECT_TRUE(has(r, "missing.toml")) << r.out;
  r = spacearm("figure no-such-case fig10-error", dir_);
  EXPECT_EQ(r.status, 2);
  EXPECT_TRUE(has(r, "paper-step")) << r.out;  // the message lists the cases
  // pid is not a sliding-mode law: the report has no Fig. 12 of it.
  r = spacearm("figure " + (reportDir() / "short-case/pid").string() + " fig12-sliding-surface",
               dir_);
  EXPECT_EQ(r.status, 2);
  EXPECT_TRUE(has(r, "left out for pid")) << r.out;
  EXPECT_TRUE(fs::is_empty(dir_));
}

TEST_F(FigureCommand, SizeIsInPointsAndThePngHasTwoPixelsAPoint) {
  const fs::path out = dir_ / "e.png";
  const Result r = spacearm("figure " + (reportDir() / "short-case/fsmpid").string() +
                            " fig10-error --width 500 --height 420 --out " + out.string());
  ASSERT_EQ(r.status, 0) << r.out;
  EXPECT_EQ(pngSize(readFile(out)), std::make_pair(1000u, 840u));
  // The default: the report's figure, drawn for its half slot on the page (440 pt).
  ASSERT_EQ(spacearm("figure " + (reportDir() / "short-case/fsmpid").string() +
                     " fig10-error --out " + (dir_ / "d.png").string())
                .status,
            0);
  EXPECT_EQ(pngSize(readFile(dir_ / "d.png")).first, 880u);
  EXPECT_EQ(spacearm("figure " + kCase + " fig10-error --height 120", dir_).status, 2);
}

TEST_F(FigureCommand, DefaultOutIsTheNameHereAndOtherFilesAreLeftAlone) {
  // A folder full of the user's files, one of them named like another figure.
  for (const std::string f : {"notes.txt", "fig09-trajectory.png", "data.csv"})
    std::ofstream(dir_ / f) << "user's " << f;
  fs::create_directories(dir_ / "sub");
  const Result r =
      spacearm("figure " + (reportDir() / "short-case/fsmpid").string() + " fig10-error", dir_);
  ASSERT_EQ(r.status, 0) << r.out;
  EXPECT_TRUE(readFile(dir_ / "fig10-error.png") ==
              readFile(reportDir() / "short-case/fsmpid/fig10-error.png"));
  for (const std::string f : {"notes.txt", "fig09-trajectory.png", "data.csv"})
    EXPECT_EQ(readFile(dir_ / f), "user's " + f);
  // --out naming a folder: NAME.FORMAT inside it; and nothing else is left there (no temporary).
  ASSERT_EQ(spacearm("figure " + (reportDir() / "short-case/fsmpid").string() +
                     " fig10-error --format pdf --out " + (dir_ / "sub").string())
                .status,
            0);
  EXPECT_TRUE(readFile(dir_ / "sub/fig10-error.pdf") ==
              readFile(reportDir() / "short-case/fsmpid/fig10-error.pdf"));
  std::size_t entries = 0;
  for ([[maybe_unused]] const auto& e : fs::directory_iterator(dir_)) ++entries;
  EXPECT_EQ(entries, 5u);  // the three files, sub/, fig10-error.png
  EXPECT_EQ(
      spacearm("figure " + kCase + " fig10-error --out " + (dir_ / "no/x.png").string()).status, 2);
}

TEST_F(FigureCommand, FrameAtTheMiddleIsTheReportsFrame) {
  const fs::path report = reportDir();
  // The report's frame is the row nearest the middle of the 3 s run.
  for (const std::string& source : {kCase, (report / "short-case").string()}) {
    const fs::path out = dir_ / "f.png";
    const Result r = spacearm("frame " + source + " --time 1.5 --out " + out.string());
    ASSERT_EQ(r.status, 0) << r.out;
    EXPECT_TRUE(readFile(out) == readFile(report / "short-case/frames/fsmpid-frame.png")) << source;
  }
  // Nearest row: 1.509 is nearer 1.5 than 1.52 (rows every 0.02 s), so the same frame.
  ASSERT_EQ(spacearm("frame " + (report / "short-case/fsmpid").string() + " --time 1.509 --out " +
                     (dir_ / "g.png").string())
                .status,
            0);
  EXPECT_TRUE(readFile(dir_ / "g.png") == readFile(report / "short-case/frames/fsmpid-frame.png"));
}

TEST_F(FigureCommand, FrameOutsideTheRunIsBadInput) {
  for (const std::string t : {"3.5", "-0.1"}) {
    const Result r = spacearm("frame " + kCase + " --time " + t, dir_);
    EXPECT_EQ(r.status, 2) << t;
    EXPECT_TRUE(has(r, "outside the run (0 to 3 s)")) << r.out;
  }
  const Result jpg = spacearm("frame " + kCase + " --time 1 --out x.jpg", dir_);
  EXPECT_EQ(jpg.status, 2);
  EXPECT_TRUE(has(jpg, "a frame is a PNG")) << jpg.out;
  EXPECT_TRUE(fs::is_empty(dir_));
}

}  // namespace
