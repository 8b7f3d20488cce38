// The version of the layout of summary.json and metrics.json, written into both.
#pragma once

namespace spacearm::base {

// Raised when a key of either file is removed, renamed or changes meaning (a key added is not a
// new format), so that `spacearm compare` refuses two reports it cannot compare key by key.
inline constexpr int kFormatVersion = 2;

}  // namespace spacearm::base
