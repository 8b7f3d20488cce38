// A figure's text does not change when fontconfig (or FreeType's environment) does.
#include <gtest/gtest.h>
#include <spawn.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cstring>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

#include "SampleFigures.h"
#include "graphics/plot/Output.h"

extern char** environ;

namespace spacearm::graphics::plot {
namespace {

namespace fs = std::filesystem;

std::string slurp(const fs::path& p) {
  std::ifstream f(p, std::ios::binary);
  std::stringstream ss;
  ss << f.rdbuf();
  return ss.str();
}

// Runs the child program with the current environment less FONTCONFIG_* / FREETYPE_* / FC_*
// variables, plus `extra`; returns its exit status.
int runChild(const fs::path& out, const std::vector<std::string>& extra) {
  std::vector<std::string> env;
  for (char** e = environ; *e; ++e) {
    const std::string v = *e;
    if (v.rfind("FONTCONFIG_", 0) == 0 || v.rfind("FREETYPE_", 0) == 0 || v.rfind("FC_", 0) == 0)
      continue;
    env.push_back(v);
  }
  env.insert(env.end(), extra.begin(), extra.end());
  std::vector<char*> envp;
  for (auto& v : env) envp.push_back(v.data());
  envp.push_back(nullptr);
  std::string exe = PLOT_FONTCONFIG_CHILD, arg = out.string();
  char* argv[] = {exe.data(), arg.data(), nullptr};
  pid_t pid = 0;
  if (posix_spawn(&pid, exe.c_str(), nullptr, nullptr, argv, envp.data()) != 0) return -1;
  int status = 0;
  if (waitpid(pid, &status, 0) != pid) return -1;
  return WIFEXITED(status) ? WEXITSTATUS(status) : -1;
}

class FontconfigIndependence : public ::testing::Test {
 protected:
  void SetUp() override {
    root = fs::temp_directory_path() / ("spacearm_plot_fc_" + std::to_string(::getpid()));
    fs::remove_all(root);
    fs::create_directories(root / "default");
    fs::create_directories(root / "altered");
    fs::create_directories(root / "cache");
    // Every family becomes DejaVu Serif (or what the dirs give), with no antialiasing, full
    // hinting and emboldening: any text that fontconfig picks or configures shows it.
    std::ofstream(root / "fonts.conf")
        << "<?xml version=\"1.0\"?>\n<!DOCTYPE fontconfig SYSTEM \"fonts.dtd\">\n<fontconfig>\n"
        << "  <dir>/usr/share/fonts</dir>\n  <cachedir>" << (root / "cache").string()
        << "</cachedir>\n"
        << "  <match target=\"pattern\"><edit name=\"family\" mode=\"assign\" binding=\"strong\">"
        << "<string>DejaVu Serif</string></edit></match>\n"
        << "  <match target=\"font\">\n"
        << "    <edit name=\"antialias\" mode=\"assign\"><bool>false</bool></edit>\n"
        << "    <edit name=\"hinting\" mode=\"assign\"><bool>true</bool></edit>\n"
        << "    <edit name=\"hintstyle\" mode=\"assign\"><const>hintfull</const></edit>\n"
        << "    <edit name=\"embolden\" mode=\"assign\"><bool>true</bool></edit>\n"
        << "  </match>\n</fontconfig>\n";
  }
  void TearDown() override { fs::remove_all(root); }
  fs::path root;
};

TEST_F(FontconfigIndependence, FigureTextIgnoresFontconfigAndFreetypeEnvironment) {
  ASSERT_EQ(runChild(root / "default", {}), 0);
  ASSERT_EQ(runChild(root / "altered", {"FONTCONFIG_FILE=" + (root / "fonts.conf").string(),
                                        "FREETYPE_PROPERTIES=truetype:interpreter-version=35 "
                                        "cff:no-stem-darkening=0 autofitter:no-stem-darkening=0"}),
            0);
  const std::string toy_default = slurp(root / "default" / "toy.png");
  const std::string toy_altered = slurp(root / "altered" / "toy.png");
  ASSERT_FALSE(toy_default.empty());
  ASSERT_FALSE(toy_altered.empty());
  // The control: text chosen through fontconfig does change, so the altered configuration
  // was in force in the child (else this test could not tell anything).
  ASSERT_NE(toy_default, toy_altered) << "the altered fontconfig had no effect on the control";

  const std::string fig_default = slurp(root / "default" / "figure.png");
  const std::string fig_altered = slurp(root / "altered" / "figure.png");
  ASSERT_GT(fig_default.size(), 1000u);
  EXPECT_TRUE(fig_default == fig_altered) << "the figure's text went through fontconfig";
  // And a separate process renders the same bytes as this one.
  Fonts fonts;
  EXPECT_TRUE(fig_default == renderPng(samples::trajectory(), fonts));
}

}  // namespace
}  // namespace spacearm::graphics::plot
