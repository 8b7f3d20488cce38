// --quiet on every command that prints more than its result: no progress, info or warning line,
// while errors are still printed (and a command's own output, such as show's TOML, stays).
#include <gtest/gtest.h>

#include <array>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <string>

#include "cli/Spacearm.h"

namespace {

namespace fs = std::filesystem;

using spacearm::testing::freshDir;

struct Streams {
  int status;
  std::string out, err;
};

// Runs spacearm with stdout and stderr kept apart (stderr through a file).
Streams run(const std::string& args, const fs::path& cwd) {
  const fs::path err = cwd / ".stderr";
  const std::string cmd =
      "cd '" + cwd.string() + "' && " + SPACEARM_EXE + " " + args + " 2>'" + err.string() + "'";
  FILE* p = popen(cmd.c_str(), "r");
  std::string out;
  std::array<char, 4096> buf;
  std::size_t n;
  while ((n = fread(buf.data(), 1, buf.size(), p)) > 0) out.append(buf.data(), n);
  const int status = pclose(p);
  std::ifstream in(err);
  std::string e((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  fs::remove(err);
  return {WIFEXITED(status) ? WEXITSTATUS(status) : -1, out, e};
}

class Quiet : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = freshDir("spacearm-quiet", "t");
    // A short closed-loop case whose [control.ctc] no listed law reads: a warning on loading.
    std::ofstream(dir_ / "w.toml") << "name = \"w\"\nduration = 0.4\ncontrollers = [\"pid\"]\n"
                                      "[[reference]]\njoint = 2\nkind = \"step\"\nvalue = 0.2\n"
                                      "[control.ctc]\nomega = 3\n";
  }
  void TearDown() override { fs::remove_all(dir_); }
  fs::path dir_;
};

TEST_F(Quiet, WithoutItTheCommandsSayWhatTheyDo) {
  // The baseline the quiet runs are measured against: each of these prints something.
  EXPECT_NE(run("run w.toml --out r", dir_).out, "");
  EXPECT_NE(run("run w.toml --out r", dir_).err.find("warning"), std::string::npos);
  EXPECT_NE(run("figure w.toml fig10-error", dir_).err, "");
  EXPECT_NE(run("frame w.toml --time 0.2", dir_).err, "");
  EXPECT_NE(run("show w.toml", dir_).err.find("warning"), std::string::npos);
}

TEST_F(Quiet, NothingButTheResult) {
  for (const std::string args :
       {"run w.toml --out r --quiet", "figure w.toml fig10-error -q", "frame w.toml --time 0.2 -q",
        "report w.toml --out rep --jobs 2 --quiet", "dem w.toml -q",
        "fuzzy w.toml -q --step 0.6"}) {
    const Streams s = run(args, dir_);
    EXPECT_EQ(s.status, 0) << args << ": " << s.err;
    EXPECT_EQ(s.err, "") << args;
    // These print nothing at all; dem and fuzzy keep their tables.
    const bool silent = args.rfind("dem", 0) != 0 && args.rfind("fuzzy", 0) != 0;
    if (silent) {
      EXPECT_EQ(s.out, "") << args;
    }
  }
  // The files were written all the same.
  EXPECT_TRUE(fs::exists(dir_ / "r/pid/trace.csv"));
  EXPECT_TRUE(fs::exists(dir_ / "fig10-error.png"));
  EXPECT_TRUE(fs::exists(dir_ / "rep/index.html"));
  // show and dem keep their output (the TOML, the tables), without the warning.
  const Streams show = run("show w.toml --quiet", dir_);
  EXPECT_EQ(show.err, "");
  EXPECT_NE(show.out.find("name = \"w\""), std::string::npos);
  EXPECT_NE(run("dem w.toml -q", dir_).out.find("Table 5"), std::string::npos);
  // list's output is its result: the same with --quiet.
  const Streams list = run("list --quiet", dir_);
  EXPECT_EQ(list.status, 0);
  EXPECT_EQ(list.out, run("list", dir_).out);
  EXPECT_EQ(list.err, "");
}

TEST_F(Quiet, ErrorsAreStillPrinted) {
  Streams s = run("figure w.toml no-such-figure --quiet", dir_);
  EXPECT_EQ(s.status, 2);
  EXPECT_NE(s.err.find("no figure 'no-such-figure'"), std::string::npos) << s.err;
  s = run("run missing.toml --quiet", dir_);
  EXPECT_EQ(s.status, 2);
  EXPECT_NE(s.err.find("missing.toml"), std::string::npos) << s.err;
  s = run("run w.toml --out r2 --max-wall 0.001 --quiet", dir_);
  EXPECT_EQ(s.status, 1);
  EXPECT_NE(s.err.find("FAILED"), std::string::npos) << s.err;
  EXPECT_EQ(s.out, "");
}

}  // namespace
