// The atomic writer: the bytes land whole, and a failed write leaves no temporary and no change.
#include "base/AtomicFile.h"

#include <gtest/gtest.h>
#include <sys/resource.h>

#include <algorithm>
#include <csignal>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <stdexcept>
#include <string>
#include <vector>

#include "TempDir.h"

namespace spacearm::base {
namespace {

namespace fs = std::filesystem;
using test_support::TempDir;

std::string slurp(const fs::path& p) {
  std::ifstream f(p, std::ios::binary);
  return std::string(std::istreambuf_iterator<char>(f), std::istreambuf_iterator<char>());
}

std::vector<std::string> entries(const fs::path& dir) {
  std::vector<std::string> out;
  for (const auto& e : fs::directory_iterator(dir)) out.push_back(e.path().filename().string());
  std::sort(out.begin(), out.end());
  return out;
}

TEST(AtomicFile, WritesTheBytesAndReplacesAnEarlierFile) {
  TempDir dir("spacearm-atomic");
  const fs::path p = dir.path() / "metrics.json";
  const std::string first("first\0with a zero", 17);
  writeFileAtomic(p, first);
  EXPECT_EQ(slurp(p), first);
  writeFileAtomic(p, "second");
  EXPECT_EQ(slurp(p), "second");
  writeFileAtomic(p, "");
  EXPECT_EQ(fs::file_size(p), 0u);
  EXPECT_EQ(entries(dir.path()), std::vector<std::string>{"metrics.json"});
}

TEST(AtomicFile, AParentThatIsAFileFailsAndCreatesNothing) {
  TempDir dir("spacearm-atomic");
  const fs::path parent = dir.path() / "plain";
  { std::ofstream(parent) << "a file, not a folder"; }
  EXPECT_THROW(writeFileAtomic(parent / "trace.csv", "t\n0\n"), std::runtime_error);
  EXPECT_EQ(slurp(parent), "a file, not a folder");
  EXPECT_EQ(entries(dir.path()), std::vector<std::string>{"plain"});
}

TEST(AtomicFile, AFailedRenameRemovesTheTemporary) {
  // The temporary is written, then cannot replace a folder holding a file.
  TempDir dir("spacearm-atomic");
  const fs::path target = dir.path() / "index.html";
  fs::create_directory(target);
  { std::ofstream(target / "keep") << "kept"; }
  EXPECT_THROW(writeFileAtomic(target, "<html>"), std::runtime_error);
  EXPECT_EQ(entries(dir.path()), std::vector<std::string>{"index.html"});
  EXPECT_EQ(slurp(target / "keep"), "kept");
}

// A file size limit makes the write itself fail part way (EFBIG), as a full disk would.
class FileSizeLimit {
 public:
  explicit FileSizeLimit(rlim_t bytes) {
    old_handler_ = std::signal(SIGXFSZ, SIG_IGN);
    getrlimit(RLIMIT_FSIZE, &old_);
    rlimit lowered = old_;
    lowered.rlim_cur = bytes;
    if (setrlimit(RLIMIT_FSIZE, &lowered) != 0) throw std::runtime_error("setrlimit");
  }
  ~FileSizeLimit() {
    setrlimit(RLIMIT_FSIZE, &old_);
    std::signal(SIGXFSZ, old_handler_);
  }

 private:
  rlimit old_{};
  void (*old_handler_)(int) = nullptr;
};

TEST(AtomicFile, AFailedWriteLeavesTheOldFileAndNoTemporary) {
  TempDir dir("spacearm-atomic");
  const fs::path p = dir.path() / "summary.json";
  writeFileAtomic(p, "{\"old\": true}\n");
  const std::string big(1 << 20, 'x');
  {
    FileSizeLimit limit(4096);
    std::string message;
    try {
      writeFileAtomic(p, big);
    } catch (const std::runtime_error& e) {
      message = e.what();
    }
    // The file it stands for, and the OS's reason.
    EXPECT_EQ(message, "cannot write " + p.string() + ": File too large");
  }
  EXPECT_EQ(slurp(p), "{\"old\": true}\n");
  EXPECT_EQ(entries(dir.path()), std::vector<std::string>{"summary.json"});
}

}  // namespace
}  // namespace spacearm::base
