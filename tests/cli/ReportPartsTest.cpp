// `spacearm report --only`, `--no-animation`, `--no-model-section`: the parts left out are
// absent, the pages link and show only what is there and say what is missing, and what is
// written is the full report's byte for byte.
#include <gtest/gtest.h>

#include <cstdio>
#include <filesystem>
#include <nlohmann/json.hpp>
#include <regex>
#include <set>
#include <string>

#include "cli/Spacearm.h"

namespace {

namespace fs = std::filesystem;

using spacearm::testing::freshDir;
using spacearm::testing::has;
using spacearm::testing::readFile;
using spacearm::testing::Result;
using spacearm::testing::spacearm;

const std::string kCase = std::string(SPACEARM_SOURCE_DIR) + "/tests/cli/short-case.toml";

// The full report of the short case (the report_command fixture, or made here).
fs::path fullReport() {
  const fs::path root = fs::path(SPACEARM_REPORTS_DIR) / "a";
  if (!fs::exists(root / "index.html")) {
    const Result r = spacearm("report " + kCase + " --out " + root.string() + " --jobs 2 -q");
    EXPECT_EQ(r.status, 0) << r.out;
  }
  return root;
}

// Every file under root by relative path.
std::set<std::string> filesOf(const fs::path& root) {
  std::set<std::string> out;
  for (const auto& e : fs::recursive_directory_iterator(root))
    if (e.is_regular_file()) out.insert(fs::relative(e.path(), root).string());
  return out;
}

std::size_t countWithExtension(const std::set<std::string>& files, const std::string& ext) {
  std::size_t n = 0;
  for (const auto& f : files) n += fs::path(f).extension() == ext;
  return n;
}

// Every src and href of every page names a file that exists; returns how many there are.
int checkLinks(const fs::path& root) {
  const std::regex attr(R"re((?:src|href)="([^"#]+)[^"]*")re");
  int refs = 0;
  for (const auto& e : fs::recursive_directory_iterator(root)) {
    if (e.path().extension() != ".html") continue;
    const std::string html = readFile(e.path());
    for (std::sregex_iterator it(html.begin(), html.end(), attr), end; it != end; ++it) {
      EXPECT_TRUE(fs::exists(e.path().parent_path() / std::string((*it)[1])))
          << e.path() << " -> " << (*it)[1];
      ++refs;
    }
  }
  return refs;
}

class ReportParts : public ::testing::Test {
 protected:
  void SetUp() override { dir_ = freshDir("spacearm-report-parts", "t"); }
  void TearDown() override { fs::remove_all(dir_); }
  // The report of the short case with these options into dir_/<name>.
  fs::path report(const std::string& name, const std::string& options) {
    const fs::path out = dir_ / name;
    const Result r = spacearm("report " + kCase + " --out " + out.string() + " " + options + " -q");
    EXPECT_EQ(r.status, 0) << r.out;
    EXPECT_EQ(r.out, "");
    return out;
  }
  fs::path dir_;
};

TEST_F(ReportParts, PagesAloneWithoutTheModelSection) {
  const fs::path out = report("pages", "--only pages --no-model-section");
  const std::set<std::string> files = filesOf(out);
  for (const char* ext : {".png", ".svg", ".pdf", ".webp"})
    EXPECT_EQ(countWithExtension(files, ext), 0u) << ext;
  EXPECT_FALSE(fs::exists(out / "model"));
  // The data and the pages are all there.
  for (const char* f : {"index.html", "summary.json", "short-case/index.html",
                        "short-case/scenario.toml", "short-case/fsmpid/trace.csv",
                        "short-case/fsmpid/metrics.json", "short-case/pid/trace.csv"})
    EXPECT_EQ(files.count(f), 1u) << f;
  EXPECT_GT(checkLinks(out), 5);
  const std::string index = readFile(out / "index.html");
  EXPECT_EQ(index.find("<img"), std::string::npos);
  EXPECT_NE(index.find("without its figures"), std::string::npos);
  EXPECT_NE(index.find("without the arm frames"), std::string::npos);
  EXPECT_NE(index.find("without the model section"), std::string::npos);
  EXPECT_EQ(index.find("Table 4 &mdash;"), std::string::npos);  // the model tables are gone
  EXPECT_EQ(readFile(out / "short-case/index.html").find("<img"), std::string::npos);
  // summary.json: no model evidence, hence no Section 2 claim; the runs as in the full report.
  const auto s = nlohmann::json::parse(readFile(out / "summary.json"));
  const auto full = nlohmann::json::parse(readFile(fullReport() / "summary.json"));
  EXPECT_TRUE(s["model"].is_null());
  EXPECT_EQ(s["runs"], full["runs"]);
  EXPECT_EQ(s["claims"].size() + 1, full["claims"].size());
  for (const auto& c : s["claims"])
    EXPECT_EQ(c["claim"].get<std::string>().rfind("Section 2:", 0), std::string::npos);
}

TEST_F(ReportParts, FramesAndPagesWithoutTheAnimation) {
  const fs::path out = report("frames", "--only frames,pages --no-animation");
  const std::set<std::string> files = filesOf(out);
  EXPECT_EQ(countWithExtension(files, ".webp"), 0u);
  EXPECT_EQ(countWithExtension(files, ".svg"), 0u);
  EXPECT_EQ(countWithExtension(files, ".png"), 2u);  // the still frame and the filmstrip
  for (const char* f :
       {"short-case/frames/fsmpid-frame.png", "short-case/frames/fsmpid-filmstrip.png"})
    EXPECT_TRUE(readFile(out / f) == readFile(fullReport() / f)) << f;
  EXPECT_GT(checkLinks(out), 5);
  const std::string page = readFile(out / "short-case/index.html");
  EXPECT_NE(page.find("frames/fsmpid-frame.png"), std::string::npos);
  EXPECT_EQ(page.find("animation.webp"), std::string::npos);
  EXPECT_NE(page.find("without the animation"), std::string::npos);
}

TEST_F(ReportParts, FiguresAloneAreTheFullReportsWithoutPages) {
  const fs::path out = report("figures", "--only figures");
  const std::set<std::string> files = filesOf(out);
  EXPECT_EQ(countWithExtension(files, ".html"), 0u);
  EXPECT_FALSE(fs::exists(out / "short-case/frames"));
  // Every figure file of the full report, the same bytes; nothing of the frames or pages.
  std::set<std::string> full_figures;
  for (const auto& f : filesOf(fullReport()))
    if (f.find("frames/") == std::string::npos &&
        (fs::path(f).extension() == ".png" || fs::path(f).extension() == ".svg" ||
         fs::path(f).extension() == ".pdf"))
      full_figures.insert(f);
  std::set<std::string> figures;
  for (const auto& f : files)
    if (fs::path(f).extension() == ".png" || fs::path(f).extension() == ".svg" ||
        fs::path(f).extension() == ".pdf")
      figures.insert(f);
  EXPECT_EQ(figures, full_figures);
  for (const char* f : {"short-case/fsmpid/fig12-sliding-surface.png", "model/equivalence.svg",
                        "comparison/bars-effort.png"})
    EXPECT_TRUE(readFile(out / f) == readFile(fullReport() / f)) << f;
  EXPECT_TRUE(fs::exists(out / "summary.json"));
}

// three.js is listed among what made the report, its version and licence, when the report holds
// it (js/three.min.js) and only then.
TEST_F(ReportParts, ThreeJsIsInTheProvenanceWhenTheReportHoldsIt) {
  auto threeJs = [](const fs::path& root) {
    const auto s = nlohmann::json::parse(readFile(root / "summary.json"));
    nlohmann::json found;
    for (const auto& d : s["program"]["dependencies"])
      if (d["name"] == "three.js") found = d;
    return found;
  };
  const fs::path full = fullReport();
  const nlohmann::json three = threeJs(full);
  ASSERT_FALSE(three.is_null());
  // The version dpkg gives for the package the built-in file came from.
  std::string dpkg;
  FILE* p = popen("dpkg-query -W -f='${Version}' libjs-three", "r");
  ASSERT_NE(p, nullptr);
  for (int c; (c = std::fgetc(p)) != EOF;) dpkg += static_cast<char>(c);
  ASSERT_EQ(pclose(p), 0);
  ASSERT_FALSE(dpkg.empty());
  EXPECT_EQ(three["version"], "r111 (Debian libjs-three " + dpkg + ")");
  EXPECT_NE(readFile(full / "js/three.min.js").find("REVISION=\"111\""), std::string::npos);
  EXPECT_EQ(three["licence"], "MIT (Expat)");
  EXPECT_EQ(three["licence_file"], "js/three-LICENSE.txt");
  const std::string licence = readFile(full / "js/three-LICENSE.txt");
  EXPECT_NE(licence.find("Files: *\nCopyright: \u00a9 2010-2017 three.js authors\nLicense: Expat"),
            std::string::npos);
  const std::string index = readFile(full / "index.html");
  const std::string row = "<tr><td>three.js</td><td><code>" + three["version"].get<std::string>() +
                          "</code>, MIT (Expat) licence (<a href=\"js/three-LICENSE.txt\">";
  EXPECT_NE(index.find(row), std::string::npos);

  const fs::path out = report("still", "--only pages --no-model-section --no-interactive");
  EXPECT_FALSE(fs::exists(out / "js"));
  EXPECT_TRUE(threeJs(out).is_null());
  const std::string still = readFile(out / "index.html");
  EXPECT_NE(still.find("<tr><td>Eigen</td>"), std::string::npos);
  EXPECT_EQ(still.find("three.js"), std::string::npos);
}

TEST_F(ReportParts, AnUnknownPartIsBadInput) {
  const Result r =
      spacearm("report " + kCase + " --out " + (dir_ / "x").string() + " --only figures,movies");
  EXPECT_EQ(r.status, 2);
  EXPECT_TRUE(has(r, "--only")) << r.out;
  EXPECT_FALSE(fs::exists(dir_ / "x"));
}

}  // namespace
