// Writing a whole file with every step checked: a full disk, a quota or an I/O error is an
// error with the OS's reason, never a short file taken for a whole one.
#pragma once

#include <filesystem>
#include <string_view>

namespace spacearm::base {

enum class Durability {
  kClosed,  // write(2) and close(2) checked: enough against a killed process
  kSynced,  // fsync(2) too: what a commit relies on (a marker, a journal) survives a crash
};

// Creates or truncates `path` and writes `bytes` into it. Throws std::runtime_error "cannot
// write SHOWN: REASON" (e.g. "No space left on device"; SHOWN is `shown`, or `path` when that
// is empty: the file a temporary stands for); the partial file is removed then.
void writeWholeFile(const std::filesystem::path& path, std::string_view bytes,
                    Durability durability = Durability::kClosed,
                    const std::filesystem::path& shown = {});

// fsync(2) of a folder, so that the renames in it survive a crash; throws as above.
void syncFolder(const std::filesystem::path& dir);

}  // namespace spacearm::base
