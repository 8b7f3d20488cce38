// The shared libraries loaded into the program and what identifies each one's code.
#pragma once

#include <string>
#include <vector>

namespace spacearm::base {

struct LoadedLibrary {
  std::string path;  // as the dynamic linker loaded it ("linux-vdso.so.1" for the vDSO)
  std::string id;    // "build-id HEX" (its GNU build-id note) or "sha256 HEX" (its file's bytes)
};

// Every object loaded now but the executable itself, in load order. The GNU build-id is the
// linker's hash of the library's contents, read from its mapped note: no file is read for it. A
// library without one is identified by its file's SHA-256.
std::vector<LoadedLibrary> loadedLibraries();

// The list above as text, one "PATH ID" a line, made once per process: the run cache's key holds
// its SHA-256, so that another Simbody, Cairo, Mesa or C library is another program.
const std::string& loadedLibrariesText();

}  // namespace spacearm::base
