// The command line itself: version, help, unknown commands and options named, missing files,
// option checks, where `run` writes by default, warnings, and cases that fail while others run.
#include <gtest/gtest.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <sstream>

#include "cli/Spacearm.h"

namespace {

namespace fs = std::filesystem;

using spacearm::testing::has;
using spacearm::testing::readFile;
using spacearm::testing::Result;
using spacearm::testing::spacearm;

fs::path freshDir(const std::string& name) {
  return spacearm::testing::freshDir("spacearm-cmdline", name);
}

TEST(CommandLine, VersionAndHelp) {
  const Result v = spacearm("--version");
  EXPECT_EQ(v.status, 0);
  EXPECT_EQ(v.out.rfind("spacearm 0.", 0), 0u) << v.out;
  EXPECT_TRUE(has(v, "(commit ")) << v.out;

  const Result h = spacearm("help");
  EXPECT_EQ(h.status, 0);
  // The program's help (as --help), every command with its line; not the help of `help`.
  EXPECT_EQ(h.out, spacearm("--help").out);
  for (const char* c : {"dem", "gjm", "run", "fuzzy", "report", "show", "compare", "figure",
                        "frame", "list", "sweep", "merge", "tune", "help"})
    EXPECT_TRUE(has(h, std::string("\n  ") + c + " ")) << c << "\n" << h.out;
  const Result hr = spacearm("help report");
  EXPECT_EQ(hr.status, 0);
  for (const char* o : {"--out", "--force", "--jobs", "--max-wall", "--timings", "--only",
                        "--no-animation", "--no-model-section", "--quiet"})
    EXPECT_TRUE(has(hr, o)) << o << "\n" << hr.out;
  for (const char* o : {"--controller", "--format", "--width", "--height", "--out", "--quiet"})
    EXPECT_TRUE(has(spacearm("help figure"), o)) << o;
  EXPECT_TRUE(has(spacearm("help frame"), "--time"));
  const Result hn = spacearm("help frobnicate");
  EXPECT_EQ(hn.status, 2);
  EXPECT_TRUE(has(hn, "unknown command 'frobnicate'")) << hn.out;
}

TEST(CommandLine, UnknownCommandsAndOptionsAreNamed) {
  const Result c = spacearm("frobnicate");
  EXPECT_EQ(c.status, 2);
  EXPECT_TRUE(has(c, "unknown command 'frobnicate'")) << c.out;
  const Result o = spacearm("--frobnicate");
  EXPECT_EQ(o.status, 2);
  EXPECT_TRUE(has(o, "unknown option '--frobnicate'")) << o.out;
  const Result so = spacearm("run --frobnicate");
  EXPECT_EQ(so.status, 2);
  EXPECT_TRUE(has(so, "--frobnicate")) << so.out;
  const Result none = spacearm("");
  EXPECT_EQ(none.status, 2);
  EXPECT_TRUE(has(none, "a command is required")) << none.out;
}

TEST(CommandLine, MissingFilesAndFoldersAreNamed) {
  const fs::path d = freshDir("files");
  const Result m = spacearm("run " + (d / "nope.toml").string() + " --out " + (d / "o").string());
  EXPECT_EQ(m.status, 2);
  EXPECT_TRUE(has(m, (d / "nope.toml").string() + ": no such file")) << m.out;
  const Result f = spacearm("report " + d.string() + " --out " + (d / "o").string());
  EXPECT_EQ(f.status, 2);
  EXPECT_TRUE(has(f, d.string() + ": is a directory, not a scenario file")) << f.out;
  EXPECT_FALSE(fs::exists(d / "o"));
}

// Every bad URDF of the corpus, and the hostile ones made here (a 50,000-deep nesting, a loop of
// symbolic links): exit 2 with the located message, no crash, no hang.
TEST(CommandLine, EveryBadUrdfIsRefusedWithStatus2) {
  const fs::path corpus = fs::path(SPACEARM_SOURCE_DIR) / "tests" / "scenario" / "bad-urdf";
  const fs::path d = freshDir("bad-urdf");
  int files = 0;
  for (const auto& e : fs::directory_iterator(corpus)) {
    if (e.path().extension() != ".toml") continue;
    std::ifstream in(e.path());
    std::string expect;
    std::getline(in, expect);
    expect = expect.substr(std::string("# expect: ").size());
    const Result r = spacearm("run " + e.path().string() + " --out " + (d / "o").string());
    EXPECT_EQ(r.status, 2) << e.path() << "\n" << r.out;
    EXPECT_EQ(r.out, "spacearm: " + (corpus / expect).string() + "\n");
    ++files;
  }
  EXPECT_GE(files, 22);
  std::string deep = "<robot name=\"x\">";
  for (int i = 0; i < 50000; ++i) deep += "<a>";
  std::ofstream(d / "deep.urdf") << deep << "\n";
  std::ofstream(d / "s.toml") << "[system]\nurdf = \"deep.urdf\"\n";
  const Result r = spacearm("run " + (d / "s.toml").string() + " --out " + (d / "o").string());
  EXPECT_EQ(r.status, 2) << r.out;
  EXPECT_EQ(r.out, "spacearm: " + (d / "deep.urdf").string() +
                       ":1:206: element <a>: nested more than 64 elements deep; a URDF needs "
                       "fewer than 10\n");
  fs::create_symlink("loop.urdf", d / "loop.urdf");
  std::ofstream(d / "s.toml") << "[system]\nurdf = \"loop.urdf\"\n";
  const Result loop = spacearm("run " + (d / "s.toml").string() + " --out " + (d / "o").string());
  EXPECT_EQ(loop.status, 2) << loop.out;
  EXPECT_EQ(loop.out, "spacearm: " + (d / "s.toml").string() +
                          ":2:8: system.urdf: loop.urdf: cannot open: Too many levels of symbolic "
                          "links\n");
  EXPECT_FALSE(fs::exists(d / "o"));
}

TEST(CommandLine, OptionValuesAreCheckedWithAShortMessage) {
  for (const char* bad : {"abc", "0", "300", "-1", "1.5"}) {
    const Result r = spacearm(std::string("report --jobs ") + bad);
    EXPECT_EQ(r.status, 2) << bad;
    EXPECT_TRUE(has(r, "--jobs: must be a whole number from 1 to 256")) << r.out;
    EXPECT_LT(r.out.size(), 200u) << r.out;
  }
  const Result w = spacearm("report --max-wall -3");
  EXPECT_EQ(w.status, 2);
  EXPECT_TRUE(has(w, "--max-wall")) << w.out;
  // The fuzzy grid is bounded before it is built.
  const Result g = spacearm("fuzzy --range 5000 --step 0.1");
  EXPECT_EQ(g.status, 2);
  EXPECT_TRUE(has(g, "over 1001 points per axis")) << g.out;
  EXPECT_LT(g.out.size(), 300u);
}

// Every option whose help gives a numeric type, of every command: NaN, infinities and a number
// past double's range are refused with the option named, before anything runs.
TEST(CommandLine, EveryNumericOptionRefusesNanAndInfinity) {
  int checked = 0;
  for (const char* c : {"dem", "gjm", "run", "fuzzy", "report", "show", "compare", "figure",
                        "frame", "list", "sweep", "merge", "tune"}) {
    std::istringstream help(spacearm(std::string("help ") + c).out);
    std::string line;
    while (std::getline(help, line)) {
      std::istringstream words(line);
      std::string option, type;
      words >> option >> type;
      if (option.rfind("--", 0) != 0) continue;
      option = option.substr(option.find_last_of(',') + 1);
      if (type.rfind("FLOAT", 0) != 0 && type.rfind("INT", 0) != 0 && type.rfind("UINT", 0) != 0)
        continue;
      for (const char* bad : {"nan", "inf", "-inf", "1e999", "NaN"}) {
        const Result r = spacearm(std::string(c) + " " + option + " " + bad);
        EXPECT_EQ(r.status, 2) << c << " " << option << " " << bad << ": " << r.out;
        EXPECT_TRUE(has(r, option + ": ")) << c << " " << option << " " << bad << ": " << r.out;
      }
      ++checked;
    }
  }
  EXPECT_GE(checked, 15);
}

TEST(CommandLine, EchoedValuesCarryNoControlCharacters) {
  const Result r = spacearm("compare --rtol \"$(printf '\\033]0;owned\\007')\" a b");
  EXPECT_EQ(r.status, 2);
  EXPECT_TRUE(has(r, "\\e]0;owned\\x07")) << r.out;
  EXPECT_EQ(r.out.find('\x1b'), std::string::npos) << r.out;
  const fs::path d = freshDir("escape");
  // A TOML escape puts the ESC into the string; the message echoes the string.
  std::ofstream(d / "e.toml") << "duration = 0.1\ncontrollers = [\"pid\\u001b[31m\"]\n";
  const Result n = spacearm("run " + (d / "e.toml").string() + " --out " + (d / "o").string());
  EXPECT_EQ(n.status, 2);
  EXPECT_EQ(n.out.find('\x1b'), std::string::npos) << n.out;
  EXPECT_TRUE(has(n, "unknown controller \"pid\\e[31m\"")) << n.out;
}

TEST(CommandLine, RunWithoutOutWritesToAFolderOfItsOwn) {
  const fs::path d = freshDir("runs");
  const Result r = spacearm("run --case open-loop-coast-dem", d);
  ASSERT_EQ(r.status, 0) << r.out;
  EXPECT_TRUE(fs::exists(d / "runs" / "open-loop-coast-dem" / "trace.csv"));
  EXPECT_FALSE(fs::exists(d / "reports"));
  // Again: the case's folder is replaced, nothing else in runs/ is touched.
  std::ofstream(d / "runs" / "mine.txt") << "kept";
  ASSERT_EQ(spacearm("run --case open-loop-coast-dem", d).status, 0);
  EXPECT_EQ(readFile(d / "runs" / "mine.txt"), "kept");
}

TEST(CommandLine, KeysWithoutEffectAreWarnedAbout) {
  const fs::path d = freshDir("warn");
  std::ofstream(d / "w.toml")
      << "duration = 0.2\ncontrollers = [\"pid\"]\n[control.ctc]\nomega = 2.0\n";
  const Result r = spacearm("run " + (d / "w.toml").string() + " --out " + (d / "o").string());
  EXPECT_EQ(r.status, 0) << r.out;
  EXPECT_TRUE(has(r, "warning: " + (d / "w.toml").string() +
                         ":3:1: control.ctc: has no effect: only ctc (also as gjm-rmrc's joint_law) read it"))
      << r.out;
}

// A case over its step limit and a case over the wall-time limit fail; the third completes, the
// report is written with both failures in it, and the exit status is 1.
TEST(CommandLine, FailedCasesAreReportedWhileTheOthersComplete) {
  const fs::path d = freshDir("failing");
  // The good case is far below the wall-time limit even under the sanitizers' slowdown.
  std::ofstream(d / "good.toml") << "duration = 0.05\ncontrollers = [\"pid\"]\n"
                                    "[[reference]]\njoint = 2\nvalue = 0.2\n";
  std::ofstream(d / "stiff.toml") << "duration = 0.5\ncontrollers = [\"pid\"]\n"
                                     "[integrator]\nmax_steps = 20\n"
                                     "[[reference]]\njoint = 2\nvalue = 0.2\n";
  // RK-Merson at 1e-12, its steps bound by stability once fsmpid settles: far over 5 s of wall
  // (CPodes, the closed loops' default, runs these 50000 s inside it).
  std::ofstream(d / "long.toml") << "duration = 50000\noutput_interval = 0.1\n"
                                    "controllers = [\"fsmpid\"]\n"
                                    "[integrator]\nmethod = \"rk-merson\"\n"
                                    "[[reference]]\njoint = 2\nvalue = 0.2\n";
  const Result r =
      spacearm("report " + (d / "good.toml").string() + " " + (d / "stiff.toml").string() + " " +
               (d / "long.toml").string() + " --max-wall 5 --out " + (d / "r").string());
  EXPECT_EQ(r.status, 1) << r.out;
  EXPECT_TRUE(has(r, "FAILED: stiff / pid: stopped at t = ")) << r.out;
  EXPECT_TRUE(has(r, "after 20 integrator steps")) << r.out;
  EXPECT_TRUE(has(r, "FAILED: long / fsmpid: ")) << r.out;
  EXPECT_TRUE(has(r, "over the wall-time limit of 5 s (--max-wall)")) << r.out;
  // The 0.05 s case cannot settle its step in that time: bounded, not settled.
  EXPECT_TRUE(has(r, "(3 runs: 0 settled, 1 not settled, 0 diverging, 2 failed)")) << r.out;
  const auto summary = nlohmann::json::parse(readFile(d / "r" / "summary.json"));
  int ok = 0, failed = 0;
  for (const auto& run : summary["runs"]) (run["ok"].get<bool>() ? ok : failed)++;
  EXPECT_EQ(ok, 1);
  EXPECT_EQ(failed, 2);
  EXPECT_NE(readFile(d / "r" / "stiff" / "index.html").find("after 20 integrator steps"),
            std::string::npos);
}

// --fail-on on `report`: the 0.05 s case cannot settle its step, a completed run: exit 0 by
// default and under --fail-on diverging, 1 under --fail-on not-settled, the report written.
TEST(CommandLine, ReportFailOnCountsTheVerdictsNamed) {
  const fs::path d = freshDir("fail-on");
  std::ofstream(d / "good.toml") << "duration = 0.05\ncontrollers = [\"pid\"]\n"
                                    "[[reference]]\njoint = 2\nvalue = 0.2\n";
  const std::string report =
      "report " + (d / "good.toml").string() + " --no-model-section --only pages --out ";
  const Result plain = spacearm(report + (d / "a").string());
  EXPECT_EQ(plain.status, 0) << plain.out;
  EXPECT_TRUE(has(plain, "(1 run: 0 settled, 1 not settled, 0 diverging, 0 failed)")) << plain.out;
  EXPECT_EQ(spacearm(report + (d / "b").string() + " --fail-on diverging").status, 0);
  const Result strict = spacearm(report + (d / "c").string() + " --fail-on failed,not-settled");
  EXPECT_EQ(strict.status, 1) << strict.out;
  EXPECT_TRUE(has(strict, "--fail-on not-settled: good / pid: not settled")) << strict.out;
  EXPECT_TRUE(fs::exists(d / "c" / "index.html"));
  EXPECT_TRUE(fs::exists(d / "c" / "summary.json"));
  const auto summary = nlohmann::json::parse(readFile(d / "c" / "summary.json"));
  EXPECT_EQ(summary["runs"][0]["verdict"]["verdict"], "not-settled");
  EXPECT_NE(readFile(d / "c" / "good" / "index.html")
                .find("<span class=\"badge run-not-settled\">not settled</span>"),
            std::string::npos);
}

}  // namespace
