// The same figure gives the same PNG, SVG and PDF bytes; files are written whole.
#include <gtest/gtest.h>
#include <unistd.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>

#include "SampleFigures.h"
#include "graphics/plot/Output.h"

namespace spacearm::graphics::plot {
namespace {

std::string slurp(const std::filesystem::path& p) {
  std::ifstream f(p, std::ios::binary);
  std::stringstream ss;
  ss << f.rdbuf();
  return ss.str();
}

class Determinism : public ::testing::TestWithParam<std::string> {
 protected:
  static Figure figure(const std::string& name) {
    for (auto& [stem, fig] : samples::all())
      if (stem == name) return fig;
    throw std::logic_error("no sample " + name);
  }
  Fonts fonts;
};

TEST_P(Determinism, PngTwiceIsByteIdentical) {
  const Figure f = figure(GetParam());
  const std::string a = renderPng(f, fonts), b = renderPng(f, fonts);
  ASSERT_GT(a.size(), 1000u);
  EXPECT_EQ(a.substr(1, 3), "PNG");
  EXPECT_TRUE(a == b);
}

TEST_P(Determinism, SvgTwiceIsByteIdentical) {
  const Figure f = figure(GetParam());
  // Between the two, other surfaces are made, as in a report run: cairo's process-wide
  // surface serials move on, and must not show in the SVG.
  const std::string a = renderSvg(f, fonts);
  (void)renderPng(f, fonts);
  (void)renderPdf(f, fonts);
  const std::string b = renderSvg(f, fonts);
  ASSERT_GT(a.size(), 1000u);
  EXPECT_NE(a.find("<svg"), std::string::npos);
  EXPECT_TRUE(a == b);
}

TEST_P(Determinism, PdfTwiceIsByteIdenticalWithNoDate) {
  const Figure f = figure(GetParam());
  const std::string a = renderPdf(f, fonts);
  (void)renderSvg(f, fonts);
  const std::string b = renderPdf(f, fonts);
  ASSERT_GT(a.size(), 1000u);
  EXPECT_EQ(a.substr(0, 5), "%PDF-");
  EXPECT_TRUE(a == b);
  EXPECT_EQ(a.find("CreationDate"), std::string::npos);
  EXPECT_EQ(a.find("ModDate"), std::string::npos);
}

INSTANTIATE_TEST_SUITE_P(Samples, Determinism,
                         ::testing::Values("trajectory", "sliding_surface", "lyapunov_rate",
                                           "fuzzy_surface", "comparison", "end_effector_path",
                                           "small_values"));

// Two processes, as two report runs are: anything drawn from process state (cairo's counters,
// the address of an object, an uninitialised value) that one process repeats would differ here.
TEST(DeterminismAcrossProcesses, TwoProcessesWriteTheSameFiles) {
  const auto base = std::filesystem::temp_directory_path() /
                    ("spacearm_plot_processes_" + std::to_string(::getpid()));
  std::filesystem::remove_all(base);
  for (const char* run : {"a", "b"}) {
    const std::string command =
        std::string(PLOT_SAMPLES) + " " + (base / run).string() + " > /dev/null";
    ASSERT_EQ(std::system(command.c_str()), 0) << command;
  }
  for (const auto& [stem, fig] : samples::all())
    for (const char* ext : {".png", ".svg", ".pdf"}) {
      const std::string a = slurp(base / "a" / (stem + ext)), b = slurp(base / "b" / (stem + ext));
      ASSERT_GT(a.size(), 500u) << stem << ext;
      EXPECT_TRUE(a == b) << stem << ext << " differs between two processes";
    }
  // And the files are the figures as this process draws them.
  EXPECT_EQ(slurp(base / "a" / "sliding_surface.svg"),
            renderSvg(samples::slidingSurface(), Fonts()));
  std::filesystem::remove_all(base);
}

TEST(SvgIds, SurfaceSerialsAreRenumberedInDocumentOrder) {
  const std::string a =
      "<g id=\"surface7\"><use xlink:href=\"#image12\"/><use xlink:href=\"#glyph3-1\"/>"
      "<image id=\"image12\"/><g clip-path=\"url(#clip4)\"/><g id=\"surface9\"/></g>";
  const std::string b =
      "<g id=\"surface31\"><use xlink:href=\"#image40\"/><use xlink:href=\"#glyph3-1\"/>"
      "<image id=\"image40\"/><g clip-path=\"url(#clip4)\"/><g id=\"surface33\"/></g>";
  EXPECT_EQ(canonicalSvgIds(a), canonicalSvgIds(b));
  EXPECT_EQ(canonicalSvgIds(a),
            "<g id=\"surface0\"><use xlink:href=\"#image0\"/><use xlink:href=\"#glyph0-1\"/>"
            "<image id=\"image0\"/><g clip-path=\"url(#clip0)\"/><g id=\"surface1\"/></g>");
  // Colours and other '#' text are left alone.
  EXPECT_EQ(canonicalSvgIds("fill=\"#1a2b3c\" #images"), "fill=\"#1a2b3c\" #images");
}

TEST(AtomicWrite, SaveFigureWritesWholeFilesAndNoTemporaries) {
  const auto dir =
      std::filesystem::temp_directory_path() / ("spacearm_plot_save_" + std::to_string(::getpid()));
  std::filesystem::remove_all(dir);
  Fonts fonts;
  const Figure f = samples::slidingSurface();
  const SavedFigure saved = saveFigure(f, fonts, dir / "sub" / "fig12");
  EXPECT_EQ(slurp(saved.png), renderPng(f, fonts));
  EXPECT_EQ(slurp(saved.svg), renderSvg(f, fonts));
  EXPECT_EQ(slurp(saved.pdf), renderPdf(f, fonts));
  // Saving another figure over it replaces the three files, leaving no temporary.
  const Figure g = samples::trajectory();
  saveFigure(g, fonts, dir / "sub" / "fig12");
  EXPECT_EQ(slurp(saved.svg), renderSvg(g, fonts));
  EXPECT_NE(renderSvg(g, fonts), renderSvg(f, fonts));
  std::size_t files = 0;
  for (const auto& e : std::filesystem::directory_iterator(dir / "sub")) {
    ++files;
    EXPECT_EQ(e.path().filename().string().find(".tmp-"), std::string::npos) << e.path();
  }
  EXPECT_EQ(files, 3u);
  std::filesystem::remove_all(dir);
}

}  // namespace
}  // namespace spacearm::graphics::plot
