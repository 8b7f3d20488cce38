// The corpus of bad scenario files (tests/scenario/bad/): each is refused with the located
// message its first line expects, "# expect: LINE:COLUMN: KEY: message". The URDF corpus
// (tests/scenario/bad-urdf/) holds scenarios whose URDF file beside them is wrong, each
// expecting "# expect: NAME.urdf:LINE:COLUMN: KEY: message", located in the URDF file.
#include <gtest/gtest.h>

#include <algorithm>
#include <filesystem>
#include <fstream>

#include "scenario/ScenarioLoader.h"

namespace spacearm::scenario {
namespace {

namespace fs = std::filesystem;

std::vector<fs::path> corpus(const char* folder = "bad") {
  std::vector<fs::path> files;
  for (const auto& e :
       fs::directory_iterator(fs::path(SPACEARM_SOURCE_DIR) / "tests/scenario" / folder))
    if (e.path().extension() == ".toml") files.push_back(e.path());
  std::sort(files.begin(), files.end());
  return files;
}

std::string expected(const fs::path& file) {
  std::ifstream in(file);
  std::string line;
  std::getline(in, line);
  const std::string tag = "# expect: ";
  return line.rfind(tag, 0) == 0 ? line.substr(tag.size()) : std::string();
}

TEST(BadScenarioCorpus, HoldsAFileForEveryKindOfMistake) {
  EXPECT_GE(corpus().size(), 50u);
}

TEST(BadScenarioCorpus, EachFileIsRefusedWithItsLocatedMessage) {
  for (const fs::path& f : corpus()) {
    const std::string expect = expected(f);
    ASSERT_FALSE(expect.empty()) << f << ": no `# expect:` line";
    try {
      loadScenarioFile(f.string());
      ADD_FAILURE() << f << ": accepted";
    } catch (const ScenarioError& e) {
      EXPECT_EQ(std::string(e.what()), f.string() + ":" + expect);
      EXPECT_GT(e.line(), 0) << f;
    }
  }
}

TEST(BadUrdfCorpus, EachFileIsRefusedWithItsMessageLocatedInTheUrdf) {
  const std::vector<fs::path> files = corpus("bad-urdf");
  EXPECT_GE(files.size(), 22u);
  for (const fs::path& f : files) {
    const std::string expect = expected(f);
    ASSERT_FALSE(expect.empty()) << f << ": no `# expect:` line";
    try {
      loadScenarioFile(f.string());
      ADD_FAILURE() << f << ": accepted";
    } catch (const ScenarioError& e) {
      EXPECT_EQ(std::string(e.what()), (f.parent_path() / expect).string());
      EXPECT_EQ(e.file(), (f.parent_path() / expect.substr(0, expect.find(':'))).string());
      EXPECT_GT(e.line(), 0) << f;
    }
  }
}

TEST(ScenarioFile, MissingFileAndFolderAreNamed) {
  try {
    loadScenarioFile("/nonexistent/x.toml");
    FAIL();
  } catch (const ScenarioError& e) {
    EXPECT_EQ(std::string(e.what()), "/nonexistent/x.toml: no such file");
  }
  try {
    loadScenarioFile(SPACEARM_SOURCE_DIR);
    FAIL();
  } catch (const ScenarioError& e) {
    EXPECT_NE(std::string(e.what()).find("is a directory"), std::string::npos) << e.what();
  }
}

// Valid numbers at the edges of their ranges are taken as they are.
TEST(ScenarioFile, NumbersAtTheEdgesOfTheirRanges) {
  const Scenario sc = parseScenario(R"(
duration = 100000
output_interval = 0.1
[integrator]
accuracy = 0.01
max_steps = 100000000
[initial]
base_attitude = [1.0000005, 0, 0, 0]
[[torque]]
joint = 2
constant = 1000000
)",
                                    "edges.toml");
  EXPECT_EQ(sc.run.duration, 1e5);
  EXPECT_EQ(sc.run.integrator.accuracy, 0.01);
  EXPECT_EQ(sc.run.integrator.max_steps, 100000000);
  EXPECT_EQ(sc.initial.base_attitude.w(), 1.0);  // normalised: within 1e-6 of unit
  EXPECT_EQ(sc.torques[0].constant, 1e6);        // an integer, exactly
  EXPECT_EQ(sc.name, "edges");
}

TEST(ScenarioFile, AStemThatIsNoCaseNameIsMadeOne) {
  EXPECT_EQ(parseScenario("", "dir/my case.toml").name, "my-case");
  EXPECT_EQ(parseScenario("", "dir/.hidden.toml").name, "case-.hidden");
  EXPECT_EQ(parseScenario("", "dir/model.toml").name, "case-model");
}

TEST(ScenarioFile, TablesNoListedControllerReadsAreWarnings) {
  const Scenario sc =
      parseScenario("controllers = [\"pid\"]\n[control.ctc]\nomega = 3.0\n", "w.toml");
  ASSERT_EQ(sc.warnings.size(), 1u);
  EXPECT_EQ(sc.warnings[0],
            "w.toml:2:1: control.ctc: has no effect: only ctc (also as gjm-rmrc's joint_law) read "
            "it, and none is listed");
  EXPECT_TRUE(parseScenario("controllers = [\"ctc\"]\n[control.ctc]\nomega = 3.0\n", "w.toml")
                  .warnings.empty());
}

}  // namespace
}  // namespace spacearm::scenario
