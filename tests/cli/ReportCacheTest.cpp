// `spacearm report` with its run cache: a warm report, and one whose entries were damaged, are
// byte for byte the report without the cache; the default folder follows XDG_CACHE_HOME.
#include <gtest/gtest.h>

#include <algorithm>
#include <vector>

#include "cli/Spacearm.h"

namespace spacearm::testing {
namespace {

namespace fs = std::filesystem;

const std::string kCase = std::string(SPACEARM_SOURCE_DIR) + "/tests/cli/short-case.toml";
// The short case (two controllers) and the model section's three verification runs.
constexpr int kRuns = 5;

std::vector<fs::path> entriesIn(const fs::path& cache) {
  std::vector<fs::path> entries;
  for (const auto& e : fs::directory_iterator(cache))
    if (e.path().extension() == ".run") entries.push_back(e.path());
  std::sort(entries.begin(), entries.end());
  return entries;
}

std::string cacheLine(int hits) {
  return ": " + std::to_string(hits) + " of " + std::to_string(kRuns) + " runs read from it";
}

Result report(const fs::path& out, const std::string& cache_option) {
  return spacearm("report '" + kCase + "' --no-animation --jobs 2 --out '" + out.string() + "' " +
                  cache_option);
}

void writeBytes(const fs::path& p, const std::string& bytes) {
  std::ofstream(p, std::ios::binary | std::ios::trunc) << bytes;
}

TEST(ReportCache, WarmAndDamagedCachesMakeTheSameReportAsNone) {
  const fs::path dir = freshDir("report-cache", "same");
  const fs::path cache = dir / "cache";
  const Result none = report(dir / "none", "--no-cache");
  ASSERT_EQ(none.status, 0) << none.out;
  EXPECT_FALSE(has(none, "run cache"));
  const Result cold = report(dir / "cold", "--cache '" + cache.string() + "'");
  ASSERT_EQ(cold.status, 0) << cold.out;
  EXPECT_TRUE(has(cold, cacheLine(0))) << cold.out;
  std::vector<fs::path> entries = entriesIn(cache);
  ASSERT_EQ(entries.size(), static_cast<std::size_t>(kRuns));
  const Result warm = report(dir / "warm", "--cache '" + cache.string() + "'");
  ASSERT_EQ(warm.status, 0) << warm.out;
  EXPECT_TRUE(has(warm, cacheLine(kRuns))) << warm.out;

  // Four of the five entries damaged: a flipped byte, a cut, another kind of file, and another
  // run's entry under this one's name.
  std::string flipped = readFile(entries[0]);
  flipped[flipped.size() - 9] ^= 0x04;
  writeBytes(entries[0], flipped);
  const std::string whole = readFile(entries[1]);
  writeBytes(entries[1], whole.substr(0, whole.size() / 2));
  writeBytes(entries[2], "spacearm staging 1\n" + readFile(entries[2]).substr(21));
  writeBytes(entries[3], readFile(entries[4]));
  const Result damaged = report(dir / "damaged", "--cache '" + cache.string() + "'");
  ASSERT_EQ(damaged.status, 0) << damaged.out;
  EXPECT_TRUE(has(damaged, cacheLine(1))) << damaged.out;
  const Result again = report(dir / "again", "--cache '" + cache.string() + "'");
  EXPECT_TRUE(has(again, cacheLine(kRuns))) << again.out;  // the damaged ones were rewritten

  const auto expected = treeOf(dir / "none");
  for (const char* other : {"cold", "warm", "damaged", "again"}) {
    EXPECT_TRUE(treeOf(dir / other) == expected) << other << " differs from the uncached report";
  }
  fs::remove_all(dir);
}

TEST(ReportCache, TheDefaultFolderIsUnderXdgCacheHomeAndNoCacheWritesNone) {
  const fs::path dir = freshDir("report-cache", "xdg");
  const std::string env = "SPACEARM_NO_CACHE= XDG_CACHE_HOME='" + (dir / "xdg").string() + "'";
  const Result first = spacearm(
      "report '" + kCase + "' --no-model-section --only pages --out '" + (dir / "a").string() + "'",
      {}, env);
  ASSERT_EQ(first.status, 0) << first.out;
  EXPECT_EQ(entriesIn(dir / "xdg" / "spacearm").size(), 2u);
  const Result off =
      spacearm("report '" + kCase + "' --no-model-section --only pages --no-cache --out '" +
                   (dir / "b").string() + "'",
               {}, "SPACEARM_NO_CACHE= XDG_CACHE_HOME='" + (dir / "other").string() + "'");
  ASSERT_EQ(off.status, 0) << off.out;
  EXPECT_FALSE(fs::exists(dir / "other"));
  // The tests' own setting: no cache unless --cache names one.
  const Result tests = spacearm(
      "report '" + kCase + "' --no-model-section --only pages --out '" + (dir / "c").string() + "'",
      {}, "SPACEARM_NO_CACHE=1 XDG_CACHE_HOME='" + (dir / "other").string() + "'");
  ASSERT_EQ(tests.status, 0) << tests.out;
  EXPECT_FALSE(fs::exists(dir / "other"));
  fs::remove_all(dir);
}

}  // namespace
}  // namespace spacearm::testing
