// The report's figures as a reader sees them: headless Chromium (Debian's `chromium`) lays out
// a report made by the program (tests/cli/short-case.toml) and a sweep's page
// (tests/cli/sweep-case.toml) at 1400 and 800 CSS px, and a script
// put into a copy of each page measures every image and table. Each image must be shown at its
// natural size over its density (PNG figures at 2 device px per CSS px, frames 1:1), so that the
// figures' type, sized in CSS px (plot/Style.h, render/Caption.h, render/Filmstrip.h), is at
// least 11 px on the page; each image links to itself and the plot figures to their SVG and
// PDF; no table or image widens the page; and the print style hides the navigation.
//
// Skipped (GTEST_SKIP, saying why) only when chromium cannot start; set
// SPACEARM_REQUIRE_CHROMIUM=1 (CI does) to make that a failure.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>

#include <nlohmann/json.hpp>

#include "ChromiumRequirement.h"
#include "TempDir.h"
#include "graphics/plot/Style.h"
#include "graphics/render/Caption.h"
#include "graphics/render/Filmstrip.h"
#include "report/figures/FigureSlots.h"

namespace spacearm::report {
namespace {

namespace fs = std::filesystem;
using nlohmann::json;
using test_support::TempDir;

const char* kChromium = "/usr/bin/chromium";

std::string readFile(const fs::path& path) {
  std::ifstream in(path, std::ios::binary);
  std::ostringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

void writeFile(const fs::path& path, const std::string& text) {
  std::ofstream(path, std::ios::binary) << text;
}

// Measures the page after it has loaded (images decoded) into <pre id="measurements">.
const char* kMeasure = R"JS(
window.addEventListener('load', () => {
  const de = document.documentElement;
  const toc = document.querySelector('nav.toc');
  const out = {viewport: de.clientWidth, scroll_width: de.scrollWidth,
               toc: toc ? getComputedStyle(toc).display : '', images: [], tables: []};
  for (const img of document.querySelectorAll('main figure img')) {
    const r = img.getBoundingClientRect();
    const link = img.closest('a');
    const files = [...img.closest('figure').querySelectorAll('figcaption a')];
    out.images.push({src: img.getAttribute('src'), width: r.width, height: r.height,
                     left: r.left, top: r.top, right: r.right, natural_width: img.naturalWidth,
                     natural_height: img.naturalHeight, density: Number(img.dataset.density || 0),
                     link: link ? link.getAttribute('href') : '',
                     files: files.map(a => a.getAttribute('href'))});
  }
  for (const t of document.querySelectorAll('main table')) {
    const box = t.closest('.table-scroll') || t.parentElement;
    out.tables.push({cls: t.className, box_width: box.clientWidth, box_scroll: box.scrollWidth,
                     box_right: box.getBoundingClientRect().right});
  }
  const pre = document.createElement('pre');
  pre.id = 'measurements';
  pre.textContent = JSON.stringify(out);
  document.body.appendChild(pre);
});
)JS";

std::string unescapeHtml(std::string s) {
  for (const auto& [from, to] : {std::pair<std::string, std::string>{"&lt;", "<"},
                                 {"&gt;", ">"},
                                 {"&quot;", "\""},
                                 {"&amp;", "&"}}) {
    for (std::size_t at = s.find(from); at != std::string::npos; at = s.find(from, at + 1))
      s.replace(at, from.size(), to);
  }
  return s;
}

struct Browser {
  fs::path work;  // profile, copies of pages, logs
  int runs = 0;

  // Runs chromium on url, returns the DOM after load (and the log on failure in *log).
  std::string dumpDom(const std::string& url, int width, std::string* log = nullptr) {
    const std::string n = std::to_string(++runs);
    const fs::path out = work / ("dom-" + n + ".html"), err = work / ("chromium-" + n + ".log");
    const std::string cmd = std::string("timeout 180 ") + kChromium +
                            " --headless --no-sandbox --disable-gpu --no-first-run"
                            " --disable-background-networking --disable-component-update"
                            " --disable-sync --hide-scrollbars --user-data-dir='" +
                            (work / "profile").string() +
                            "' --window-size=" + std::to_string(width) +
                            ",1600 --virtual-time-budget=20000 --dump-dom '" + url + "' >'" +
                            out.string() + "' 2>'" + err.string() + "'";
    const int rc = std::system(cmd.c_str());
    if (log) *log = "exit " + std::to_string(rc) + ": " + cmd + "\n" + readFile(err);
    return rc == 0 ? readFile(out) : std::string();
  }

  // The page at `page` measured at `width` CSS px; `print` applies its print style sheet.
  json measure(const fs::path& page, int width, bool print = false) {
    std::string html = readFile(page);
    const std::string base = "<base href=\"file://" + page.parent_path().string() + "/\">";
    html.replace(html.find("<head>"), 6, "<head>" + base);
    if (print)
      for (std::size_t at = html.find("@media print"); at != std::string::npos;
           at = html.find("@media print", at))
        html.replace(at, 12, "@media all");
    html.replace(html.rfind("</body>"), 7, std::string("<script>") + kMeasure + "</script></body>");
    const fs::path copy = work / ("page-" + std::to_string(runs + 1) + ".html");
    writeFile(copy, html);
    std::string log;
    const std::string dom = dumpDom("file://" + copy.string(), width, &log);
    const std::string open = "<pre id=\"measurements\">";
    const std::size_t a = dom.find(open), b = dom.find("</pre>", a);
    if (a == std::string::npos || b == std::string::npos) {
      ADD_FAILURE() << page << " at " << width << " px: no measurements\n" << log;
      return json::object();
    }
    return json::parse(unescapeHtml(dom.substr(a + open.size(), b - a - open.size())));
  }
};

class FigureSizeBrowser : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    dir_ = new TempDir("spacearm-figure-sizes");
    browser_.work = dir_->path();
    if (!fs::exists(kChromium)) {
      why_not_ = std::string(kChromium) + " is absent (Debian package `chromium`)";
      return;
    }
    std::string log;
    const std::string probe =
        browser_.dumpDom("data:text/html,<p id=probe>chromium%20runs</p>", 400, &log);
    if (probe.find("chromium runs") == std::string::npos) {
      why_not_ = "chromium does not start:\n" + log;
      return;
    }
    report_ = dir_->path() / "report";
    const std::string cmd = std::string("'") + SPACEARM_EXE + "' report '" + SPACEARM_SOURCE_DIR +
                            "/tests/cli/short-case.toml' --out '" + report_.string() +
                            "' --jobs 2 >'" + (dir_->path() / "report.log").string() + "' 2>&1";
    report_rc_ = std::system(cmd.c_str());
    // And a sweep's page (tests/cli/sweep-case.toml: 8 runs of two laws).
    const std::string sweep = std::string("'") + SPACEARM_EXE + "' sweep '" + SPACEARM_SOURCE_DIR +
                              "/tests/cli/sweep-case.toml' --out '" +
                              (dir_->path() / "sweep").string() + "' --jobs 2 >>'" +
                              (dir_->path() / "report.log").string() + "' 2>&1";
    if (report_rc_ == 0) report_rc_ = std::system(sweep.c_str());
    // And a report of a user's arms with many joints (tests/arms/: 6 and 12 joints).
    const std::string arms = std::string("'") + SPACEARM_EXE + "' report '" + SPACEARM_SOURCE_DIR +
                             "/tests/arms/ur5-step.toml' '" + SPACEARM_SOURCE_DIR +
                             "/tests/arms/snake-12-step.toml' --out '" +
                             (dir_->path() / "arms").string() + "' --jobs 2 >>'" +
                             (dir_->path() / "report.log").string() + "' 2>&1";
    if (report_rc_ == 0) report_rc_ = std::system(arms.c_str());
  }
  static void TearDownTestSuite() {
    delete dir_;
    dir_ = nullptr;
  }
  void SetUp() override {
    if (why_not_.empty()) {
      ASSERT_EQ(report_rc_, 0) << readFile(dir_->path() / "report.log");
      return;
    }
    SPACEARM_WITHOUT_CHROMIUM(why_not_ + "; not measuring the pages in a browser");
  }

  static fs::path page(const std::string& which) {
    if (which == std::string("sweep")) return dir_->path() / "sweep" / "index.html";
    return which == "index" ? report_ / "index.html" : report_ / "short-case" / "index.html";
  }

  static TempDir* dir_;
  static Browser browser_;
  static std::string why_not_;
  static fs::path report_;
  static int report_rc_;
};
TempDir* FigureSizeBrowser::dir_ = nullptr;
Browser FigureSizeBrowser::browser_;
std::string FigureSizeBrowser::why_not_;
fs::path FigureSizeBrowser::report_;
int FigureSizeBrowser::report_rc_ = -1;

// The smallest type of an image, in its own pixels over its density (CSS px at natural size).
double smallestType(double density) {
  if (density == kFigureDensity) return graphics::plot::style::tickLabel().size;  // 1 pt = 1 CSS px
  return std::min(graphics::render::CaptionStyle().fontSizePx,
                  graphics::render::FilmstripStyle().labelSizePx);
}

void checkPage(const json& m, const fs::path& page, int width, bool natural_size) {
  SCOPED_TRACE(page.string() + " at " + std::to_string(width) + " px");
  ASSERT_TRUE(m.contains("images"));
  EXPECT_EQ(m["viewport"].get<int>(), width);
  EXPECT_LE(m["scroll_width"].get<int>(), width) << "the page scrolls sideways";
  ASSERT_GT(m["images"].size(), 0u);
  for (const auto& img : m["images"]) {
    const std::string src = img["src"];
    SCOPED_TRACE(src);
    const double d = img["density"], w = img["width"], h = img["height"];
    const double nw = img["natural_width"], nh = img["natural_height"];
    ASSERT_GT(nw, 0) << "not loaded";
    ASSERT_TRUE(d == kFigureDensity || d == kFrameDensity) << d;
    EXPECT_LE(img["right"].get<double>(), width + 0.5);
    const double scale = w * d / nw;  // 1: shown at its natural size
    EXPECT_NEAR(h * d / nh, scale, 0.01) << "aspect ratio changed";
    if (natural_size || nw / d <= kHalfSlot) {
      EXPECT_NEAR(w * d, nw, 2.0) << "rendered " << w << " CSS px, natural " << nw << " px";
      EXPECT_NEAR(h * d, nh, 2.0) << "rendered " << h << " CSS px, natural " << nh << " px";
    }
    EXPECT_GE(smallestType(d) * scale, 11.0) << "type below 11 CSS px (scale " << scale << ")";
    EXPECT_EQ(img["link"], src) << "the image does not open at full size";
    if (d == kFigureDensity) {
      const fs::path stem = page.parent_path() / fs::path(src).replace_extension();
      bool svg = false, pdf = false;
      for (const std::string f : img["files"]) {
        svg = svg || f == fs::path(src).replace_extension(".svg").string();
        pdf = pdf || f == fs::path(src).replace_extension(".pdf").string();
      }
      EXPECT_TRUE(svg && fs::exists(stem.string() + ".svg")) << "no SVG linked";
      EXPECT_TRUE(pdf && fs::exists(stem.string() + ".pdf")) << "no PDF linked";
    }
  }
  for (const auto& t : m["tables"])
    EXPECT_LE(t["box_right"].get<double>(), width + 0.5) << t["cls"] << ": past the page";
}

TEST_F(FigureSizeBrowser, At1400EveryImageIsShownAtItsNaturalSize) {
  for (const char* which : {"index", "case", "sweep"}) {
    const json m = browser_.measure(page(which), 1400);
    checkPage(m, page(which), 1400, true);
    // Wide enough for every table: none needs its scroll bar.
    for (const auto& t : m["tables"])
      EXPECT_LE(t["box_scroll"].get<double>(), t["box_width"].get<double>() + 1) << t["cls"];
    // Half slots two to a row: some plot figure starts on the row of the one before it.
    int beside = 0;
    const auto& images = m["images"];
    for (std::size_t i = 1; i < images.size(); ++i)
      beside += images[i]["density"] == kFigureDensity &&
                images[i - 1]["density"] == kFigureDensity &&
                images[i]["top"] == images[i - 1]["top"] &&
                images[i]["left"].get<double>() > images[i - 1]["right"].get<double>();
    EXPECT_GT(beside, 0) << "no two plot figures side by side";
  }
}

TEST_F(FigureSizeBrowser, At800HalfSlotsKeepTheirSizeAndTheRestFits) {
  for (const char* which : {"index", "case", "sweep"})
    checkPage(browser_.measure(page(which), 800), page(which), 800, false);
}

TEST_F(FigureSizeBrowser, PrintStyleDropsTheContentsAndFitsThePaper) {
  for (const char* which : {"index", "case", "sweep"}) {
    SCOPED_TRACE(which);
    const json m = browser_.measure(page(which), 700, /*print=*/true);  // A4 less margins
    EXPECT_EQ(m["toc"], "none");
    EXPECT_LE(m["scroll_width"].get<int>(), 700);
    for (const auto& t : m["tables"])
      EXPECT_LE(t["box_scroll"].get<double>(), t["box_width"].get<double>() + 1)
          << t["cls"] << ": a printed table would be cut";
  }
}

// Six and twelve joints: every table of the index and of the case pages fits the page without
// its scroll bar, at 1400 and at 800 CSS px.
TEST_F(FigureSizeBrowser, ManyJointsTablesFitWithoutScrolling) {
  const fs::path arms = dir_->path() / "arms";
  for (const fs::path& p : {arms / "index.html", arms / "ur5-step" / "index.html",
                            arms / "snake-12-step" / "index.html"})
    for (const int width : {1400, 800}) {
      SCOPED_TRACE(p.string() + " at " + std::to_string(width) + " px");
      const json m = browser_.measure(p, width);
      checkPage(m, p, width, width == 1400);
      ASSERT_GT(m["tables"].size(), 0u);
      for (const auto& t : m["tables"])
        EXPECT_LE(t["box_scroll"].get<double>(), t["box_width"].get<double>() + 1)
            << t["cls"] << ": wider than its box (" << t["box_scroll"] << " > " << t["box_width"]
            << " px)";
    }
}

}  // namespace
}  // namespace spacearm::report
