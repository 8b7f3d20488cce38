// The proof of what spacearm wrote into an output folder: every file and folder under each of
// its top-level entries, with its type, size and SHA-256, checked against the disk before an
// entry is replaced or removed.
#pragma once

#include <cstdint>
#include <filesystem>
#include <map>
#include <optional>
#include <string>
#include <vector>

namespace spacearm::cli {

// One item under an output's top-level entry ("case/fsmpid/trace.csv"); folders have no size
// or hash.
struct ManifestItem {
  bool folder = false;
  std::uint64_t size = 0;
  std::string sha256;  // 64 hex digits, files only
};

// What one output holds, by relative path. Top-level entries are the paths without a '/'.
struct OutputManifest {
  std::map<std::string, ManifestItem> items;

  std::vector<std::string> topEntries() const;
  bool lists(const std::string& top) const { return items.count(top) > 0; }
};

// The manifest of everything under `root` but the names in `skip` at its top: the tree is
// walked without following symbolic links, and a name that is not plain (see plainNameProblem)
// or an item that is neither a regular file nor a folder throws std::runtime_error naming it
// (spacearm writes only plain names, files and folders).
OutputManifest manifestOfTree(const std::filesystem::path& root,
                              const std::vector<std::string>& skip);

// The marker file's text (a header line, then one line an item, sorted) and its reader. A text
// that is not a well-formed manifest of plain names throws OutputError with "FILE:LINE: reason".
std::string manifestText(const OutputManifest& m);
OutputManifest parseManifest(const std::string& text, const std::filesystem::path& file);

// Why `name` cannot be a path component of an output ("" when it can): empty, ".", "..", a
// hidden name, a '/', a byte other than letters, digits, '.', '_', '-' and '+', or over 255 bytes.
std::string plainNameProblem(const std::string& name);

// The hashes of files already read, by device and inode, with the size and the modification and
// change times they had: a file whose stat still shows all four is not read again (a write
// changes the change time, which no one can set back), so the previous output is hashed once a
// run, not once when it is checked and again when it is removed.
struct HashMemo {
  struct Seen {
    std::uint64_t size = 0;
    std::int64_t mtime_ns = 0, ctime_ns = 0;
    std::string sha256;
  };
  std::map<std::pair<std::uint64_t, std::uint64_t>, Seen> files;
};

// Whether the top-level entry `top` under `root` is, today, exactly what `m` lists under it:
// every file and folder there listed with its type, size and hash (items listed but missing
// are allowed: removing a file of spacearm's is the user's right). When not, `why` (if given)
// says which item differs and how.
bool entryIsAsWritten(const std::filesystem::path& root, const std::string& top,
                      const OutputManifest& m, std::string* why = nullptr,
                      HashMemo* memo = nullptr);

// Whether any folder or file under root/top has no write permission bit at all (the user made
// it read-only, e.g. with chmod -R a-w); its relative path, if so.
std::optional<std::string> readOnlyItem(const std::filesystem::path& root, const std::string& top);

}  // namespace spacearm::cli
