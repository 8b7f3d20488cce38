// The loaded libraries: those base uses are listed, each by the build-id readelf reads.
#include "base/LoadedLibraries.h"

#include <gtest/gtest.h>

#include <array>
#include <cstdio>
#include <memory>
#include <regex>
#include <string>

namespace spacearm::base {
namespace {

// The build-id readelf prints for a file ("Build ID: HEX"), or "" when it has none.
std::string readelfBuildId(const std::string& path) {
  const std::string command = "readelf -n '" + path + "' 2>/dev/null";
  std::unique_ptr<FILE, int (*)(FILE*)> pipe(popen(command.c_str(), "r"), pclose);
  if (!pipe) return "";
  std::string out;
  std::array<char, 4096> buffer{};
  while (std::fgets(buffer.data(), buffer.size(), pipe.get())) out += buffer.data();
  std::smatch m;
  return std::regex_search(out, m, std::regex("Build ID: ([0-9a-f]+)")) ? m[1].str() : "";
}

const LoadedLibrary* find(const std::vector<LoadedLibrary>& libs, const std::string& part) {
  for (const LoadedLibrary& lib : libs)
    if (lib.path.find(part) != std::string::npos) return &lib;
  return nullptr;
}

TEST(LoadedLibraries, TheLinkedLibrariesAreThereWithTheirFilesBuildIds) {
  const std::vector<LoadedLibrary> libs = loadedLibraries();
  for (const char* name : {"libcrypto.so", "libstdc++.so", "libc.so"}) {
    const LoadedLibrary* lib = find(libs, name);
    ASSERT_NE(lib, nullptr) << name;
    const std::string expected = readelfBuildId(lib->path);
    ASSERT_FALSE(expected.empty()) << "readelf found no build-id in " << lib->path;
    EXPECT_EQ(lib->id, "build-id " + expected) << lib->path;
  }
  for (const LoadedLibrary& lib : libs) {
    EXPECT_FALSE(lib.path.empty());
    EXPECT_TRUE(lib.id.rfind("build-id ", 0) == 0 || lib.id.rfind("sha256 ", 0) == 0)
        << lib.path << ": " << lib.id;
  }
}

TEST(LoadedLibraries, TheTextListsEachLibraryOnALine) {
  std::string expected;
  for (const LoadedLibrary& lib : loadedLibraries()) expected += lib.path + " " + lib.id + "\n";
  EXPECT_EQ(loadedLibrariesText(), expected);
  EXPECT_NE(expected.find("libcrypto.so"), std::string::npos);
}

}  // namespace
}  // namespace spacearm::base
