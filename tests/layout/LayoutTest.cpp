// The source tree's shape (docs/architecture.md): includes point down the layers and form no
// cycle, no source file is over 600 lines and no function over 80.
#include <gtest/gtest.h>

#include <algorithm>
#include <array>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <map>
#include <memory>
#include <regex>
#include <set>
#include <sstream>
#include <string>
#include <vector>

namespace spacearm::layout {
namespace {

namespace fs = std::filesystem;

// The layers, lowest first: a file of one may include its own layer's headers and those of the
// layers before it. graphics needs base alone, but sits here as report and compare use it.
const std::vector<std::string> kLayers = {"base",     "model",  "plant", "control", "sim",
                                          "scenario", "sweep",  "tune",  "study",   "graphics",
                                          "compare",  "report", "cli"};

// Longer functions, each with its reason.
const std::map<std::string, std::string> kLongFunctionsAllowed = {
    {"extendedTicks",
     "the tick search of Talbot, Lin and Hanrahan (2010): one loop nest over its four scores, "
     "read best against the paper's pseudo-code"},
};

constexpr int kMaxFileLines = 600;
constexpr int kMaxFunctionLines = 80;

fs::path sourceDir() {
  return fs::path(SPACEARM_SOURCE_DIR) / "src";
}

std::vector<fs::path> sourceFiles() {
  std::vector<fs::path> files;
  for (const auto& e : fs::recursive_directory_iterator(sourceDir())) {
    const auto ext = e.path().extension();
    if (e.is_regular_file() && (ext == ".h" || ext == ".cpp")) files.push_back(e.path());
  }
  std::sort(files.begin(), files.end());
  return files;
}

std::string layerOf(const fs::path& file) {
  return fs::relative(file, sourceDir()).begin()->string();
}

int rank(const std::string& layer) {
  const auto it = std::find(kLayers.begin(), kLayers.end(), layer);
  return it == kLayers.end() ? -1 : static_cast<int>(it - kLayers.begin());
}

// The quoted includes of a file, as written.
std::vector<std::string> includesOf(const fs::path& file) {
  static const std::regex include(R"(^\s*#\s*include\s+"([^"]+)\")");
  std::ifstream in(file);
  std::vector<std::string> out;
  std::smatch m;
  for (std::string line; std::getline(in, line);)
    if (std::regex_search(line, m, include)) out.push_back(m[1]);
  return out;
}

TEST(Layout, EveryFolderOfSrcIsALayer) {
  for (const auto& e : fs::directory_iterator(sourceDir())) {
    if (e.is_directory()) {
      EXPECT_GE(rank(e.path().filename().string()), 0)
          << e.path().filename() << " is not in the layers' order";
    }
  }
}

TEST(Layout, IncludesPointDownTheLayers) {
  int checked = 0;
  for (const auto& file : sourceFiles()) {
    const std::string layer = layerOf(file);
    for (const auto& inc : includesOf(file)) {
      const std::string rel = fs::relative(file, sourceDir()).string();
      EXPECT_EQ(inc.find(".."), std::string::npos) << rel << " includes \"" << inc << "\"";
      const auto slash = inc.find('/');
      if (slash == std::string::npos) continue;  // a generated or same-folder header
      const std::string target = inc.substr(0, slash);
      ASSERT_GE(rank(target), 0) << rel << " includes \"" << inc << "\" outside the layers";
      EXPECT_LE(rank(target), rank(layer))
          << rel << " (" << layer << ") includes \"" << inc << "\", a higher layer";
      ++checked;
    }
  }
  EXPECT_GT(checked, 500);  // the includes were found at all
}

// Depth-first over the headers' includes; a header met again on the current path closes a cycle.
bool findCycle(const std::string& h, const std::map<std::string, std::vector<std::string>>& graph,
               std::map<std::string, int>& state, std::vector<std::string>& path) {
  state[h] = 1;
  path.push_back(h);
  const auto it = graph.find(h);
  if (it != graph.end())
    for (const auto& next : it->second) {
      if (state[next] == 1) {
        path.push_back(next);
        return true;
      }
      if (state[next] == 0 && findCycle(next, graph, state, path)) return true;
    }
  path.pop_back();
  state[h] = 2;
  return false;
}

TEST(Layout, HeadersIncludeEachOtherWithoutCycles) {
  std::map<std::string, std::vector<std::string>> graph;
  for (const auto& file : sourceFiles()) {
    if (file.extension() != ".h") continue;
    const std::string rel = fs::relative(file, sourceDir()).string();
    for (const auto& inc : includesOf(file))
      if (fs::exists(sourceDir() / inc)) graph[rel].push_back(inc);
  }
  ASSERT_GT(graph.size(), 100u);
  std::map<std::string, int> state;
  for (const auto& [h, _] : graph) {
    std::vector<std::string> path;
    if (state[h] == 0 && findCycle(h, graph, state, path)) {
      std::string shown;
      for (const auto& p : path) shown += (shown.empty() ? "" : " -> ") + p;
      ADD_FAILURE() << "an include cycle: " << shown;
    }
  }
}

TEST(Layout, NoSourceFileIsOverSixHundredLines) {
  for (const auto& file : sourceFiles()) {
    std::ifstream in(file);
    const auto lines = std::count(std::istreambuf_iterator<char>(in), {}, '\n');
    EXPECT_LE(lines, kMaxFileLines) << fs::relative(file, sourceDir()) << ": " << lines << " lines";
  }
}

// Universal Ctags gives every function's first and last line.
TEST(Layout, NoFunctionIsOverEightyLines) {
  const std::string command =
      "ctags -R --languages=C++ --kinds-C++=f --fields=+ne --extras=-F "
      "-o - '" +
      sourceDir().string() + "' 2>/dev/null";
  std::unique_ptr<FILE, int (*)(FILE*)> pipe(popen(command.c_str(), "r"), pclose);
  ASSERT_TRUE(pipe) << "cannot run ctags (Debian's universal-ctags)";
  std::string out;
  std::array<char, 4096> buf{};
  for (std::size_t n; (n = std::fread(buf.data(), 1, buf.size(), pipe.get())) > 0;)
    out.append(buf.data(), n);
  std::istringstream lines(out);
  int functions = 0;
  for (std::string line; std::getline(lines, line);) {
    std::vector<std::string> fields;
    std::istringstream split(line);
    for (std::string f; std::getline(split, f, '\t');) fields.push_back(f);
    if (fields.size() < 4) continue;
    long first = 0, last = 0;
    for (const auto& f : fields) {
      if (f.rfind("line:", 0) == 0) first = std::stol(f.substr(5));
      if (f.rfind("end:", 0) == 0) last = std::stol(f.substr(4));
    }
    if (first == 0 || last == 0) continue;
    ++functions;
    const std::string& name = fields[0];
    if (kLongFunctionsAllowed.count(name)) continue;
    EXPECT_LE(last - first + 1, kMaxFunctionLines)
        << fs::relative(fields[1], sourceDir()).string() << ":" << first << ": " << name << " is "
        << last - first + 1 << " lines";
  }
  EXPECT_GT(functions, 1000);  // ctags ran and read the tree
}

}  // namespace
}  // namespace spacearm::layout
