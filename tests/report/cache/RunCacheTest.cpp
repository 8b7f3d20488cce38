// The run cache: what changes a key, the checks an entry passes before it is trusted, and the
// bound on the folder.
#include "report/cache/RunCache.h"

#include <gtest/gtest.h>
#include <unistd.h>

#include <chrono>
#include <fstream>

#include "base/BuildInfo.h"
#include "base/InputFile.h"
#include "base/LoadedLibraries.h"
#include "base/Sha256.h"
#include "report/cache/RunRecord.h"
#include "scenario/EmbeddedScenarios.h"

namespace spacearm::report {
namespace {

namespace fs = std::filesystem;

fs::path freshDir(const std::string& name) {
  const fs::path d =
      fs::temp_directory_path() / ("spacearm-cache-" + name + "-" + std::to_string(::getpid()));
  fs::remove_all(d);
  fs::create_directories(d);
  return d;
}

scenario::ControllerRun smallRun(double value) {
  scenario::ControllerRun run;
  run.controller = control::ControllerKind::Pid;
  run.result.trace = sim::Trace({"t", "q2"});
  for (int i = 0; i < 100; ++i) run.result.trace.appendRow({i * 0.01, value + i});
  run.metrics = sim::RunMetrics{};
  run.verdict.verdict = sim::Verdict::Settled;
  return run;
}

TEST(RunCacheKey, ChangesWithEverythingThatMakesTheRun) {
  const scenario::Scenario base = scenario::embeddedScenario("paper-step");
  const RunCache cache(freshDir("key"), kDefaultCacheBytes, "spacearm 1.0 (commit a)");
  const std::string key = cache.keyOf(base, "pid");
  EXPECT_EQ(key.size(), 64u);
  EXPECT_EQ(cache.keyOf(base, "pid"), key);  // the same run: the same key
  EXPECT_NE(cache.keyOf(base, "fsmpid"), key);
  scenario::Scenario gain = base;
  gain.control.pid.gains.normalized.KPN += 1e-9;
  EXPECT_NE(cache.keyOf(gain, "pid"), key);
  scenario::Scenario accuracy = base;
  accuracy.run.integrator.accuracy *= 2;
  EXPECT_NE(cache.keyOf(accuracy, "pid"), key);
  scenario::Scenario wall = base;
  wall.run.max_wall_seconds = 1;
  EXPECT_NE(cache.keyOf(wall, "pid"), key);
  const RunCache other(cache.dir(), kDefaultCacheBytes, "spacearm 1.1 (commit a)");
  EXPECT_NE(other.keyOf(base, "pid"), key);
}

// The program's identity: the build's (no executable hash) and the digest of the libraries this
// process has loaded, Simbody's among them (this test runs it), each by its build-id; OSMesa's
// and LLVM's too, which the program opens only to draw (the identity opens them first).
TEST(RunCacheKey, TheProgramIsTheBuildAndItsLoadedLibraries) {
  const std::string identity_text = programIdentity();
  const std::string libraries = base::loadedLibrariesText();
  EXPECT_NE(libraries.find("libOSMesa.so"), std::string::npos) << libraries;
  EXPECT_NE(libraries.find("libLLVM"), std::string::npos) << libraries;
  EXPECT_NE(libraries.find("libSimTKsimbody.so"), std::string::npos) << libraries;
  EXPECT_NE(libraries.find("libSimTKcommon.so"), std::string::npos) << libraries;
  EXPECT_NE(libraries.find(" build-id "), std::string::npos) << libraries;
  const std::string identity = base::kBuildIdentity;
  ASSERT_EQ(identity.size(), 64u);
  EXPECT_EQ(identity_text, std::string("spacearm ") + base::kBuildVersion + " build " +
                               base::kBuildType + " identity " + identity + " libraries " +
                               base::sha256Hex(libraries));
}

TEST(RunCacheKey, ChangesWithTheUrdfText) {
  const scenario::Scenario arm = scenario::embeddedScenario("spatial-arm-step");
  ASSERT_TRUE(arm.urdf);
  const RunCache cache(freshDir("urdf"), kDefaultCacheBytes, "p");
  scenario::Scenario edited = arm;
  edited.urdf->text += "<!-- an edit -->";
  EXPECT_NE(cache.keyOf(edited, "ctc"), cache.keyOf(arm, "ctc"));
  EXPECT_NE(runKeyText(edited, "ctc", "p"), runKeyText(arm, "ctc", "p"));
}

TEST(RunCacheEntry, OnlyAWholeEntryOfItsKeyIsRead) {
  const std::string key(64, 'a');
  const std::string entry = runEntry(key, smallRun(1));
  ASSERT_TRUE(runFromEntry(entry, key));
  EXPECT_FALSE(runFromEntry(entry, std::string(64, 'b')));  // a foreign key
  EXPECT_FALSE(runFromEntry(entry.substr(0, entry.size() - 1), key));
  EXPECT_FALSE(runFromEntry(entry + "\n", key));
  EXPECT_FALSE(runFromEntry("", key));
  std::string magic = entry;
  magic[0] = 'S';
  EXPECT_FALSE(runFromEntry(magic, key));
  // Every byte flipped, one at a time: the header's checks or the payload's SHA-256 catch it.
  for (std::size_t i = 0; i < entry.size(); ++i) {
    std::string flipped = entry;
    flipped[i] = static_cast<char>(flipped[i] ^ 0x01);
    EXPECT_FALSE(runFromEntry(flipped, key)) << "byte " << i;
  }
}

TEST(RunCacheEntry, AHostilePayloadWithAMatchingHashIsRefused) {
  const std::string key(64, 'c');
  // A payload whose first count says 2^63 bytes: the hash matches, the reader still refuses.
  const std::string payload = std::string(7, '\0') + "\x80" + "fsmpid";
  const std::string entry = std::string(kRunCacheHeader) + "\nkey " + key + "\npayload " +
                            std::to_string(payload.size()) + " " + base::sha256Hex(payload) + "\n" +
                            payload;
  EXPECT_FALSE(runFromEntry(entry, key));
}

TEST(RunCache, AStoredRunIsReadBackAndADamagedOneIsAMiss) {
  RunCache cache(freshDir("store"), kDefaultCacheBytes, "p");
  const std::string key = std::string(63, '0') + "1";
  EXPECT_FALSE(cache.load(key));
  cache.store(key, smallRun(2));
  const auto hit = cache.load(key);
  ASSERT_TRUE(hit);
  EXPECT_EQ(encodeRun(*hit), encodeRun(smallRun(2)));
  const fs::path file = cache.dir() / (key + ".run");
  std::string bytes = base::readInputFile(file);
  bytes[bytes.size() / 2] ^= 0x20;
  std::ofstream(file, std::ios::binary | std::ios::trunc) << bytes;
  EXPECT_FALSE(cache.load(key));
  EXPECT_EQ(cache.hits(), 1);
  EXPECT_EQ(cache.misses(), 2);
  cache.store(key, smallRun(2));  // recomputed, overwritten
  EXPECT_TRUE(cache.load(key));
  scenario::ControllerRun failed = smallRun(3);
  failed.result.ok = false;
  cache.store(std::string(64, 'f'), failed);
  EXPECT_FALSE(fs::exists(cache.dir() / (std::string(64, 'f') + ".run")));
}

TEST(RunCache, TrimKeepsTheNewestWithinTheBound) {
  const fs::path dir = freshDir("trim");
  const std::size_t entry_size = runEntry(std::string(64, '0'), smallRun(0)).size();
  // Room for three entries and a half.
  RunCache cache(dir, entry_size * 7 / 2, "p");
  const auto now = fs::file_time_type::clock::now();
  std::vector<std::string> keys;
  for (int i = 0; i < 6; ++i) {
    keys.push_back(std::string(63, '0') + static_cast<char>('a' + i));
    cache.store(keys.back(), smallRun(i));
    // Entry i is 6 - i hours old: entry 0 the oldest.
    fs::last_write_time(dir / (keys.back() + ".run"), now - std::chrono::hours(6 - i));
  }
  ASSERT_TRUE(cache.load(keys[0]));  // a hit makes entry 0 the newest
  fs::path temporary = dir / ("." + keys[1] + ".run.tmp-1-1");
  std::ofstream(temporary) << "left by a killed run";
  fs::last_write_time(temporary, now - std::chrono::hours(2));
  cache.trim();
  std::uintmax_t total = 0;
  for (const auto& e : fs::directory_iterator(dir)) total += e.file_size();
  EXPECT_LE(total, entry_size * 7 / 2);
  EXPECT_FALSE(fs::exists(temporary));
  for (int i : {1, 2, 3}) {
    EXPECT_FALSE(fs::exists(dir / (keys[i] + ".run"))) << i;
  }
  for (int i : {0, 4, 5}) {
    EXPECT_TRUE(fs::exists(dir / (keys[i] + ".run"))) << i;
  }
}

TEST(RunCache, TheDefaultFolderFollowsXdgThenHome) {
  const char* xdg = std::getenv("XDG_CACHE_HOME");
  const std::string saved = xdg ? xdg : "";
  const std::string home = std::getenv("HOME") ? std::getenv("HOME") : "";
  ::setenv("XDG_CACHE_HOME", "/x/cache", 1);
  EXPECT_EQ(defaultCacheDir(), fs::path("/x/cache/spacearm"));
  ::setenv("XDG_CACHE_HOME", "relative", 1);  // not absolute: ignored, as the spec says
  ::setenv("HOME", "/home/u", 1);
  EXPECT_EQ(defaultCacheDir(), fs::path("/home/u/.cache/spacearm"));
  ::setenv("HOME", home.c_str(), 1);
  if (xdg)
    ::setenv("XDG_CACHE_HOME", saved.c_str(), 1);
  else
    ::unsetenv("XDG_CACHE_HOME");
}

}  // namespace
}  // namespace spacearm::report
