// Joined lists: the separator only between items, whatever the items and their text.
#include "base/JoinedText.h"

#include <gtest/gtest.h>

#include <string>
#include <string_view>
#include <vector>

namespace {

using spacearm::base::joined;

TEST(JoinedText, SeparatorOnlyBetweenItems) {
  EXPECT_EQ(joined(std::vector<std::string>{"a", "b", "c"}, ", "), "a, b, c");
  EXPECT_EQ(joined(std::vector<std::string>{"only"}, ", "), "only");
  EXPECT_EQ(joined(std::vector<std::string>{}, ", "), "");
}

TEST(JoinedText, EmptyItemsKeepTheirSeparators) {
  EXPECT_EQ(joined(std::vector<std::string>{"", "", ""}, ","), ",,");
  EXPECT_EQ(joined(std::vector<std::string>{"a", ""}, " or "), "a or ");
}

TEST(JoinedText, AnyKindOfText) {
  const char* words[] = {"run", "tune"};
  EXPECT_EQ(joined(words, " | "), "run | tune");
  const std::vector<std::string_view> views = {"x", "y"};
  EXPECT_EQ(joined(views, ""), "xy");
}

TEST(JoinedText, TextOfEachItem) {
  const std::vector<int> joints = {2, 3, 5};
  EXPECT_EQ(joined(joints, ", ", [](int j) { return std::to_string(j); }), "2, 3, 5");
  EXPECT_EQ(joined(joints, "; ", [](int j) { return j > 2 ? "big" : "small"; }), "small; big; big");
  EXPECT_EQ(joined(std::vector<int>{}, ", ", [](int j) { return std::to_string(j); }), "");
}

}  // namespace
