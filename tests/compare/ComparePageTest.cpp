// The compare page of a comparison with hostile names: every name escaped, every difference a
// row of the page.
#include <gtest/gtest.h>

#include <string>

#include "compare/CompareOutput.h"
#include "compare/ComparePageView.h"

namespace spacearm::compare {
namespace {

// What a name becomes in the page's HTML (kainjow's escaping of {{ }}).
std::string escapedHtml(const std::string& s) {
  std::string out;
  for (char ch : s) {
    if (ch == '&')
      out += "&amp;";
    else if (ch == '<')
      out += "&lt;";
    else if (ch == '>')
      out += "&gt;";
    else if (ch == '"')
      out += "&quot;";
    else if (ch == '\'')
      out += "&apos;";
    else
      out += ch;
  }
  return out;
}

std::size_t occurrences(const std::string& text, const std::string& what) {
  std::size_t n = 0;
  for (auto at = text.find(what); at != std::string::npos; at = text.find(what, at + what.size()))
    ++n;
  return n;
}

const std::string kScript = "<script>alert(\"x\")</script>";

// A comparison whose every name is hostile: markup, quotes, ampersands, mustache tags.
Comparison hostileComparison() {
  Comparison c;
  c.baseline = "base " + kScript + " & 'co'";
  c.changed = "new\" onload=\"alert(1)";
  c.kind = "report";
  for (int i = 0; i < 3; ++i)
    c.metrics.push_back({"case<" + std::to_string(i) + ">/pid", "joints.2.iae & \"more\"", 1.0 + i,
                         2.0 + i, Tolerance{1e-6, 1e-9}});
  c.metrics.push_back({"case/pid", "status", "ok", kScript, Tolerance{}});
  for (int i = 0; i < 2; ++i)
    c.columns.push_back({"run'" + std::to_string(i), "q2<b>", 0.5, 1.25, 3.0, Tolerance{}});
  c.grids.push_back({"grid & <i>run</i>", 100, 90, 80});
  c.claims.push_back({"The claim " + kScript, "holds", "does not hold", "e < 1e-6", "e > 1"});
  c.claims.push_back({"{{{style}}} {{> table}}", "holds with caveat", "", "a & b", ""});
  ImageChange moved;
  moved.path = "case/<fig> \"8\".png";
  moved.baseline_width = moved.changed_width = 4;
  moved.baseline_height = moved.changed_height = 3;
  moved.differing_pixels = 2;
  moved.differing_share = 2.0 / 12;
  ImageChange resized = moved;
  resized.path = "frames/a&b.png";
  resized.changed_width = 8;
  c.images = {moved, resized};
  c.one_sided.push_back({"case", "only-" + kScript, true});
  c.one_sided.push_back({"run", "x/'y'", false});
  c.runs_compared = 2;
  return c;
}

TEST(ComparePage, HostileNamesAreEscapedAndEveryDifferenceIsARow) {
  const Comparison c = hostileComparison();
  const ComparePageView view = comparePageView(c);
  const std::string page = comparePage(view);

  // No markup of a name gets through: the page has no script, no added attribute.
  EXPECT_EQ(page.find("<script"), std::string::npos);
  EXPECT_EQ(page.find("onload=\""), std::string::npos);
  EXPECT_EQ(page.find("<fig>"), std::string::npos);
  EXPECT_EQ(page.find("<i>run</i>"), std::string::npos);
  for (const std::string& name :
       {c.baseline, c.changed, c.metrics[0].run, c.metrics[0].metric, c.columns[1].run,
        c.columns[0].column, c.grids[0].run, c.claims[0].claim, c.claims[1].claim,
        c.claims[1].baseline_evidence, c.images[0].path, c.images[1].path, c.one_sided[0].name,
        c.one_sided[1].name, kScript}) {
    EXPECT_EQ(page.find(name), std::string::npos) << name;
    EXPECT_NE(page.find(escapedHtml(name)), std::string::npos) << escapedHtml(name);
  }
  // A mustache tag in a name is text, not a template.
  EXPECT_NE(page.find("{{{style}}} {{&gt; table}}"), std::string::npos);

  // Every difference of the comparison, and nothing else, is a row of the page.
  const std::size_t rows = c.metrics.size() + c.columns.size() + c.grids.size() + c.claims.size() +
                           c.images.size() + c.one_sided.size();
  EXPECT_EQ(view.differences(), rows);
  const std::size_t table_rows = occurrences(page, "<tr>") - occurrences(page, "<thead><tr>");
  EXPECT_EQ(table_rows, rows - c.images.size());
  EXPECT_EQ(occurrences(page, "<td class=\"status\">"), c.metrics.size() + c.columns.size());
  EXPECT_EQ(occurrences(page, "<h3><code>"), c.images.size());
  std::size_t pictures = 0;
  for (const auto& m : c.images) pictures += m.resized() ? 2 : 3;
  EXPECT_EQ(occurrences(page, "<figure>"), pictures);
  for (std::size_t i = 0; i < c.images.size(); ++i)
    EXPECT_NE(page.find("src=\"" + imageFiles(i, c.images[i].path).baseline + "\""),
              std::string::npos);
  EXPECT_NE(page.find("<span class=\"badge fails\">moved</span>"), std::string::npos);
  EXPECT_NE(page.find("<span class=\"badge fails\">does not hold</span>"), std::string::npos);
  EXPECT_NE(page.find("<span class=\"badge fails\">resized</span>"), std::string::npos);
}

TEST(ComparePage, NothingMovedIsSaidAndNoSectionIsShown) {
  Comparison c;
  c.baseline = "a";
  c.changed = "b";
  c.kind = "run output";
  const std::string page = comparePage(comparePageView(c));
  EXPECT_NE(page.find("<span class=\"badge holds\">within tolerance</span>"), std::string::npos);
  EXPECT_NE(page.find("Nothing moved beyond tolerance."), std::string::npos);
  EXPECT_EQ(page.find("<section"), std::string::npos);
  EXPECT_EQ(page.find("<nav"), std::string::npos);
  EXPECT_NE(page.find("<style>"), std::string::npos);  // self-contained
}

}  // namespace
}  // namespace spacearm::compare
