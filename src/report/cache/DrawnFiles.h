// A drawn part's files as the cache keeps them: each file's name and bytes (docs/run-cache.md).
#pragma once

#include <optional>
#include <string>
#include <string_view>
#include <vector>

namespace spacearm::report {

// One file a part wrote: its name in the part's folder (a plain file name) and its bytes.
struct DrawnFile {
  std::string name;
  std::string bytes;
};

// The files as a payload: "files N\n", then per file "file LENGTH NAME\n" and its bytes.
std::string encodeDrawnFiles(const std::vector<DrawnFile>& files);
// The files of a payload; none when it is not one, or a name is not a plain file name.
std::optional<std::vector<DrawnFile>> decodeDrawnFiles(std::string_view payload);

}  // namespace spacearm::report
