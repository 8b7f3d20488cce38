// The output staging driven directly: forged and stale markers, changed files, read-only
// folders, inputs as the output, one writer at a time, a full disk; what is on disk afterwards.
#include "cli/OutputStaging.h"

#include <gtest/gtest.h>
#include <sys/mount.h>
#include <sys/stat.h>
#include <sys/statvfs.h>
#include <unistd.h>

#include <atomic>
#include <chrono>
#include <filesystem>
#include <fstream>
#include <thread>

#include "cli/Spacearm.h"

namespace {

namespace fs = std::filesystem;
using spacearm::cli::OutputError;
using spacearm::cli::OutputStaging;
using spacearm::testing::readFile;
using spacearm::testing::treeOf;

fs::path freshDir(const std::string& name) {
  return spacearm::testing::freshDir("spacearm-staging", name);
}

// One output: `files` (relative path -> content) under the given top-level entries.
void writeOutput(const fs::path& target, const std::map<std::string, std::string>& files,
                 bool force = false, const std::vector<fs::path>& inputs = {}) {
  std::vector<std::string> entries;
  for (const auto& [path, bytes] : files) {
    const std::string top = path.substr(0, path.find('/'));
    if (std::find(entries.begin(), entries.end(), top) == entries.end()) entries.push_back(top);
  }
  OutputStaging s(target, entries, force, inputs);
  for (const auto& [path, bytes] : files) s.write(path, bytes);
  s.commit();
}

std::string refusal(const std::function<void()>& f) {
  try {
    f();
  } catch (const std::exception& e) {
    return e.what();
  }
  return "";
}

bool has(const std::string& text, const std::string& part) {
  return text.find(part) != std::string::npos;
}

std::vector<std::string> hiddenLeftIn(const fs::path& dir) {
  std::vector<std::string> left;
  for (const auto& e : fs::directory_iterator(dir)) {
    const std::string n = e.path().filename().string();
    if (n[0] == '.' && n != ".spacearm-output") left.push_back(n);
  }
  return left;
}

const std::map<std::string, std::string> kFirst = {
    {"index.html", "<p>one</p>"}, {"pid/trace.csv", "t,q\n0,1\n"}, {"pid/metrics.json", "{}"}};
const std::map<std::string, std::string> kSecond = {{"index.html", "<p>two</p>"},
                                                    {"ctc/trace.csv", "t,q\n0,2\n"}};

TEST(OutputStaging, TheMarkerIsAManifestOfWhatWasWritten) {
  const fs::path d = freshDir("manifest");
  writeOutput(d / "out", kFirst);
  const std::string marker = readFile(d / "out" / ".spacearm-output");
  // sha256("<p>one</p>"), by `printf '<p>one</p>' | sha256sum`.
  EXPECT_TRUE(has(marker, "spacearm output 2\n")) << marker;
  EXPECT_TRUE(has(marker,
                  "f 10 8454f8f6a627398ff88dd131300df5b0e6a4d0140c940a677abb21439c1ea2f3 "
                  "index.html\n"))
      << marker;
  EXPECT_TRUE(has(marker, "d - - pid\n")) << marker;
  EXPECT_TRUE(has(marker, " pid/trace.csv\n")) << marker;
  EXPECT_TRUE(hiddenLeftIn(d / "out").empty());
  EXPECT_TRUE(hiddenLeftIn(d).empty());
}

// A marker that lists "../src" (a folder beside the output) must not make it spacearm's.
TEST(OutputStaging, AForgedMarkerCannotReachOutsideTheFolder) {
  const fs::path d = freshDir("forged");
  fs::create_directories(d / "src");
  std::ofstream(d / "src" / "main.c") << "int main() {}\n";
  fs::create_directories(d / "baseline" / "compare");  // a folder of the user's: entry by entry
  std::ofstream(d / "baseline" / "compare" / "notes") << "mine";
  writeOutput(d / "baseline", kFirst, true);
  const auto before = treeOf(d);
  for (const std::string& forged :
       std::vector<std::string>{"d - - ../src", "d - - src/../../src", "d - - .git",
                                "f 1 " + std::string(64, 'a') + " /etc/passwd"}) {
    std::ofstream(d / "baseline" / ".spacearm-output") << "spacearm output 2\n" << forged << "\n";
    const std::string why = refusal([&] { writeOutput(d / "baseline", kSecond); });
    EXPECT_TRUE(has(why, (d / "baseline" / ".spacearm-output").string() + ":2: ")) << why;
    EXPECT_TRUE(fs::exists(d / "src" / "main.c"));
    EXPECT_EQ(readFile(d / "baseline" / "compare" / "notes"), "mine");
  }
  // With --force too.
  const std::string why = refusal([&] { writeOutput(d / "baseline", kSecond, true); });
  EXPECT_TRUE(has(why, "is not a marker spacearm wrote")) << why;
  fs::remove(d / "baseline" / ".spacearm-output");
  auto after = treeOf(d);
  auto expected = before;
  expected.erase("baseline/.spacearm-output");
  EXPECT_EQ(after, expected);
}

// Run, then the user replaces spacearm's folder "pid" by one of their own: it is theirs now.
TEST(OutputStaging, AStaleMarkerDoesNotMakeTheUsersFolderOurs) {
  const fs::path d = freshDir("stale-marker");
  writeOutput(d / "out", kFirst);
  fs::remove_all(d / "out" / "pid");
  fs::create_directories(d / "out" / "pid");
  std::ofstream(d / "out" / "pid" / "design.md") << "notes";
  writeOutput(d / "out", kSecond);  // no entry "pid": it is left alone
  EXPECT_EQ(readFile(d / "out" / "pid" / "design.md"), "notes");
  EXPECT_EQ(readFile(d / "out" / "index.html"), "<p>two</p>");
  for (bool force : {false, true}) {
    const std::string why = refusal([&] { writeOutput(d / "out", kFirst, force); });
    EXPECT_TRUE(has(why, "'pid' there was not written by spacearm")) << why;
  }
  EXPECT_EQ(readFile(d / "out" / "pid" / "design.md"), "notes");
}

TEST(OutputStaging, AFileTheUserChangedIsTheirsAndNamedInTheRefusal) {
  const fs::path d = freshDir("changed");
  writeOutput(d / "out", kFirst);
  std::ofstream(d / "out" / "pid" / "trace.csv", std::ios::app) << "my own row\n";
  const auto before = treeOf(d / "out");
  for (bool force : {false, true}) {
    const std::string why = refusal([&] { writeOutput(d / "out", kFirst, force); });
    EXPECT_TRUE(has(why,
                    "'pid' there is no longer what spacearm wrote ('pid/trace.csv' has "
                    "changed since spacearm wrote it)"))
        << why;
  }
  EXPECT_EQ(treeOf(d / "out"), before);
  // A file added to spacearm's folder makes the folder the user's too.
  writeOutput(d / "other", kFirst);
  std::ofstream(d / "other" / "pid" / "mine.txt") << "x";
  EXPECT_TRUE(has(refusal([&] { writeOutput(d / "other", kFirst); }),
                  "'pid/mine.txt' was not written by spacearm"));
  EXPECT_EQ(readFile(d / "other" / "pid" / "mine.txt"), "x");
}

// The previous output is hashed once, when the run starts; a file of it edited while the run
// works is seen (its change time moved) and kept, not removed with the old output.
TEST(OutputStaging, AFileEditedDuringTheRunIsKeptWhenTheOldOutputGoes) {
  const fs::path d = freshDir("edited-meanwhile");
  writeOutput(d / "out", kFirst);
  {
    OutputStaging s(d / "out", {"index.html", "pid"}, false);
    s.write("index.html", "new");
    s.write("pid/trace.csv", "new");
    std::ofstream(d / "out" / "pid" / "metrics.json", std::ios::app) << " edited";
    s.commit();
  }
  EXPECT_EQ(readFile(d / "out" / "index.html"), "new");
  const fs::path kept = d / (".out.spacearm-staging-" + std::to_string(::getpid()));
  EXPECT_EQ(readFile(kept / "pid" / "metrics.json"), "{} edited");
  EXPECT_FALSE(fs::exists(kept / "index.html"));  // unchanged: removed as spacearm's
}

TEST(OutputStaging, MarkersThatAreNotRegularFilesAreRefusedAtOnce) {
  const fs::path d = freshDir("marker-kinds");
  fs::create_directories(d / "a" / ".spacearm-output");
  std::ofstream(d / "a" / ".spacearm-output" / "keep") << "mine";
  fs::create_directories(d / "b");
  ASSERT_EQ(::mkfifo((d / "b" / ".spacearm-output").c_str(), 0600), 0);
  fs::create_directories(d / "c");
  fs::create_symlink("/dev/zero", d / "c" / ".spacearm-output");
  fs::create_directories(d / "v1");
  std::ofstream(d / "v1" / ".spacearm-output") << "spacearm output 1\nindex.html\n";
  std::ofstream(d / "v1" / "index.html") << "old";
  const auto before = treeOf(d);
  for (const char* t : {"a", "b", "c"})
    for (bool force : {false, true})
      EXPECT_TRUE(has(refusal([&] { writeOutput(d / t, kFirst, force); }),
                      "is not a regular file (spacearm's marker is one)"))
          << t;
  EXPECT_TRUE(has(refusal([&] { writeOutput(d / "v1", kFirst, true); }),
                  "a marker of an earlier spacearm, which recorded the names"));
  EXPECT_EQ(treeOf(d), before);
}

TEST(OutputStaging, AReadOnlyFolderIsRefusedNotSwapped) {
  const fs::path d = freshDir("read-only");
  writeOutput(d / "out", kFirst);
  const auto before = treeOf(d);
  ASSERT_EQ(std::system(("chmod -R a-w '" + (d / "out").string() + "'").c_str()), 0);
  EXPECT_TRUE(has(refusal([&] { writeOutput(d / "out", kSecond); }), "the folder is read-only"));
  ASSERT_EQ(std::system(("chmod u+w '" + (d / "out").string() + "' '" +
                         (d / "out" / "index.html").string() + "'")
                            .c_str()),
            0);
  EXPECT_TRUE(has(refusal([&] { writeOutput(d / "out", kSecond); }),
                  "'pid' there is read-only (no write permission for anyone)"));
  EXPECT_EQ(treeOf(d), before);
  EXPECT_TRUE(hiddenLeftIn(d).empty());
  ASSERT_EQ(std::system(("chmod -R u+w '" + (d / "out").string() + "'").c_str()), 0);
}

TEST(OutputStaging, AnOutputThatIsAnInputIsRefused) {
  const fs::path d = freshDir("inputs");
  writeOutput(d / "A", kFirst);
  const auto before = treeOf(d);
  EXPECT_TRUE(has(refusal([&] {
                    writeOutput(d / "A", kSecond, false, {d / "A", d / "B"});
                  }),
                  "is one of this command's inputs"));
  EXPECT_TRUE(has(refusal([&] { writeOutput(d / "A", kSecond, false, {d / "A" / "pid"}); }),
                  "in spacearm's 'pid', which this run would replace"));
  EXPECT_EQ(treeOf(d), before);
  // Beside an input (a comparison kept inside the baseline) is fine.
  writeOutput(d / "A" / "compare", kSecond, false, {d / "A"});
  EXPECT_TRUE(fs::exists(d / "A" / "compare" / "index.html"));
}

// Staging folders: removed when their stamp proves them spacearm's and their process gone, and
// only by a run whose checks pass; a folder of the user's that only looks like one is kept.
TEST(OutputStaging, OnlyStampedStagingOfDeadRunsIsRemoved) {
  const fs::path d = freshDir("stamps");
  writeOutput(d / "o", kFirst);
  const fs::path stamped = d / ".o.spacearm-staging-4194999";
  const fs::path unstamped = d / ".o.spacearm-staging-4194998";
  const fs::path forged_pid = d / ".o.spacearm-staging-4194997";  // the stamp names another pid
  for (const fs::path& p : {stamped, unstamped, forged_pid}) {
    fs::create_directories(p / "x");
    std::ofstream(p / "x" / "f") << "data";
  }
  std::ofstream(stamped / ".spacearm-staging") << "spacearm staging 1\npid 4194999 start 1\n";
  std::ofstream(forged_pid / ".spacearm-staging") << "spacearm staging 1\npid 1 start 1\n";
  fs::create_directories(d / "o" / "mine");  // entry by entry from now on
  std::ofstream(d / "o" / "index.html", std::ios::app) << "changed";
  // A refused run removes nothing, not even what is provably a killed run's.
  EXPECT_FALSE(refusal([&] { writeOutput(d / "o", kFirst); }).empty());
  EXPECT_TRUE(fs::exists(stamped / "x" / "f"));
  // A run whose checks pass removes the stamped one only.
  writeOutput(d / "o", {{"ctc/trace.csv", "t\n"}});
  EXPECT_FALSE(fs::exists(stamped));
  EXPECT_TRUE(fs::exists(unstamped / "x" / "f"));
  EXPECT_TRUE(fs::exists(forged_pid / "x" / "f"));
}

// Two writers into one fresh folder at once: the second waits for the first, and the folder
// holds one whole output at the end, never a mix.
TEST(OutputStaging, OneWriterAtATime) {
  for (int round = 0; round < 5; ++round) {
    const fs::path d = freshDir("writers-" + std::to_string(round));
    auto writer = [&](const std::string& tag) {
      OutputStaging s(d / "out", {"index.html", "a", "b"}, false);
      for (const char* f : {"a/x", "b/y", "index.html"}) {
        s.write(f, tag);
        std::this_thread::sleep_for(std::chrono::milliseconds(5 * (round + 1)));
      }
      s.commit();
    };
    std::thread one(writer, "one"), two(writer, "two");
    one.join();
    two.join();
    const std::string winner = readFile(d / "out" / "index.html");
    ASSERT_TRUE(winner == "one" || winner == "two");
    EXPECT_EQ(readFile(d / "out" / "a" / "x"), winner);
    EXPECT_EQ(readFile(d / "out" / "b" / "y"), winner);
    EXPECT_TRUE(hiddenLeftIn(d).empty());
    EXPECT_TRUE(hiddenLeftIn(d / "out").empty());
  }
}

// A small tmpfs of its own (root only): a write that does not fit, and a marker that does not.
class FullDisk : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = freshDir("full-disk");
    if (::geteuid() != 0 || ::mount("tmpfs", dir_.c_str(), "tmpfs", 0, "size=256k") != 0)
      GTEST_SKIP() << "needs root to mount a small tmpfs";
    mounted_ = true;
  }
  void TearDown() override {
    if (mounted_) ::umount(dir_.c_str());
  }
  std::uint64_t freeBytes() {
    struct statvfs v {};
    ::statvfs(dir_.c_str(), &v);
    return static_cast<std::uint64_t>(v.f_bavail) * v.f_bsize;
  }
  fs::path dir_;
  bool mounted_ = false;
};

TEST_F(FullDisk, AWriteThatDoesNotFitFailsWithTheReasonAndLeavesTheOldOutput) {
  writeOutput(dir_ / "out", kFirst);
  const auto before = treeOf(dir_);
  const std::string why = refusal([&] {
    OutputStaging s(dir_ / "out", {"index.html"}, false);
    s.write("index.html", std::string(512 * 1024, 'x'));
    s.commit();
  });
  EXPECT_EQ(why,
            "cannot write " + (dir_ / "out" / "index.html").string() + ": No space left on device");
  EXPECT_EQ(treeOf(dir_), before);
}

TEST_F(FullDisk, AMarkerThatDoesNotFitFailsTheCommitAndLeavesTheOldOutput) {
  writeOutput(dir_ / "out", kFirst);
  const auto before = treeOf(dir_);
  const std::string why = refusal([&] {
    OutputStaging s(dir_ / "out", {"index.html"}, false);
    s.write("index.html", std::string(freeBytes(), 'x'));  // fills the disk exactly
    s.commit();
  });
  EXPECT_TRUE(has(why, ".spacearm-output: No space left on device")) << why;
  EXPECT_EQ(treeOf(dir_), before);
  writeOutput(dir_ / "out", kSecond);  // the folder is not refused afterwards
  EXPECT_EQ(readFile(dir_ / "out" / "index.html"), "<p>two</p>");
}

}  // namespace
