// What compare prints and pages: counts in the number their noun takes ("1 run", "2 runs").
#include "compare/CompareOutput.h"

#include <gtest/gtest.h>

namespace spacearm::compare {
namespace {

TEST(CompareOutput, CountsTakeTheRightNumber) {
  EXPECT_EQ(countOf(0, "run", "runs"), "0 runs");
  EXPECT_EQ(countOf(1, "run", "runs"), "1 run");
  EXPECT_EQ(countOf(2, "image", "images"), "2 images");
  Comparison c;
  c.baseline = "a";
  c.changed = "b";
  c.kind = "report";
  c.runs_compared = 1;
  c.metrics_compared = 1;
  c.columns_compared = 2;
  c.claims_compared = 1;
  c.images_compared = 0;
  const std::string text = comparisonText(c);
  EXPECT_NE(text.find("(1 run, 1 metric, 2 trace columns, 1 claim, 0 images compared)"),
            std::string::npos)
      << text;
  std::string page;
  for (const auto& [path, content] : comparisonFiles(c))
    if (path == "index.html") page = content;
  EXPECT_NE(page.find(" 1 run, 1 metric, 2 trace columns, 1 claim, 0 images compared;"),
            std::string::npos);
  EXPECT_EQ(page.find("1 runs"), std::string::npos);
}

}  // namespace
}  // namespace spacearm::compare
