// The stamp in a staging folder: which process made it, and whether that process is gone.
#pragma once

#include <filesystem>
#include <optional>
#include <string>

namespace spacearm::cli {

// The stamp's file inside a staging folder, and its first line.
inline constexpr const char* kStamp = ".spacearm-staging";
inline constexpr const char* kStampHeader = "spacearm staging 1";

// Whether `text` is a file of ours of one kind: its first line, newline included, is `header`.
bool headedBy(const std::string& text, const std::string& header);

// Whether the process that made a staging folder, of pid `pid`, still runs: this process, or a
// process of that pid (EPERM: another user's) that, where the stamp gives one, started at
// `start` (else the pid is reused).
bool ownerAlive(long pid, const std::optional<std::string>& start = std::nullopt);

// A staging folder a kill left before its stamp was whole: empty, or holding a partial stamp
// (under 4096 bytes, a regular file) alone; nothing anyone else wrote.
bool unfinishedStaging(const std::filesystem::path& p);

// The stamp of this process (`pid`), with its start time.
std::string stampText(long pid);

// The pid in a staging folder's name ("<prefix><pid>" or "<prefix><pid>-old"), or 0.
long stagingPid(const std::string& name, const std::string& prefix);

// The stamp of a staging folder of a process that is gone: true only when the stamp is ours,
// names the pid of the folder's name, and that pid is dead or now another process.
bool provenStaleStaging(const std::filesystem::path& dir, long pid);

}  // namespace spacearm::cli
