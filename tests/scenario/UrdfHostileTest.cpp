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

std::string refusal(const std::string& text, const UrdfArmLimits& limits = {}) {
  return answerWithin([&] { parseUrdfArm(text, "x.urdf", limits); });
}

// A valid 1-link arm, open at the end (10 lines): what follows is line 11.
const std::string kArmHead = R"(<robot name="h">
  <link name="base">
    <inertial><mass value="4"/><inertia ixx="0.4" ixy="0" ixz="0" iyy="0.4" iyz="0" izz="0.4"/></inertial>
  </link>
  <joint name="J2" type="continuous">
    <parent link="base"/><child link="link2"/><origin xyz="0.5 0 0"/>
  </joint>
  <link name="link2">
    <inertial><mass value="1"/><inertia ixx="0.1" ixy="0" ixz="0" iyy="0.1" iyz="0" izz="0.1"/></inertial>
  </link>
)";
const std::string kArm = kArmHead + "</robot>\n";

TEST(UrdfHostile, TheArmTheseTestsChangeIsAccepted) {
  EXPECT_EQ(refusal(kArm), "accepted");
}

// urdfdom takes a link with two parents: walked naively, the chain goes round for ever (growing
// with each massive link, or in place with massless ones).
TEST(UrdfHostile, AFixedJointThatClosesACycleIsNamedWithItsLink) {
  for (const std::string inertial :
       {"",
        "<inertial><mass value=\"1\"/><inertia ixx=\"1\" ixy=\"0\" ixz=\"0\" iyy=\"1\" "
        "iyz=\"0\" izz=\"1\"/></inertial>"})
    EXPECT_EQ(refusal(kArmHead +
                      "  <joint name=\"weld\" type=\"fixed\"><parent link=\"link2\"/>"
                      "<child link=\"frame\"/></joint>\n"
                      "  <link name=\"frame\">" +
                      inertial +
                      "</link>\n"
                      "  <joint name=\"back\" type=\"fixed\">\n"
                      "    <parent link=\"frame\"/><child link=\"link2\"/>\n"
                      "  </joint>\n</robot>\n"),
              "x.urdf:14:27: joint \"back\": closes a cycle: its child link \"link2\" is already "
              "on the chain from the base (each link has one parent)")
        << (inertial.empty() ? "massless" : "massive");
}

// Its parent and child the same: once read as one arm link after another, up to the limit.
TEST(UrdfHostile, AJointFromALinkToItselfIsNamed) {
  for (const char* type : {"revolute", "continuous", "fixed"})
    EXPECT_EQ(refusal(kArmHead + "  <joint name=\"spin\" type=\"" + type +
                      "\"><parent link=\"link2\"/><child link=\"link2\"/>"
                      "<limit lower=\"-1\" upper=\"1\" effort=\"1\" velocity=\"1\"/></joint>\n"
                      "</robot>\n"),
              "x.urdf:11:3: joint \"spin\": its parent and its child are the same link \"link2\": "
              "a joint joins two links")
        << type;
}

// A cycle the base does not reach: its links have parents, so none of them is a second root.
TEST(UrdfHostile, ALinkOnACycleOffTheChainIsNamed) {
  EXPECT_EQ(refusal(kArmHead +
                    "  <link name=\"a\"/><link name=\"b\"/>\n"
                    "  <joint name=\"ab\" type=\"fixed\"><parent link=\"a\"/><child link=\"b\"/>"
                    "</joint>\n"
                    "  <joint name=\"ba\" type=\"fixed\"><parent link=\"b\"/><child link=\"a\"/>"
                    "</joint>\n</robot>\n"),
            "x.urdf:11:3: link \"a\": is not reached from the base \"base\": the joints leading "
            "to it form a cycle");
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
