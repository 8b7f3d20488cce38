// The output folder: nothing spacearm did not write is removed or replaced, system folders are
// refused, a report is replaced in one step (a kill -9 at any moment leaves the old or the new
// one), stale staging is cleaned, and every bad scenario file of the corpus leaves it untouched.
#include <fcntl.h>
#include <gtest/gtest.h>
#include <signal.h>
#include <spawn.h>
#include <sys/stat.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <chrono>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <thread>

#include "cli/Spacearm.h"

extern char** environ;

namespace {

namespace fs = std::filesystem;

using spacearm::testing::has;
using spacearm::testing::readFile;
using spacearm::testing::Result;
using spacearm::testing::spacearm;
using spacearm::testing::treeOf;

fs::path freshDir(const std::string& name) {
  return spacearm::testing::freshDir("spacearm-output", name);
}

// A short open-loop case: its report takes a few seconds (the model section's runs).
void writeCase(const fs::path& file, const std::string& name, double torque = 0.5) {
  std::ofstream(file) << "name = \"" << name << "\"\nduration = 0.3\n[[torque]]\njoint = 2\n"
                      << "constant = " << torque << "\n";
}

std::vector<std::string> stagingLeftIn(const fs::path& dir) {
  std::vector<std::string> left;
  for (const auto& e : fs::directory_iterator(dir))
    if (e.path().filename().string().find("spacearm-staging") != std::string::npos)
      left.push_back(e.path().filename());
  return left;
}

// The reproducer: a case named like a folder of the user's, written into the user's folder.
TEST(OutputSafety, AUsersFoldersAreNeverRemoved) {
  const fs::path d = freshDir("data-loss");
  fs::create_directories(d / "src");
  fs::create_directories(d / "model");
  std::ofstream(d / "src" / "precious.c") << "int main() {}\n";
  std::ofstream(d / "model" / "w") << "weights";
  std::ofstream(d / "s.toml") << "name = \"src\"\nduration = 0.2\n";
  const auto before = treeOf(d);
  for (const char* force : {"", " --force"}) {
    const Result r = spacearm("report s.toml --out ." + std::string(force), d);
    EXPECT_EQ(r.status, 2) << r.out;
    EXPECT_TRUE(treeOf(d) == before) << force;
  }
  EXPECT_TRUE(has(spacearm("report s.toml --out .", d), "holds files spacearm did not write"));
  EXPECT_TRUE(has(spacearm("report s.toml --out . --force", d),
                  "'model' there was not written by spacearm"));
}

// With --force, spacearm writes beside the user's files and, on the next run, replaces only
// its own: the user's plain files are the same files (same inode) afterwards.
TEST(OutputSafety, ForceWritesBesideTheUsersFilesAndReplacesOnlyItsOwn) {
  const fs::path d = freshDir("beside");
  fs::create_directories(d / "out" / "src");
  std::ofstream(d / "out" / "src" / "precious.c") << "int main() {}\n";
  std::ofstream(d / "out" / "notes.txt") << "notes";
  writeCase(d / "a.toml", "case-a");
  writeCase(d / "b.toml", "case-b");
  struct stat before {};
  ASSERT_EQ(::stat((d / "out" / "notes.txt").c_str(), &before), 0);
  const std::string out = (d / "out").string();
  EXPECT_EQ(spacearm("report " + (d / "a.toml").string() + " --out " + out).status, 2);
  const Result a = spacearm("report " + (d / "a.toml").string() + " --out " + out + " --force");
  ASSERT_EQ(a.status, 0) << a.out;
  EXPECT_TRUE(fs::exists(d / "out" / "case-a" / "index.html"));
  // Now a previous report is there (its marker): no --force needed; case-a is spacearm's and goes.
  const Result b = spacearm("report " + (d / "b.toml").string() + " --out " + out);
  ASSERT_EQ(b.status, 0) << b.out;
  EXPECT_FALSE(fs::exists(d / "out" / "case-a"));
  EXPECT_TRUE(fs::exists(d / "out" / "case-b" / "index.html"));
  EXPECT_EQ(readFile(d / "out" / "src" / "precious.c"), "int main() {}\n");
  EXPECT_EQ(readFile(d / "out" / "notes.txt"), "notes");
  struct stat after {};
  ASSERT_EQ(::stat((d / "out" / "notes.txt").c_str(), &after), 0);
  EXPECT_EQ(after.st_ino, before.st_ino);
  EXPECT_TRUE(stagingLeftIn(d).empty());
  EXPECT_TRUE(stagingLeftIn(d / "out").empty());
}

TEST(OutputSafety, SystemAndHomeFoldersAreRefused) {
  const fs::path home = freshDir("home");
  for (const std::string& out :
       std::vector<std::string>{"/", "/usr", "/etc", "/tmp", "/usr/share/x", home.string()}) {
    const Result r =
        spacearm("run --case open-loop-coast-dem --out " + out, {}, "HOME='" + home.string() + "'");
    EXPECT_EQ(r.status, 2) << out << ": " << r.out;
    EXPECT_TRUE(has(r, "a system or home folder")) << r.out;
  }
  EXPECT_TRUE(fs::is_empty(home));
}

// A regular file as --out, a reserved or colliding case name: refused before anything runs.
TEST(OutputSafety, BadOutputsAndNamesAreFoundBeforeAnySimulation) {
  const fs::path d = freshDir("early");
  std::ofstream(d / "file") << "mine";
  writeCase(d / "a.toml", "Same");
  writeCase(d / "b.toml", "same");
  const Result f =
      spacearm("report " + (d / "a.toml").string() + " --out " + (d / "file").string());
  EXPECT_EQ(f.status, 2);
  EXPECT_TRUE(has(f, "exists and is not a folder")) << f.out;
  EXPECT_EQ(readFile(d / "file"), "mine");
  const Result c = spacearm("report " + (d / "a.toml").string() + " " + (d / "b.toml").string() +
                            " --out " + (d / "r").string());
  EXPECT_EQ(c.status, 2);
  EXPECT_TRUE(
      has(c, (d / "b.toml").string() + ":1:8: name: case name \"same\" is already the name of "))
      << c.out;
  // Two stems that become one name: located at the file, since no line sets it.
  writeCase(d / "x.toml", "x");
  fs::create_directories(d / "one");
  std::ofstream(d / "one" / "dem open.toml") << "duration = 0.2\n";
  std::ofstream(d / "dem-open.toml") << "duration = 0.2\n";
  const Result s = spacearm("report '" + (d / "one" / "dem open.toml").string() + "' " +
                            (d / "dem-open.toml").string() + " --out " + (d / "r").string());
  EXPECT_EQ(s.status, 2);
  EXPECT_TRUE(has(s, (d / "dem-open.toml").string() +
                         ":1:1: name: case name \"dem-open\" (from the file name) is already"))
      << s.out;
  EXPECT_FALSE(fs::exists(d / "r"));
  EXPECT_TRUE(stagingLeftIn(d).empty());
}

// Every file of the corpus: exit 2, the located message, and the previous output untouched.
TEST(OutputSafety, EveryBadScenarioFileLeavesThePreviousOutput) {
  const fs::path d = freshDir("corpus");
  std::ofstream(d / "good.toml") << "duration = 0.1\n";
  ASSERT_EQ(spacearm("run " + (d / "good.toml").string() + " --out " + (d / "o").string()).status,
            0);
  const auto before = treeOf(d / "o");
  int files = 0;
  for (const auto& e :
       fs::directory_iterator(fs::path(SPACEARM_SOURCE_DIR) / "tests" / "scenario" / "bad")) {
    std::ifstream in(e.path());
    std::string expect;
    std::getline(in, expect);
    expect = expect.substr(std::string("# expect: ").size());
    for (const char* command : {"run", "report"}) {
      const Result r =
          spacearm(std::string(command) + " " + e.path().string() + " --out " + (d / "o").string());
      EXPECT_EQ(r.status, 2) << e.path() << "\n" << r.out;
      EXPECT_EQ(r.out, "spacearm: " + e.path().string() + ":" + expect + "\n");
    }
    ++files;
  }
  EXPECT_GE(files, 50);
  EXPECT_TRUE(treeOf(d / "o") == before);
  EXPECT_TRUE(stagingLeftIn(d).empty());
}

TEST(OutputSafety, StaleStagingOfKilledRunsIsRemovedWhenItsStampProvesIt) {
  const fs::path d = freshDir("stale");
  std::ofstream(d / "good.toml") << "duration = 0.1\n";
  const std::string run = "run " + (d / "good.toml").string() + " --out " + (d / "o").string();
  ASSERT_EQ(spacearm(run).status, 0);
  // Left by processes that are gone (pids above the kernel's pid_max) and by a live one (this).
  const fs::path dead_beside = d / ".o.spacearm-staging-4194999";
  const fs::path dead_inside = d / "o" / ".spacearm-staging-4194997";
  const fs::path live = d / (".o.spacearm-staging-" + std::to_string(::getpid()));
  const fs::path users = d / ".o.spacearm-staging-4194996";  // no stamp: the user's
  for (const fs::path& p : {dead_beside, dead_inside, live, users}) {
    fs::create_directories(p / "x");
    std::ofstream(p / "x" / "f") << "stale";
  }
  for (const auto& [p, pid] : {std::pair{dead_beside, 4194999L}, std::pair{dead_inside, 4194997L}})
    std::ofstream(p / ".spacearm-staging") << "spacearm staging 1\npid " << pid << " start 1\n";
  // This process's own start time (field 22 of /proc/self/stat): a live writer's stamp.
  const std::string stat = readFile("/proc/self/stat");
  std::istringstream fields(stat.substr(stat.rfind(')') + 2));
  std::string start;
  for (int i = 3; i <= 22; ++i) fields >> start;
  std::ofstream(live / ".spacearm-staging")
      << "spacearm staging 1\npid " << ::getpid() << " start " << start << "\n";
  std::ofstream(d / ".o.spacearm-staging-notapid") << "not ours";
  ASSERT_EQ(spacearm(run).status, 0);
  EXPECT_FALSE(fs::exists(dead_beside));
  EXPECT_FALSE(fs::exists(dead_inside));
  EXPECT_TRUE(fs::exists(live / "x" / "f"));
  EXPECT_TRUE(fs::exists(users / "x" / "f"));
  EXPECT_TRUE(fs::exists(d / ".o.spacearm-staging-notapid"));
}

// A run killed between its staging folder's mkdir and its stamp leaves it empty or with a partial
// stamp alone: removed once its process is gone; a folder with anything else in it stays.
TEST(OutputSafety, AStagingFolderKilledBeforeItsStampIsRemoved) {
  const fs::path d = freshDir("unstamped");
  std::ofstream(d / "good.toml") << "duration = 0.1\n";
  const std::string run = "run " + (d / "good.toml").string() + " --out " + (d / "o").string();
  ASSERT_EQ(spacearm(run).status, 0);
  const fs::path empty = d / ".o.spacearm-staging-4194991";
  const fs::path partial = d / ".o.spacearm-staging-4194992";
  const fs::path kept = d / ".o.spacearm-staging-4194993";
  for (const fs::path& p : {empty, partial, kept}) fs::create_directories(p);
  std::ofstream(partial / ".spacearm-staging") << "spacearm sta";
  std::ofstream(kept / ".spacearm-staging") << "spacearm sta";
  std::ofstream(kept / "notes.txt") << "mine";
  ASSERT_EQ(spacearm(run).status, 0);
  EXPECT_FALSE(fs::exists(empty));
  EXPECT_FALSE(fs::exists(partial));
  EXPECT_TRUE(fs::exists(kept / "notes.txt"));
}

// The reproducers through the program: a forged marker listing folders outside --out,
// and a comparison written over its own baseline.
TEST(OutputSafety, AForgedMarkerAndAnInputAsTheOutputAreRefused) {
  const fs::path d = freshDir("forged");
  fs::create_directories(d / "src");
  std::ofstream(d / "src" / "main.c") << "int main() {}\n";
  std::ofstream(d / "good.toml") << "duration = 0.1\n";
  const std::string base = (d / "baseline").string();
  ASSERT_EQ(spacearm("run " + (d / "good.toml").string() + " --out " + base).status, 0);
  fs::create_directories(d / "baseline" / "compare");
  std::ofstream(d / "baseline" / "compare" / "keep") << "mine";
  std::ofstream(d / "baseline" / ".spacearm-output")
      << "spacearm output 2\nd - - ../src\nd - - ../.git\n";
  const auto before = treeOf(d);
  for (const char* force : {"", " --force"}) {
    const Result r = spacearm("run " + (d / "good.toml").string() + " --out " + base + force);
    EXPECT_EQ(r.status, 2) << r.out;
    EXPECT_TRUE(has(r, base + "/.spacearm-output:2: entry '../src': '..' is not a plain name"))
        << r.out;
  }
  EXPECT_TRUE(treeOf(d) == before);
  const fs::path a = d / "A";
  ASSERT_EQ(spacearm("run " + (d / "good.toml").string() + " --out " + a.string()).status, 0);
  const auto report_a = treeOf(a);
  const Result c = spacearm("compare " + a.string() + " " + a.string() + " --out " + a.string());
  EXPECT_EQ(c.status, 2) << c.out;
  EXPECT_TRUE(has(c, "is one of this command's inputs")) << c.out;
  EXPECT_TRUE(treeOf(a) == report_a);
}

// Two runs into one fresh --out at the same moment, five times: one whole output at the end.
TEST(OutputSafety, TwoRunsAtOnceNeverMix) {
  const fs::path d = freshDir("two-at-once");
  writeCase(d / "a.toml", "case", 0.5);
  writeCase(d / "b.toml", "case", -0.5);
  const std::string ra = d / "ref-a", rb = d / "ref-b";
  ASSERT_EQ(spacearm("run " + (d / "a.toml").string() + " --out " + ra).status, 0);
  ASSERT_EQ(spacearm("run " + (d / "b.toml").string() + " --out " + rb).status, 0);
  const auto tree_a = treeOf(ra), tree_b = treeOf(rb);
  ASSERT_NE(tree_a, tree_b);
  for (int i = 0; i < 5; ++i) {
    const std::string out = (d / ("out-" + std::to_string(i))).string();
    const Result both =
        spacearm("run " + (d / "a.toml").string() + " --out " + out + " & " + SPACEARM_EXE +
                 " run " + (d / "b.toml").string() + " --out " + out + "; wait");
    EXPECT_EQ(both.status, 0) << both.out;
    const auto now = treeOf(out);
    EXPECT_TRUE(now == tree_a || now == tree_b) << "a mix in " << out;
  }
}

pid_t start(const std::vector<std::string>& args) {
  std::vector<char*> argv;
  std::string exe = SPACEARM_EXE;
  argv.push_back(exe.data());
  std::vector<std::string> copy = args;
  for (auto& a : copy) argv.push_back(a.data());
  argv.push_back(nullptr);
  posix_spawn_file_actions_t actions;
  posix_spawn_file_actions_init(&actions);
  posix_spawn_file_actions_addopen(&actions, 2, "/dev/null", O_WRONLY, 0);
  pid_t pid = 0;
  EXPECT_EQ(posix_spawn(&pid, exe.c_str(), &actions, nullptr, argv.data(), environ), 0);
  posix_spawn_file_actions_destroy(&actions);
  return pid;
}

// Report runs killed with SIGKILL at moments spread over a run, the last ones around the final
// replacement: the folder always holds one whole report, the old or the new, and the next run
// removes what the killed ones left.
TEST(OutputSafety, AKillAtAnyMomentLeavesTheOldReportOrTheNew) {
  const fs::path d = freshDir("kill");
  writeCase(d / "a.toml", "case", 0.5);
  writeCase(d / "b.toml", "case", -0.5);  // same layout, other numbers
  const std::string out = (d / "r").string();
  auto timed = [&](const fs::path& sc) {
    const auto t0 = std::chrono::steady_clock::now();
    EXPECT_EQ(spacearm("report " + sc.string() + " --jobs 2 --out " + out).status, 0);
    return std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  };
  timed(d / "b.toml");
  const auto report_b = treeOf(d / "r");
  const double T = timed(d / "a.toml");
  const auto report_a = treeOf(d / "r");
  ASSERT_NE(report_a, report_b);
  int saw_old = 0, saw_new = 0;
  bool now_a = true;
  for (double f : {0.2, 0.5, 0.7, 0.8, 0.85, 0.9, 0.93, 0.96, 0.98, 1.0, 1.02, 1.05}) {
    const pid_t pid = start(
        {"report", (d / (now_a ? "b.toml" : "a.toml")).string(), "--jobs", "2", "--out", out});
    std::this_thread::sleep_for(std::chrono::duration<double>(f * T));
    ::kill(pid, SIGKILL);
    int status = 0;
    ::waitpid(pid, &status, 0);
    const auto now = treeOf(d / "r");
    const bool is_a = now == report_a, is_b = now == report_b;
    ASSERT_TRUE(is_a || is_b) << "a mix after a kill at " << f << " of the run";
    const bool changed = is_a != now_a;
    (changed ? saw_new : saw_old)++;
    now_a = is_a;
  }
  EXPECT_GT(saw_old, 0);
  timed(d / "b.toml");
  EXPECT_TRUE(treeOf(d / "r") == report_b);
  EXPECT_EQ(stagingLeftIn(d), std::vector<std::string>{});
  std::cout << "kills that left the old report: " << saw_old << ", the new: " << saw_new << "\n";
}

// Every name a commit leaves only while it runs (staging folders, the journal, a stamp).
std::vector<std::string> bookkeepingIn(const fs::path& dir) {
  std::vector<std::string> left;
  for (const auto& e : fs::directory_iterator(dir)) {
    const std::string n = e.path().filename().string();
    if (n.find(".spacearm-") != std::string::npos && n != ".spacearm-output") left.push_back(n);
  }
  return left;
}

// What a reader sees: the tree without the hidden bookkeeping at its top.
std::map<std::string, std::string> visibleTree(const fs::path& dir) {
  auto t = treeOf(dir);
  for (auto it = t.begin(); it != t.end();)
    it = it->first.rfind(".spacearm-", 0) == 0 ? t.erase(it) : std::next(it);
  return t;
}

// A kill just before each rename of a commit, in both modes (whole folder; entry by entry,
// with a folder of the user's in the target): whole-folder commits leave the old output or the
// new; the next run, without --force, finishes what was interrupted and writes its own; the
// user's files are never touched.
TEST(OutputSafety, AKillAtEachRenameOfACommitIsRecoveredByTheNextRun) {
  const fs::path d = freshDir("kill-at-rename");
  writeCase(d / "a.toml", "case", 0.5);
  writeCase(d / "b.toml", "case", -0.5);
  const std::string preload = std::string("LD_PRELOAD=") + KILL_AT_RENAME_LIB +
                              " ASAN_OPTIONS=${ASAN_OPTIONS:-}:verify_asan_link_order=0";
  for (const bool whole : {true, false}) {
    const fs::path out = d / (whole ? "whole" : "entries");
    const std::string run_a = "run " + (d / "a.toml").string() + " --out " + out.string();
    const std::string run_b = "run " + (d / "b.toml").string() + " --out " + out.string();
    if (!whole) {
      fs::create_directories(out / "mine");
      std::ofstream(out / "mine" / "notes.md") << "mine";
    }
    ASSERT_EQ(spacearm(run_b + " --force").status, 0);
    const auto tree_b = visibleTree(out);
    ASSERT_EQ(spacearm(run_a).status, 0);
    const auto tree_a = visibleTree(out);
    int kills = 0;
    for (const char* when : {"AT", "AFTER"})
      for (int n = 1; n < 40; ++n) {
        const Result r = spacearm(
            run_b, {}, preload + " SPACEARM_KILL_" + when + "_RENAME=" + std::to_string(n));
        if (r.status == 0) break;  // no n-th rename: the commit ran to its end
        ASSERT_TRUE(r.status == -1 || r.status == 128 + SIGKILL) << r.status << r.out;
        ++kills;
        const std::string at = std::string(when) + " rename " + std::to_string(n);
        if (whole) {
          const auto now = visibleTree(out);
          EXPECT_TRUE(now == tree_a || now == tree_b) << "a mix after a kill " << at;
        } else {
          EXPECT_EQ(readFile(out / "mine" / "notes.md"), "mine") << at;
        }
        const Result next = spacearm(run_a);
        ASSERT_EQ(next.status, 0) << "after a kill " << at << ": " << next.out;
        EXPECT_TRUE(visibleTree(out) == tree_a) << "after a kill " << at;
        EXPECT_TRUE(bookkeepingIn(out).empty()) << at;
        EXPECT_TRUE(bookkeepingIn(d).empty()) << at;
      }
    EXPECT_GE(kills, whole ? 2 : 6) << (whole ? "whole" : "entries");
    std::cout << (whole ? "whole-folder" : "entry-by-entry") << " commit: killed at " << kills
              << " renames\n";
  }
}

}  // namespace
