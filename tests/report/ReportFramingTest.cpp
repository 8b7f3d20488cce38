// The index's framing, end to end: the paper's report keeps its sections; a study of a user's
// arm opens with its systems, takes its title from the cases and leaves the paper's sections
// out, its system pictured (with a 3-D view unless --no-interactive); every section option leaves
// the contents list matching the sections; every link of every page resolves.
#include <gtest/gtest.h>

#include <cstdint>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <regex>
#include <sstream>
#include <string>
#include <vector>

namespace {

namespace fs = std::filesystem;

const fs::path kDir = SPACEARM_FRAMING_DIR;

std::string readFile(const fs::path& p) {
  std::ifstream in(p, std::ios::binary);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

std::vector<std::string> matches(const std::string& text, const std::string& pattern) {
  const std::regex re(pattern);
  std::vector<std::string> out;
  for (std::sregex_iterator it(text.begin(), text.end(), re), end; it != end; ++it)
    out.push_back((*it)[1]);
  return out;
}

struct Index {
  std::string html, kicker, title;
  std::vector<std::string> sections, contents;
};

Index index(const std::string& report) {
  Index i;
  i.html = readFile(kDir / report / "index.html");
  const auto kicker = matches(i.html, R"re(<p class="kicker">([^<]*)</p>)re");
  const auto title = matches(i.html, R"re(<h1>([^<]*)</h1>)re");
  i.kicker = kicker.empty() ? "" : kicker[0];
  i.title = title.empty() ? "" : title[0];
  i.sections = matches(i.html, R"re(<section id="([^"]+)")re");
  const std::size_t toc = i.html.find("<nav class=\"toc\""), end = i.html.find("</nav>", toc);
  i.contents = matches(i.html.substr(toc, end - toc), R"re(<li><a href="#([^"]+)")re");
  return i;
}

using Ids = std::vector<std::string>;

TEST(ReportFraming, ThePapersReportKeepsItsSections) {
  const Index i = index("paper");
  EXPECT_EQ(i.kicker, "Reproduction report");
  EXPECT_EQ(i.title, "spacearm: a checked reproduction of Kharabian (2014)");
  const Ids expected = {"claims",     "model",      "fuzzy",    "beyond",    "cases",
                        "comparison", "robustness", "readings", "provenance"};
  EXPECT_EQ(i.sections, expected);
  EXPECT_EQ(i.contents, expected);
}

TEST(ReportFraming, AStudyOpensWithItsSystemsUnderItsOwnTitle) {
  const Index i = index("study");
  EXPECT_EQ(i.kicker, "Study report");
  // The second file's [report] title: the first case that gives one.
  EXPECT_EQ(i.title, "A three-link study &amp; &lt;its&gt; title");
  const Ids expected = {"systems", "cases", "comparison", "provenance"};
  EXPECT_EQ(i.sections, expected);
  EXPECT_EQ(i.contents, expected);
  // One system (both cases simulate it), read from the first file, checked, with its tables.
  EXPECT_EQ(matches(i.html, R"re(<h3 class="system-name">([^<]*)</h3>)re"),
            Ids{"The system of study-three-link (3 active joints)"});
  EXPECT_NE(i.html.find("Read from the [[system.body]] tables of "), std::string::npos);
  EXPECT_NE(i.html.find("The whole system at zero joint angles"), std::string::npos);
  EXPECT_NE(i.html.find("systems/study-three-link-equivalence.png"), std::string::npos);
  for (const char* paper : {"Claims audit", "Table 4", "Readings of the paper", "Kharabian"})
    EXPECT_EQ(i.html.find(paper), std::string::npos) << paper;
}

TEST(ReportFraming, WithoutTheModelSectionTheSystemsSayWhy) {
  const Index i = index("study-no-model");
  EXPECT_EQ(i.title, "study-three-link");  // no title given: the case's name
  const Ids expected = {"systems", "cases", "comparison", "provenance"};
  EXPECT_EQ(i.sections, expected);
  EXPECT_EQ(i.contents, expected);
  EXPECT_NE(i.html.find("Not checked: this report was written without the model section"),
            std::string::npos);
  EXPECT_EQ(i.html.find("Model and DEM"), std::string::npos);
}

TEST(ReportFraming, PaperSectionsOnRequest) {
  const Index i = index("study-paper");
  const Ids expected = {"systems", "claims",     "model",    "fuzzy",
                        "cases",   "comparison", "readings", "provenance"};
  EXPECT_EQ(i.sections, expected);
  EXPECT_EQ(i.contents, expected);
}

// A study's system picture has its 3-D view (the picture's one-instant replay, at its view's
// size) and the index loads js/'s three.js and replay script; --no-interactive: the picture
// alone, no script, no js/.
TEST(ReportFraming, AStudysSystemPictureHasItsViewButNotWithoutInteractive) {
  const Index i = index("study");
  const std::string open = "<script type=\"application/json\" class=\"system-view-data\">";
  const std::size_t at = i.html.find(open);
  ASSERT_NE(at, std::string::npos);
  EXPECT_EQ(i.html.find(open, at + 1), std::string::npos);  // one system, one view
  const std::size_t begin = at + open.size();
  const nlohmann::json d =
      nlohmann::json::parse(i.html.substr(begin, i.html.find("</script>", begin) - begin));
  EXPECT_EQ(d["t"], nlohmann::json({0}));
  EXPECT_EQ(d["views"].size(), 1u);
  EXPECT_EQ(d["joints"].size(), 3u);
  const std::vector<std::string> still = matches(
      i.html, R"re(<img src="(systems/study-three-link-picture.png)" alt="[^"]*" width="\d+")re");
  ASSERT_EQ(still.size(), 1u);
  const std::string png = readFile(kDir / "study" / still[0]);
  ASSERT_GT(png.size(), 24u);
  auto be32 = [&](std::size_t k) {
    return (std::uint32_t(std::uint8_t(png[k])) << 24) |
           (std::uint32_t(std::uint8_t(png[k + 1])) << 16) |
           (std::uint32_t(std::uint8_t(png[k + 2])) << 8) | std::uint32_t(std::uint8_t(png[k + 3]));
  };
  // The view within the picture, as tall as it, its columns beside it.
  const int x = d["still_view_x"], w = d["frame"]["width"], h = d["frame"]["height"];
  EXPECT_GE(x, 0);
  EXPECT_LE(x + w, static_cast<int>(be32(16)));
  EXPECT_GT(static_cast<int>(be32(16)), w);
  EXPECT_EQ(h, static_cast<int>(be32(20)));
  EXPECT_NE(i.html.find("<script src=\"js/three.min.js\"></script>\n<script src=\"js/replay.js\">"),
            std::string::npos);
  EXPECT_TRUE(fs::exists(kDir / "study/js/replay.js"));

  const Index s = index("study-still");
  EXPECT_NE(s.html.find("systems/study-three-link-picture.png"), std::string::npos);
  EXPECT_EQ(s.html.find("system-view"), std::string::npos);
  EXPECT_EQ(s.html.find("<script"), std::string::npos);
  EXPECT_FALSE(fs::exists(kDir / "study-still/js"));
}

// Every href and src of every page names a file of the report (percent-encoding undone).
TEST(ReportFraming, EveryLinkOfEveryPageResolves) {
  for (const char* report : {"paper", "study", "study-no-model", "study-paper", "study-still"}) {
    int refs = 0;
    for (const auto& e : fs::recursive_directory_iterator(kDir / report)) {
      if (e.path().extension() != ".html") continue;
      const std::string html = readFile(e.path());
      for (std::string ref : matches(html, R"re((?:src|href)="([^"]*)")re")) {
        if (ref.empty() || ref[0] == '#') continue;
        ref = ref.substr(0, ref.find('#'));
        std::string path;
        for (std::size_t k = 0; k < ref.size(); ++k)
          if (ref[k] == '%' && k + 2 < ref.size()) {
            path += static_cast<char>(std::stoi(ref.substr(k + 1, 2), nullptr, 16));
            k += 2;
          } else {
            path += ref[k];
          }
        EXPECT_TRUE(fs::exists(e.path().parent_path() / path)) << e.path() << " -> " << ref;
        ++refs;
      }
    }
    EXPECT_GT(refs, 20) << report;
  }
}

}  // namespace
