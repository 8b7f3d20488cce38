// The pages as a browser shows them: headless Chromium (Debian's `chromium`) renders index.html
// and a case page from a temporary folder, with no network; the screenshot must have the
// requested size, a drawn masthead, text, and the fixture's figures (a magenta patch drawn into
// them proves that the images were found by their relative paths).
//
// Skipped (GTEST_SKIP) only when /usr/bin/chromium is absent, and then failed instead under
// SPACEARM_REQUIRE_CHROMIUM=1. Set SPACEARM_PAGE_SCREENSHOT_DIR
// to keep the screenshots (index.png, case.png) and the pages with their figures (site/) there.
#include <cairo.h>
#include <gtest/gtest.h>
#include <stdlib.h>

#include <cmath>
#include <cstdint>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

#include "ChromiumRequirement.h"
#include "TempDir.h"
#include "base/AtomicFile.h"
#include "report/pages/Pages.h"

namespace spacearm::report {
namespace {

namespace fs = std::filesystem;
using nlohmann::json;

const char* kChromium = "/usr/bin/chromium";
constexpr int kWidth = 1280, kHeight = 2000;

using test_support::TempDir;

std::string readFile(const fs::path& path) {
  std::ifstream in(path, std::ios::binary);
  std::ostringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

// A plot-like figure: axes, grid, two curves; `magenta` adds a 120 x 60 px patch of pure
// magenta that the screenshot check looks for.
void drawFigure(const fs::path& path, int seed, bool magenta) {
  fs::create_directories(path.parent_path());
  const int w = 800, h = 480;
  cairo_surface_t* s = cairo_image_surface_create(CAIRO_FORMAT_RGB24, w, h);
  cairo_t* cr = cairo_create(s);
  cairo_set_source_rgb(cr, 1, 1, 1);
  cairo_paint(cr);
  const double x0 = 70, y0 = 40, x1 = w - 30, y1 = h - 60;
  cairo_set_line_width(cr, 1);
  cairo_set_source_rgb(cr, 0.9, 0.9, 0.9);
  for (int i = 1; i < 8; ++i) {
    const double x = x0 + (x1 - x0) * i / 8;
    cairo_move_to(cr, x, y0);
    cairo_line_to(cr, x, y1);
  }
  for (int i = 1; i < 5; ++i) {
    const double y = y0 + (y1 - y0) * i / 5;
    cairo_move_to(cr, x0, y);
    cairo_line_to(cr, x1, y);
  }
  cairo_stroke(cr);
  cairo_set_source_rgb(cr, 0.2, 0.2, 0.2);
  cairo_set_line_width(cr, 1.5);
  cairo_rectangle(cr, x0, y0, x1 - x0, y1 - y0);
  cairo_stroke(cr);
  const double colours[2][3] = {{0.12, 0.47, 0.71}, {0.85, 0.37, 0.01}};
  for (int c = 0; c < 2; ++c) {
    cairo_set_source_rgb(cr, colours[c][0], colours[c][1], colours[c][2]);
    cairo_set_line_width(cr, 2.5);
    for (int i = 0; i <= 400; ++i) {
      const double t = i / 400.0;
      const double v =
          std::exp(-4 * t * (1 + seed % 3)) * std::cos((8 + 3 * c + seed) * t) * (0.8 - 0.3 * c);
      const double x = x0 + (x1 - x0) * t, y = (y0 + y1) / 2 - v * (y1 - y0) / 2;
      i == 0 ? cairo_move_to(cr, x, y) : cairo_line_to(cr, x, y);
    }
    cairo_stroke(cr);
  }
  if (magenta) {
    cairo_set_source_rgb(cr, 1, 0, 1);
    cairo_rectangle(cr, x1 - 150, y0 + 20, 120, 60);
    cairo_fill(cr);
  }
  cairo_destroy(cr);
  ASSERT_EQ(cairo_surface_write_to_png(s, path.c_str()), CAIRO_STATUS_SUCCESS) << path;
  cairo_surface_destroy(s);
}

json fig(const std::string& src, const std::string& alt, const std::string& caption) {
  return {{"src", src}, {"alt", alt}, {"caption", caption}};
}

json run(const std::string& controller, double scale) {
  auto f = [](double x) { return json(x); };
  return {{"controller", controller},
          {"ok", true},
          {"iae", {f(0.0412 * scale), f(0.0375 * scale)}},
          {"overshoot", {f(2.1 * scale), f(1.4 * scale)}},
          {"sse", {f(3.2e-5 * scale), nullptr}},
          {"peak_torque", f(18.6 * scale)},
          {"verdict", "settled at 4.2 s"},
          {"verdict_class", "run-settled"}};
}

json indexFixture() {
  json cases = json::array();
  for (const auto& [name, desc] : std::vector<std::pair<std::string, std::string>>{
           {"step", "Step of 0.5 rad on joints 2 and 3 at t = 5 s (Fig. 10)."},
           {"pulse", "Pulse reference between 5 s and 25 s (Fig. 9)."},
           {"disturbance", "Step with a torque disturbance from t = 20 s (Fig. 15)."}}) {
    cases.push_back({{"name", name},
                     {"description", desc},
                     {"page", name + ".html"},
                     {"ok", name != "disturbance"},
                     {"joints", {"2", "3"}},
                     {"verdict", name != "disturbance" ? "settled" : "failed"},
                     {"verdict_class", name != "disturbance" ? "run-settled" : "run-failed"},
                     {"runs", {run("fsmpid", 1.0), run("smc", 1.4), run("pid", 2.3)}}});
  }
  cases[2]["runs"][2]["ok"] = false;
  cases[2]["runs"][2]["verdict"] = "failed";
  cases[2]["runs"][2]["verdict_class"] = "run-failed";
  return {
      {"kicker", "Reproduction report"},
      {"paper", true},
      {"title", "Fuzzy sliding-mode-PID control of a free-floating space manipulator"},
      {"subtitle",
       "A checked reproduction of Kharabian (2014), IJCA 7(2), through the "
       "dynamically equivalent manipulator"},
      {"claims",
       {{{"claim", "The DEM has the same dynamics as the free-floating manipulator."},
         {"evidence", "Joint trajectories agree to 2e-9 rad over 30 s; momentum drift 1e-12."},
         {"verdict", "holds"},
         {"verdict_class", "holds"}},
        {{"claim", "The FSMPID tracks the pulse with no overshoot (Fig. 9)."},
         {"evidence", "Overshoot 2.1 % on joint 2, 1.4 % on joint 3."},
         {"verdict", "holds with caveat"},
         {"verdict_class", "caveat"}},
        {{"claim", "dV/dt is negative throughout (Fig. 14)."},
         {"evidence", "dV/dt > 0 during 3.1 % of the time outside the boundary layer."},
         {"verdict", "does not hold"},
         {"verdict_class", "fails"}}}},
      {"model",
       {{"table4",
         {{{"link", "0 (base)"}, {"L", "-"}, {"R", 0.5}, {"m", 40}, {"I", 6.667}},
          {{"link", 1}, {"L", 0.5}, {"R", 0.5}, {"m", 4}, {"I", 0.333}},
          {{"link", 2}, {"L", 0.5}, {"R", 0.5}, {"m", 3}, {"I", 0.25}}}},
        {"table5",
         {{{"link", 1},
           {"W", 0.042553},
           {"lc", 0},
           {"m", 40},
           {"I", 6.667},
           {"W_printed", 0.0426},
           {"lc_printed", 0},
           {"m_printed", 40},
           {"I_printed", 6.67}},
          {{"link", 2},
           {"W", 0.87234},
           {"lc", 0.46808},
           {"m", 4},
           {"I", 0.333},
           {"W_printed", 0.872},
           {"lc_printed", 0.468},
           {"m_printed", 4},
           {"I_printed", nullptr}},
          {{"link", 3},
           {"W", 0.97872},
           {"lc", 0.93617},
           {"m", 3},
           {"I", 0.25},
           {"W_printed", 0.979},
           {"lc_printed", 0.936},
           {"m_printed", 3},
           {"I_printed", 0.25}}}},
        {"figures",
         {fig("model/dem-equivalence.png", "DEM equivalence",
              "Joint angles of the free-floating system and of its DEM, and their difference."),
          fig("model/momentum.png", "Momentum", "Angular momentum about C0 over the run.")}},
        {"notes",
         {"Table 5 is printed with three significant digits; the computed values "
          "round to it."}}}},
      {"fuzzy",
       {{"figures",
         {fig("fuzzy/kp.png", "K'p surface", "K'p over (e, de) with the rule grid."),
          fig("fuzzy/kd.png", "K'd surface", "K'd over (e, de)."),
          fig("fuzzy/alpha.png", "alpha surface", "alpha over (e, de).")}}}},
      {"cases", cases},
      {"comparison",
       {{"headers", {"Case", "Controller", "IAE e2", "IAE e3", "Peak |tau|"}},
        {"rows",
         {{{"cells", {"step", "fsmpid", 0.0412, 0.0375, 18.6}}},
          {{"cells", {"step", "pid", 0.0948, 0.0863, 42.8}}}}},
        {"figures", {fig("comparison/iae.png", "IAE bars", "IAE per case and controller.")}}}},
      {"readings",
       {{{"where", "Eq. (44)"},
         {"reading", "V = 1/2 S^T S"},
         {"reason", "The printed V omits the 1/2 of Eq. (26)."}},
        {{"where", "Table 3"},
         {"reading", "Rule (NB, PS) -> M"},
         {"reason", "The printed entry is unreadable; the table is symmetric."}}}},
      {"provenance",
       {{"version", "0.1.0"},
        {"commit", "3f2a9c1"},
        {"build", "Release, GCC 12.2"},
        {"dependencies",
         {{{"name", "Simbody"}, {"version", "3.7"}}, {{"name", "Eigen"}, {"version", "3.4.0"}}}},
        {"scenarios",
         {{{"name", "step"},
           {"source", "assets/scenarios/step.toml"},
           {"sha256", "9b74c9897bac770ffc029102a200c5de1c1a3ba6ef3e8a5b1f7c0e8f6d1f2a3b"}}}}}}};
}

json caseFixture() {
  json runs = json::array();
  for (const auto* c : {"fsmpid", "pid"}) {
    const std::string d = std::string("step/") + c + "/";
    runs.push_back(
        {{"controller", c},
         {"ok", true},
         {"verdict", "settled at 3.12 s"},
         {"verdict_class", "run-settled"},
         {"trace_csv", d + "trace.csv"},
         {"metrics_json", d + "metrics.json"},
         {"figures",
          {fig(d + "fig08-gains.png", "Gains", "Fig. 8: fuzzy gain estimates."),
           fig(d + "fig09-trajectory.png", "Trajectory", "Fig. 9: desired vs actual trajectory.")}},
         {"metrics",
          {{"joints", {"joint 2", "joint 3"}},
           {"per_joint",
            {{{"name", "integral of absolute error"},
              {"definition", "int |e_j| dt"},
              {"unit", "rad s"},
              {"values", {"0.0412", "0.0388"}}},
             {{"name", "overshoot"}, {"definition", ""}, {"unit", "%"}, {"values", {"2.1", "1.9"}}},
             {{"name", "settling time"},
              {"definition", ""},
              {"unit", "s"},
              {"values", {"—", "3.12"}}}}},
           {"per_run",
            {{{"name", "chattering"}, {"definition", ""}, {"unit", "N m"}, {"value", "0.5"}}}}}}});
  }
  return {{"title", "Case step"},
          {"index_page", "index.html"},
          {"index_kicker", "Reproduction report"},
          {"index_label", "reproduction report"},
          {"case",
           {{"name", "step"},
            {"description", "Step of 0.5 rad on joints 2 and 3 at t = 5 s."},
            {"source", "assets/scenarios/step.toml"}}},
          {"frames", {{"frame", fig("step/frame.png", "Arm frame", "t = 10 s")}}},
          {"comparison_figures", json::array()},
          {"runs", runs}};
}

// Runs headless Chromium on `page`; returns the screenshot's path.
fs::path screenshot(const fs::path& dir, const fs::path& page) {
  const fs::path png = dir / (page.stem().string() + "-shot.png");
  const fs::path log = dir / (page.stem().string() + "-chromium.log");
  const std::string cmd =
      std::string("timeout 180 ") + kChromium +
      " --headless --no-sandbox --disable-gpu --disable-quic --no-first-run"
      " --disable-background-networking --disable-component-update --disable-sync"
      " --hide-scrollbars --user-data-dir='" +
      (dir / ("profile-" + page.stem().string())).string() +
      "' --window-size=" + std::to_string(kWidth) + "," + std::to_string(kHeight) +
      " --screenshot='" + png.string() + "' 'file://" + page.string() + "' >'" + log.string() +
      "' 2>&1";
  const int rc = std::system(cmd.c_str());
  EXPECT_EQ(rc, 0) << cmd << "\n" << readFile(log);
  if (const char* keep = std::getenv("SPACEARM_PAGE_SCREENSHOT_DIR"); keep && fs::exists(png)) {
    fs::create_directories(keep);
    fs::copy_file(png, fs::path(keep) / (page.stem().string() + ".png"),
                  fs::copy_options::overwrite_existing);
    fs::copy(page.parent_path(), fs::path(keep) / "site",
             fs::copy_options::recursive | fs::copy_options::overwrite_existing);
  }
  return png;
}

struct Shot {
  int width = 0, height = 0;
  std::vector<std::uint32_t> px;  // 0xRRGGBB
  std::uint32_t at(int x, int y) const { return px[static_cast<std::size_t>(y) * width + x]; }
};

Shot load(const fs::path& png) {
  Shot shot;
  cairo_surface_t* s = cairo_image_surface_create_from_png(png.c_str());
  if (cairo_surface_status(s) != CAIRO_STATUS_SUCCESS) {
    ADD_FAILURE() << png << ": " << cairo_status_to_string(cairo_surface_status(s));
    cairo_surface_destroy(s);
    return shot;
  }
  cairo_surface_flush(s);
  shot.width = cairo_image_surface_get_width(s);
  shot.height = cairo_image_surface_get_height(s);
  const int stride = cairo_image_surface_get_stride(s);
  const unsigned char* data = cairo_image_surface_get_data(s);
  shot.px.resize(static_cast<std::size_t>(shot.width) * shot.height);
  for (int y = 0; y < shot.height; ++y) {
    const auto* row =
        reinterpret_cast<const std::uint32_t*>(data + static_cast<std::size_t>(y) * stride);
    for (int x = 0; x < shot.width; ++x)
      shot.px[static_cast<std::size_t>(y) * shot.width + x] = row[x] & 0xffffff;
  }
  cairo_surface_destroy(s);
  return shot;
}

bool nearWhite(std::uint32_t p) {
  return ((p >> 16) & 255) > 245 && ((p >> 8) & 255) > 245 && (p & 255) > 245;
}
bool isMagenta(std::uint32_t p) {
  return ((p >> 16) & 255) > 230 && ((p >> 8) & 255) < 40 && (p & 255) > 230;
}
bool isDark(std::uint32_t p) {
  return ((p >> 16) & 255) < 90 && ((p >> 8) & 255) < 90 && (p & 255) < 110;
}

// Counts over a band of rows [y0, y1).
struct Counts {
  long non_white = 0, magenta = 0, dark = 0, total = 0;
};
Counts count(const Shot& s, int y0, int y1) {
  Counts c;
  for (int y = y0; y < y1; ++y)
    for (int x = 0; x < s.width; ++x) {
      const auto p = s.at(x, y);
      ++c.total;
      c.non_white += !nearWhite(p);
      c.magenta += isMagenta(p);
      c.dark += isDark(p);
    }
  return c;
}

bool haveChromium() {
  return fs::exists(kChromium);
}

TEST(PageScreenshot, IndexRendersWithHeaderTextAndFigures) {
  if (!haveChromium())
    SPACEARM_WITHOUT_CHROMIUM(std::string(kChromium) +
                              " is absent (Debian package `chromium`); not screenshotting");
  TempDir dir("spacearm-shot");
  const fs::path out = dir.path() / "report";
  drawFigure(out / "model/dem-equivalence.png", 0, true);  // the patch to find
  drawFigure(out / "model/momentum.png", 1, false);
  drawFigure(out / "fuzzy/kp.png", 2, false);
  drawFigure(out / "fuzzy/kd.png", 3, false);
  drawFigure(out / "fuzzy/alpha.png", 4, false);
  drawFigure(out / "comparison/iae.png", 5, false);
  const fs::path page = out / "index.html";
  base::writeFileAtomic(page, Pages().renderIndex(indexFixture()));

  const Shot shot = load(screenshot(dir.path(), page));
  ASSERT_EQ(shot.width, kWidth);
  ASSERT_EQ(shot.height, kHeight);
  // The masthead (dark blue) fills the top band.
  const Counts head = count(shot, 0, 100);
  EXPECT_GT(head.non_white, head.total * 8 / 10) << "masthead not drawn";
  // Below it: text (dark pixels) and not a blank page.
  const Counts body = count(shot, 200, kHeight);
  EXPECT_GT(body.dark, 5000) << "no text below the masthead";
  EXPECT_LT(body.non_white, body.total * 6 / 10) << "the body is not mostly white paper";
  // The first model figure was loaded from its relative path and drawn.
  EXPECT_GT(count(shot, 0, kHeight).magenta, 400) << "the figure model/dem-equivalence.png "
                                                     "is not in the screenshot";
}

TEST(PageScreenshot, CasePageShowsItsFigures) {
  if (!haveChromium())
    SPACEARM_WITHOUT_CHROMIUM(std::string(kChromium) +
                              " is absent (Debian package `chromium`); not screenshotting");
  TempDir dir("spacearm-shot");
  const fs::path out = dir.path() / "report";
  drawFigure(out / "step/frame.png", 6, false);
  drawFigure(out / "step/fsmpid/fig08-gains.png", 7, true);
  drawFigure(out / "step/fsmpid/fig09-trajectory.png", 8, false);
  drawFigure(out / "step/pid/fig08-gains.png", 9, false);
  drawFigure(out / "step/pid/fig09-trajectory.png", 10, false);
  const fs::path page = out / "case.html";
  base::writeFileAtomic(page, Pages().renderCase(caseFixture()));

  const Shot shot = load(screenshot(dir.path(), page));
  ASSERT_EQ(shot.width, kWidth);
  ASSERT_EQ(shot.height, kHeight);
  const Counts head = count(shot, 0, 80);
  EXPECT_GT(head.non_white, head.total * 8 / 10) << "masthead not drawn";
  EXPECT_GT(count(shot, 150, kHeight).dark, 3000) << "no text";
  EXPECT_GT(count(shot, 0, kHeight).magenta, 400) << "step/fsmpid/fig08-gains.png not shown";
}

}  // namespace
}  // namespace spacearm::report
