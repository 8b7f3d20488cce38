// `spacearm report` with its run cache: a warm report, and one whose entries (runs and drawings)
// were damaged, are byte for byte the report without the cache; a case changed redraws its own
// parts alone; the default folder follows XDG_CACHE_HOME.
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

std::vector<fs::path> entriesIn(const fs::path& cache, const std::string& kind = ".run") {
  std::vector<fs::path> entries;
  for (const auto& e : fs::directory_iterator(cache))
    if (e.path().extension() == kind) entries.push_back(e.path());
  std::sort(entries.begin(), entries.end());
  return entries;
}

std::string cacheLine(int hits, int runs = kRuns) {
  return ": " + std::to_string(hits) + " of " + std::to_string(runs) + " runs read from it";
}

std::string drawingsLine(std::size_t hits, std::size_t drawings) {
  return ", " + std::to_string(hits) + " of " + std::to_string(drawings) + " drawings";
}

// The figures under a folder (each is a PNG, an SVG and a PDF): counted by their SVGs.
std::size_t figuresUnder(const fs::path& dir) {
  std::size_t n = 0;
  for (const auto& e : fs::recursive_directory_iterator(dir))
    n += e.path().extension() == ".svg" ? 1 : 0;
  return n;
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
  // Every figure of the report and the case's frames, one entry each.
  const std::vector<fs::path> drawn = entriesIn(cache, ".drawn");
  ASSERT_EQ(drawn.size(), figuresUnder(dir / "none") + 1);
  EXPECT_TRUE(has(cold, drawingsLine(0, drawn.size()))) << cold.out;
  const Result warm = report(dir / "warm", "--cache '" + cache.string() + "'");
  ASSERT_EQ(warm.status, 0) << warm.out;
  EXPECT_TRUE(has(warm, cacheLine(kRuns) + drawingsLine(drawn.size(), drawn.size()))) << warm.out;

  // Four of the five entries damaged: a flipped byte, a cut, another kind of file, and another
  // run's entry under this one's name.
  std::string flipped = readFile(entries[0]);
  flipped[flipped.size() - 9] ^= 0x04;
  writeBytes(entries[0], flipped);
  const std::string whole = readFile(entries[1]);
  writeBytes(entries[1], whole.substr(0, whole.size() / 2));
  writeBytes(entries[2], "spacearm staging 1\n" + readFile(entries[2]).substr(21));
  writeBytes(entries[3], readFile(entries[4]));
  // And two drawings: a flipped byte in the files' bytes, and another drawing's entry.
  std::string drawing = readFile(drawn[0]);
  drawing[drawing.size() / 2] ^= 0x10;
  writeBytes(drawn[0], drawing);
  writeBytes(drawn[1], readFile(drawn[2]));
  const Result damaged = report(dir / "damaged", "--cache '" + cache.string() + "'");
  ASSERT_EQ(damaged.status, 0) << damaged.out;
  EXPECT_TRUE(has(damaged, cacheLine(1) + drawingsLine(drawn.size() - 2, drawn.size())))
      << damaged.out;
  const Result again = report(dir / "again", "--cache '" + cache.string() + "'");
  // The damaged ones were rewritten.
  EXPECT_TRUE(has(again, cacheLine(kRuns) + drawingsLine(drawn.size(), drawn.size()))) << again.out;

  const auto expected = treeOf(dir / "none");
  for (const char* other : {"cold", "warm", "damaged", "again"}) {
    EXPECT_TRUE(treeOf(dir / other) == expected) << other << " differs from the uncached report";
  }
  fs::remove_all(dir);
}

// The short case twice, the second renamed and then with one of pid's gains changed: its runs
// and its parts are made again (the comparison's too, drawn from every run); the first case's,
// the model section's and the fuzzy section's (the first case's constants) are read.
TEST(ReportCache, AChangedCaseRedrawsItsOwnPartsAlone) {
  const fs::path dir = freshDir("report-cache", "changed");
  const fs::path cache = dir / "cache";
  std::string second = readFile(kCase);
  const std::string name = "name = \"short-case\"";
  ASSERT_NE(second.find(name), std::string::npos);
  second.replace(second.find(name), name.size(), "name = \"short-other\"");
  writeBytes(dir / "other.toml", second);
  writeBytes(dir / "changed.toml", second + "[control.pid]\nKPN = 0.6\n");
  const auto twoCases = [&](const std::string& other, const std::string& out,
                            const std::string& cache_option) {
    return spacearm("report '" + kCase + "' '" + (dir / other).string() +
                    "' --no-animation --jobs 2 --out '" + (dir / out).string() + "' " +
                    cache_option);
  };
  const std::string with_cache = "--cache '" + cache.string() + "'";
  const Result cold = twoCases("other.toml", "cold", with_cache);
  ASSERT_EQ(cold.status, 0) << cold.out;
  const std::size_t drawings = entriesIn(cache, ".drawn").size();
  ASSERT_EQ(drawings, figuresUnder(dir / "cold") + 2);  // and the two cases' frames
  const Result changed = twoCases("changed.toml", "changed", with_cache);
  ASSERT_EQ(changed.status, 0) << changed.out;
  const std::size_t redrawn = figuresUnder(dir / "changed" / "short-other") + 1 +
                              figuresUnder(dir / "changed" / "comparison");
  ASSERT_GT(redrawn, 1u);
  EXPECT_TRUE(
      has(changed, cacheLine(kRuns, kRuns + 2) + drawingsLine(drawings - redrawn, drawings)))
      << changed.out;
  const Result none = twoCases("changed.toml", "none", "--no-cache");
  ASSERT_EQ(none.status, 0) << none.out;
  EXPECT_TRUE(treeOf(dir / "changed") == treeOf(dir / "none"));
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
