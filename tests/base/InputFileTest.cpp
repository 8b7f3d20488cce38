// Input files: regular files read whole; pipes, devices, folders, loops and oversized files
// refused at once with the file named.
#include "base/InputFile.h"

#include <gtest/gtest.h>
#include <sys/stat.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>

namespace {

namespace fs = std::filesystem;
using spacearm::base::checkInputFile;
using spacearm::base::InputFileError;
using spacearm::base::readInputFile;

fs::path fresh(const std::string& name) {
  const fs::path d =
      fs::temp_directory_path() / ("spacearm-input-" + name + "-" + std::to_string(::getpid()));
  fs::remove_all(d);
  fs::create_directories(d);
  return d;
}

std::string refusal(const fs::path& p, std::size_t cap = 1024) {
  try {
    readInputFile(p, cap);
  } catch (const InputFileError& e) {
    return e.what();
  }
  return "";
}

TEST(InputFile, ReadsARegularFileWholeAndThroughASymbolicLink) {
  const fs::path d = fresh("regular");
  std::string bytes(5000, 'x');
  bytes[17] = '\0';
  std::ofstream(d / "f", std::ios::binary) << bytes;
  fs::create_symlink(d / "f", d / "link");
  EXPECT_EQ(readInputFile(d / "f", 5000), bytes);
  EXPECT_EQ(readInputFile(d / "link", 5000), bytes);
  EXPECT_EQ(checkInputFile(d / "f", 5000), 5000u);
}

TEST(InputFile, RefusesWhatIsNotARegularFileWithoutBlocking) {
  const fs::path d = fresh("special");
  ASSERT_EQ(::mkfifo((d / "fifo").c_str(), 0600), 0);
  fs::create_symlink("/dev/zero", d / "zero");
  fs::create_symlink(d / "loop-a", d / "loop-b");
  fs::create_symlink(d / "loop-b", d / "loop-a");
  EXPECT_EQ(refusal(d / "fifo"),
            (d / "fifo").string() + ": is a pipe (FIFO), not a regular file; refusing to read it");
  EXPECT_EQ(refusal(d / "zero"), (d / "zero").string() +
                                     ": is a character device, not a regular file; refusing to "
                                     "read it");
  EXPECT_EQ(refusal(d), d.string() + ": is a folder, not a regular file; refusing to read it");
  EXPECT_EQ(refusal(d / "loop-a"),
            (d / "loop-a").string() + ": cannot open: Too many levels of symbolic links");
  EXPECT_EQ(refusal(d / "none"),
            (d / "none").string() + ": cannot open: No such file or directory");
}

TEST(InputFile, RefusesAFileOverTheCapBeforeReadingIt) {
  const fs::path d = fresh("cap");
  std::ofstream(d / "big", std::ios::binary) << std::string(1025, 'y');
  std::ofstream(d / "fits", std::ios::binary) << std::string(1024, 'y');
  EXPECT_EQ(refusal(d / "big"), (d / "big").string() +
                                    ": is 1025 bytes, over the limit of 1024 bytes for this kind "
                                    "of file");
  EXPECT_EQ(readInputFile(d / "fits", 1024).size(), 1024u);
  // A sparse file of 1 TiB: refused from its size, not read.
  { std::ofstream(d / "sparse") << ""; }
  fs::resize_file(d / "sparse", std::uintmax_t{1} << 40);
  EXPECT_NE(
      refusal(d / "sparse", spacearm::base::kDefaultInputCap).find("over the limit of 64 MiB"),
      std::string::npos);
}

}  // namespace
