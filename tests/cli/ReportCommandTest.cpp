// `spacearm report` end to end on a short case: files and pages, escaping, byte-identical reruns,
// and a failed input leaving the previous report.
#include <cairo.h>
#include <gtest/gtest.h>
#include <unistd.h>

#include <cstdlib>

#include <filesystem>
#include <fstream>
#include <map>
#include <nlohmann/json.hpp>
#include <regex>
#include <sstream>

#include "ChromiumRequirement.h"
#include "cli/Spacearm.h"

namespace {

namespace fs = std::filesystem;

using spacearm::testing::readFile;

int run(const std::string& args, std::string* out = nullptr, const std::string& env = "") {
  const spacearm::testing::Result r = spacearm::testing::spacearm(args, {}, env);
  if (out) *out = r.out;
  return r.status;
}

std::map<std::string, std::string> allFiles(const fs::path& root) {
  std::map<std::string, std::string> files;
  for (const auto& e : fs::recursive_directory_iterator(root))
    if (e.is_regular_file()) files[fs::relative(e.path(), root).string()] = readFile(e.path());
  return files;
}

// The reports of tests/cli/short-case.toml, made by the ctest fixture report_command_reports
// (two processes: --jobs 2 into a/, --jobs 1 into b/), or here when the test runs on its own.
class ReportCommand : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    root_ = SPACEARM_REPORTS_DIR;
    if (fs::exists(root_ / "a" / "index.html") && fs::exists(root_ / "b" / "index.html")) return;
    const std::string sc = std::string(SPACEARM_SOURCE_DIR) + "/tests/cli/short-case.toml";
    fs::remove_all(root_);
    fs::create_directories(root_);
    ASSERT_EQ(run("report " + sc + " --out " + (root_ / "a").string() + " --jobs 2", &log_), 0)
        << log_;
    ASSERT_EQ(run("report " + sc + " --out " + (root_ / "b").string() + " --jobs 1"), 0);
  }
  static fs::path root_;
  static std::string log_;
};
fs::path ReportCommand::root_;
std::string ReportCommand::log_;

void twoRunsAreByteIdentical(const fs::path& root) {
  const auto a = allFiles(root / "a"), b = allFiles(root / "b");
  ASSERT_GT(a.size(), 40u);
  ASSERT_EQ(a.size(), b.size());
  int compared = 0;
  for (const auto& [name, bytes] : a) {
    ASSERT_TRUE(b.count(name)) << name;
    EXPECT_TRUE(bytes == b.at(name)) << name << " differs between two runs";
    ++compared;
  }
  for (const char* ext : {".png", ".svg", ".pdf", ".csv", ".json", ".html", ".webp"}) {
    bool seen = false;
    for (const auto& [name, bytes] : a) seen = seen || fs::path(name).extension() == ext;
    EXPECT_TRUE(seen) << "no " << ext << " file in the report";
  }
  EXPECT_GT(compared, 40);
}

void pagesReferenceOnlyFilesThatExist(const fs::path& root) {
  const fs::path a = root / "a";
  const std::regex attr(R"re((?:src|href)="([^"]*)")re");
  int refs = 0;
  for (const auto& e : fs::recursive_directory_iterator(a)) {
    if (e.path().extension() != ".html") continue;
    const std::string html = readFile(e.path());
    EXPECT_EQ(html.find("http://"), std::string::npos) << e.path();
    EXPECT_EQ(html.find("https://"), std::string::npos) << e.path();
    // No script but the report's own: JSON data, and js/'s files (which must exist, below).
    const std::regex script(R"re(<script([^>]*)>)re");
    const std::regex allowed(
        R"re( type="application/json" (id="replay-data"|class="plot-data")| src="\.\./js/[a-z.]+")re");
    for (std::sregex_iterator it(html.begin(), html.end(), script), end; it != end; ++it)
      EXPECT_TRUE(std::regex_match((*it)[1].str(), allowed)) << e.path() << ": " << (*it)[0];
    for (std::sregex_iterator it(html.begin(), html.end(), attr), end; it != end; ++it) {
      std::string ref = (*it)[1];
      if (ref.empty() || ref[0] == '#') continue;
      ref = ref.substr(0, ref.find('#'));
      // Undo the percent-encoding of the page's relative URLs.
      std::string path;
      for (std::size_t i = 0; i < ref.size(); ++i)
        if (ref[i] == '%' && i + 2 < ref.size()) {
          path += static_cast<char>(std::stoi(ref.substr(i + 1, 2), nullptr, 16));
          i += 2;
        } else {
          path += ref[i];
        }
      EXPECT_TRUE(fs::exists(e.path().parent_path() / path)) << e.path() << " -> " << ref;
      ++refs;
    }
  }
  EXPECT_GT(refs, 30);
}

void scenarioStringsAreEscaped(const fs::path& root) {
  int pages = 0;
  for (const fs::path& page :
       {root / "a" / "index.html", root / "a" / "short-case" / "index.html"}) {
    const std::string html = readFile(page);
    EXPECT_EQ(html.find("<b>&amp;</b>"), std::string::npos) << page;
    EXPECT_EQ(html.find("<i>not</i>"), std::string::npos) << page;
    pages += html.find("&lt;b&gt;&amp;amp;&lt;/b&gt;") != std::string::npos;
  }
  EXPECT_GE(pages, 1);  // the description is shown, escaped
}

void summaryHoldsMetricsClaimsVersionsAndHashes(const fs::path& root) {
  const auto s = nlohmann::json::parse(readFile(root / "a" / "summary.json"));
  ASSERT_EQ(s["runs"].size(), 2u);
  EXPECT_EQ(s["runs"][0]["controller"], "fsmpid");
  EXPECT_TRUE(s["runs"][0]["ok"].get<bool>());
  EXPECT_TRUE(s["runs"][0]["disturbance_peak"].is_number());
  // A report of other cases audits only what it has evidence for: here the DEM equivalence.
  EXPECT_GE(s["claims"].size(), 1u);
  for (const auto& c : s["claims"]) {
    const std::string v = c["verdict"];
    EXPECT_TRUE(v == "holds" || v == "holds with caveat" || v == "does not hold") << v;
  }
  EXPECT_LT(s["model"]["equivalence_max_dq"].get<double>(), 1e-8);
  EXPECT_EQ(s["scenarios"][0]["sha256"].get<std::string>().size(), 64u);
  EXPECT_FALSE(s["program"]["dependencies"].empty());
}

void badInputLeavesThePreviousReport(const fs::path& root) {
  const fs::path bad = root / "bad.toml";
  std::ofstream(bad) << "controllers = [\"fsmpid\"]\nduration = -1\n";
  const auto before = allFiles(root / "a");
  std::string out;
  EXPECT_EQ(run("report " + bad.string() + " --out " + (root / "a").string(), &out), 2);
  EXPECT_NE(out.find(bad.string() + ":2:12: duration: must be in (0, 100000] s (got -1)"),
            std::string::npos)
      << out;
  EXPECT_TRUE(allFiles(root / "a") == before);
}

// The real index as a browser shows it (Debian's headless Chromium): the masthead is drawn and
// the figures load from their relative paths (the fuzzy heat maps' yellow, which nothing else on
// the page has).
void indexInAHeadlessBrowser(const fs::path& root) {
  const char* chromium = "/usr/bin/chromium";
  if (!fs::exists(chromium)) {
    SPACEARM_WITHOUT_CHROMIUM(std::string(chromium) +
                              " is absent (Debian package chromium): no screenshot");
  }
  const fs::path png = root / "index-shot.png";
  const std::string cmd = std::string("timeout 180 ") + chromium +
                          " --headless --no-sandbox --disable-gpu --disable-quic --no-first-run"
                          " --disable-background-networking --disable-component-update"
                          " --disable-sync --hide-scrollbars --user-data-dir='" +
                          (root / "chromium-profile").string() +
                          "' --window-size=1280,4000 --screenshot='" + png.string() + "' 'file://" +
                          (root / "a" / "index.html").string() + "' >/dev/null 2>&1";
  ASSERT_EQ(std::system(cmd.c_str()), 0) << cmd;
  cairo_surface_t* shot = cairo_image_surface_create_from_png(png.c_str());
  ASSERT_EQ(cairo_surface_status(shot), CAIRO_STATUS_SUCCESS) << png;
  const int w = cairo_image_surface_get_width(shot), h = cairo_image_surface_get_height(shot);
  EXPECT_EQ(w, 1280);
  EXPECT_EQ(h, 4000);
  const int stride = cairo_image_surface_get_stride(shot);
  const unsigned char* data = cairo_image_surface_get_data(shot);
  auto pixel = [&](int x, int y) {
    return *reinterpret_cast<const std::uint32_t*>(data + static_cast<std::size_t>(y) * stride +
                                                   4 * static_cast<std::size_t>(x));
  };
  long dark_masthead = 0, coloured = 0;
  for (int x = 0; x < w; ++x)
    for (int y = 0; y < 60; ++y) {
      const std::uint32_t p = pixel(x, y);
      dark_masthead += ((p >> 16 & 0xff) + (p >> 8 & 0xff) + (p & 0xff)) < 300;
    }
  for (int y = 0; y < h; y += 2)
    for (int x = 0; x < w; x += 2) {
      const std::uint32_t p = pixel(x, y);
      const int r = p >> 16 & 0xff, g = p >> 8 & 0xff, b = p & 0xff;
      coloured += r > 200 && g > 180 && b < 90;  // viridis yellow: only the fuzzy heat maps
    }
  cairo_surface_destroy(shot);
  EXPECT_GT(dark_masthead, w * 60 * 8 / 10) << "no masthead in " << png;
  EXPECT_GT(coloured, 1000) << "no figures on the page in " << png;
}

// FreeType reads FREETYPE_PROPERTIES when a library is made with FT_Init_FreeType; these would
// change the hinting of the frame captions. The report's fonts never see them: the same bytes.
void fontsIgnoreTheFreetypeEnvironment(const fs::path& root) {
  const std::string sc = std::string(SPACEARM_SOURCE_DIR) + "/tests/cli/short-case.toml";
  const fs::path env = root / "freetype-env";
  fs::remove_all(env);
  std::string out;
  ASSERT_EQ(run("report " + sc + " --out " + env.string() + " --jobs 2", &out,
                "FREETYPE_PROPERTIES='truetype:interpreter-version=35 autofitter:warping=1 "
                "autofitter:no-stem-darkening=0'"),
            0)
      << out;
  EXPECT_TRUE(allFiles(env) == allFiles(root / "a"));
}

// The two report runs are made once for the suite (each takes a few seconds); each part is a
// test of its own, so that a missing browser skips the screenshot alone.
TEST_F(ReportCommand, TwoRunsAreByteIdentical) {
  twoRunsAreByteIdentical(root_);
}
TEST_F(ReportCommand, PagesReferenceOnlyFilesThatExist) {
  pagesReferenceOnlyFilesThatExist(root_);
}
TEST_F(ReportCommand, ScenarioStringsAreEscaped) {
  scenarioStringsAreEscaped(root_);
}
TEST_F(ReportCommand, SummaryHoldsMetricsClaimsVersionsAndHashes) {
  summaryHoldsMetricsClaimsVersionsAndHashes(root_);
}
TEST_F(ReportCommand, IndexInAHeadlessBrowser) {
  indexInAHeadlessBrowser(root_);
}
TEST_F(ReportCommand, BadInputLeavesThePreviousReport) {
  badInputLeavesThePreviousReport(root_);
}
TEST_F(ReportCommand, FontsIgnoreTheFreetypeEnvironment) {
  fontsIgnoreTheFreetypeEnvironment(root_);
}

}  // namespace
