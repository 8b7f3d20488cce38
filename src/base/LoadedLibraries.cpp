// The loaded shared libraries through dl_iterate_phdr, each with its GNU build-id.
#include "base/LoadedLibraries.h"

#include <elf.h>
#include <link.h>

#include <cstdint>
#include <cstring>
#include <exception>

#include "base/Sha256.h"

namespace spacearm::base {
namespace {

std::string hex(const unsigned char* bytes, std::size_t n) {
  static const char* const digits = "0123456789abcdef";
  std::string s;
  for (std::size_t i = 0; i < n; ++i) {
    s += digits[bytes[i] >> 4];
    s += digits[bytes[i] & 15];
  }
  return s;
}

// The NT_GNU_BUILD_ID note among the object's PT_NOTE segments, or "" when it has none.
std::string buildId(const dl_phdr_info& info) {
  for (int i = 0; i < info.dlpi_phnum; ++i) {
    const ElfW(Phdr)& ph = info.dlpi_phdr[i];
    if (ph.p_type != PT_NOTE) continue;
    const auto* p = reinterpret_cast<const unsigned char*>(info.dlpi_addr + ph.p_vaddr);
    std::size_t left = ph.p_memsz;
    while (left >= sizeof(ElfW(Nhdr))) {
      ElfW(Nhdr) note;
      std::memcpy(&note, p, sizeof note);
      const std::size_t name_size = (note.n_namesz + 3u) & ~std::size_t{3};
      const std::size_t desc_size = (note.n_descsz + 3u) & ~std::size_t{3};
      const std::size_t whole = sizeof note + name_size + desc_size;
      if (whole > left) break;
      const unsigned char* name = p + sizeof note;
      if (note.n_type == NT_GNU_BUILD_ID && note.n_namesz == 4 && std::memcmp(name, "GNU", 4) == 0)
        return hex(name + name_size, note.n_descsz);
      p += whole;
      left -= whole;
    }
  }
  return "";
}

int visit(dl_phdr_info* info, std::size_t, void* data) {
  auto& out = *static_cast<std::vector<LoadedLibrary>*>(data);
  const std::string path = info->dlpi_name ? info->dlpi_name : "";
  if (path.empty()) return 0;  // the executable: the build's identity stands for it
  LoadedLibrary lib{path, ""};
  const std::string id = buildId(*info);
  if (!id.empty()) {
    lib.id = "build-id " + id;
  } else {
    try {
      lib.id = "sha256 " + sha256OfFile(path, std::uint64_t{1} << 32);
    } catch (const std::exception& e) {
      lib.id = std::string("unreadable ") + e.what();
    }
  }
  out.push_back(std::move(lib));
  return 0;
}

}  // namespace

std::vector<LoadedLibrary> loadedLibraries() {
  std::vector<LoadedLibrary> out;
  dl_iterate_phdr(visit, &out);
  return out;
}

const std::string& loadedLibrariesText() {
  static const std::string text = [] {
    std::string s;
    for (const LoadedLibrary& lib : loadedLibraries()) s += lib.path + " " + lib.id + "\n";
    return s;
  }();
  return text;
}

}  // namespace spacearm::base
