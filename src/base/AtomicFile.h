// Writing report files safely: a reader (or a crash) sees the old file or the new one, whole.
#pragma once

#include <filesystem>
#include <string_view>

namespace spacearm::base {

// Writes bytes to path through a temporary file in the same folder (which must exist) and a
// rename over path. Throws std::runtime_error naming the file on failure; the temporary is
// removed then and an earlier file at path is left as it was.
void writeFileAtomic(const std::filesystem::path& path, std::string_view bytes);

}  // namespace spacearm::base
