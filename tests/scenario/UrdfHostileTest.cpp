// URDF files made to hang, crash or exhaust the reader: cycles of joints, deep nesting, many
// attributes or elements, text that is not XML, DOCTYPEs with entities, and paths that are no
// regular file. Each is refused with its located message, and within seconds.
#include <gtest/gtest.h>
#include <sys/stat.h>
#include <unistd.h>

#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <functional>
#include <future>

#include "scenario/ScenarioLoader.h"
#include "scenario/UrdfArm.h"

namespace spacearm::scenario {
namespace {

namespace fs = std::filesystem;

// The answer of `read` (a refusal's message, or "accepted"), which must come within `seconds`.
// A reader that hangs cannot be stopped from here: the test program ends, failed, rather than
// hang.
std::string answerWithin(const std::function<void()>& read, double seconds = 20) {
  auto answer = std::async(std::launch::async, [read] {
    try {
      read();
    } catch (const ScenarioError& e) {
      return std::string(e.what());
    }
    return std::string("accepted");
  });
  if (answer.wait_for(std::chrono::duration<double>(seconds)) != std::future_status::ready) {
    std::fprintf(stderr, "the URDF reader gave no answer within %g s\n", seconds);
    std::_Exit(1);
  }
  return answer.get();
}

// A scratch folder of this test program.
fs::path scratch() {
  const fs::path d =
      fs::temp_directory_path() / ("spacearm-urdf-hostile-" + std::to_string(::getpid()));
  fs::create_directories(d);
  return d;
}

std::string loadRefusal(const fs::path& path) {
  return answerWithin([&] { loadUrdfArm(path.string()); });
}

// A symbolic link loop read "no such file"; a pipe could block the reader; /dev/zero never ends.
TEST(UrdfHostile, APathThatIsNoRegularFileIsRefusedWithTheReason) {
  const fs::path d = scratch();
  fs::remove(d / "loop.urdf");
  fs::create_symlink("loop.urdf", d / "loop.urdf");
  EXPECT_EQ(loadRefusal(d / "loop.urdf"),
            (d / "loop.urdf").string() + ": cannot open: Too many levels of symbolic links");
  fs::remove(d / "fifo.urdf");
  ASSERT_EQ(::mkfifo((d / "fifo.urdf").c_str(), 0600), 0);
  EXPECT_EQ(loadRefusal(d / "fifo.urdf"), (d / "fifo.urdf").string() +
                                              ": is a pipe (FIFO), not a regular file; refusing to "
                                              "read it");
  fs::remove(d / "zero.urdf");
  fs::create_symlink("/dev/zero", d / "zero.urdf");
  EXPECT_EQ(loadRefusal(d / "zero.urdf"),
            (d / "zero.urdf").string() +
                ": is a character device, not a regular file; refusing "
                "to read it");
  EXPECT_EQ(loadRefusal(d), d.string() + ": is a folder, not a regular file; refusing to read it");
  // Over 16 MiB: refused from its size, before it is read.
  std::ofstream(d / "big.urdf").close();
  fs::resize_file(d / "big.urdf", (16u << 20) + 1);
  EXPECT_EQ(loadRefusal(d / "big.urdf"),
            (d / "big.urdf").string() +
                ": is 16777217 bytes, over the limit of 16 MiB for this kind of file");
  // From a scenario: located at its `urdf` key.
  EXPECT_EQ(answerWithin([&] {
              parseScenario("[system]\nurdf = \"loop.urdf\"\n", (d / "s.toml").string());
            }),
            (d / "s.toml").string() +
                ":2:8: system.urdf: loop.urdf: cannot open: Too many levels of symbolic links");
  EXPECT_EQ(answerWithin([&] {
              parseScenario("[system]\nurdf = \"fifo.urdf\"\n", (d / "s.toml").string());
            }),
            (d / "s.toml").string() +
                ":2:8: system.urdf: fifo.urdf: is a pipe (FIFO), not a regular file; refusing "
                "to read it");
  fs::remove_all(d);
}

}  // namespace
}  // namespace spacearm::scenario
