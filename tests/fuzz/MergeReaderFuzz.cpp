// libFuzzer target: the SQLite reader of `spacearm merge` on arbitrary bytes, written to a file
// and opened as merge opens a part (docs/sanitizers.md); what it reads is sorted and written as
// CSV, as merge would. A SweepError naming the file is the answer to bad input. SQLite itself is
// Debian's build (not instrumented): coverage comes from the reader's checks.
#include <unistd.h>

#include <cstddef>
#include <cstdint>
#include <cstdio>
#include <filesystem>
#include <string>

#include "sweep/SweepCsv.h"
#include "sweep/SweepDatabase.h"

namespace {

const std::filesystem::path& scratch() {
  static const std::filesystem::path p =
      std::filesystem::temp_directory_path() /
      ("spacearm-merge-fuzz-" + std::to_string(::getpid()) + ".sqlite");
  return p;
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  namespace sw = spacearm::sweep;
  {
    std::FILE* f = std::fopen(scratch().c_str(), "wb");
    if (!f) __builtin_trap();
    if (size > 0 && std::fwrite(data, 1, size, f) != size) __builtin_trap();
    std::fclose(f);
  }
  try {
    sw::SweepData d = sw::readSweepDatabase(scratch());
    sw::sortRows(d);
    (void)sw::runsCsv(d);
  } catch (const sw::SweepError&) {
  }
  std::remove(scratch().c_str());
  return 0;
}
