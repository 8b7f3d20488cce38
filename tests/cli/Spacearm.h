// Shared by the CLI tests: run the real executable, read what it wrote.
#pragma once

#include <sys/wait.h>
#include <unistd.h>

#include <array>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <map>
#include <sstream>
#include <string>

namespace spacearm::testing {

struct Result {
  int status;       // the exit status (-1 when killed by a signal)
  std::string out;  // stdout and stderr together
};

// Runs `spacearm ARGS` (in `cwd` when given, with `env` assignments such as "HOME=/x" before it).
inline Result spacearm(const std::string& args, const std::filesystem::path& cwd = {},
                       const std::string& env = "") {
  const std::string cmd = (cwd.empty() ? std::string() : "cd '" + cwd.string() + "' && ") + env +
                          (env.empty() ? "" : " ") + std::string(SPACEARM_EXE) + " " + args +
                          " 2>&1";
  FILE* p = popen(cmd.c_str(), "r");
  std::string out;
  std::array<char, 4096> buf;
  std::size_t n;
  while ((n = fread(buf.data(), 1, buf.size(), p)) > 0) out.append(buf.data(), n);
  const int status = pclose(p);
  return {WIFEXITED(status) ? WEXITSTATUS(status) : -1, out};
}

inline bool has(const Result& r, const std::string& text) {
  return r.out.find(text) != std::string::npos;
}

// A new empty folder of this test process's own under the temporary folder.
inline std::filesystem::path freshDir(const std::string& prefix, const std::string& name) {
  const std::filesystem::path d = std::filesystem::temp_directory_path() /
                                  (prefix + "-" + name + "-" + std::to_string(::getpid()));
  std::filesystem::remove_all(d);
  std::filesystem::create_directories(d);
  return d;
}

// Every regular file and symbolic link under root, by relative path, with its content.
inline std::map<std::string, std::string> treeOf(const std::filesystem::path& root) {
  std::map<std::string, std::string> files;
  for (const auto& e : std::filesystem::recursive_directory_iterator(root)) {
    const std::string rel = std::filesystem::relative(e.path(), root).string();
    if (e.is_symlink())
      files[rel] = "-> " + std::filesystem::read_symlink(e.path()).string();
    else if (e.is_regular_file()) {
      std::ifstream in(e.path(), std::ios::binary);
      std::stringstream s;
      s << in.rdbuf();
      files[rel] = s.str();
    } else if (e.is_directory()) {
      files[rel + "/"] = "";
    }
  }
  return files;
}

inline std::string readFile(const std::filesystem::path& p) {
  std::ifstream in(p, std::ios::binary);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

}  // namespace spacearm::testing
