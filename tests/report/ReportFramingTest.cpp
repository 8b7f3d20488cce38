// The index's framing, end to end: the paper's report keeps its sections; a study of a user's
// arm opens with its systems, takes its title from the cases and leaves the paper's sections
// out; every section option leaves the contents list matching the sections; every link of every
// page resolves.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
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

// Every href and src of every page names a file of the report (percent-encoding undone).
TEST(ReportFraming, EveryLinkOfEveryPageResolves) {
  for (const char* report : {"paper", "study", "study-no-model", "study-paper"}) {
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
