// The build's version, commit and type, as CMake found them when it configured the build.
#pragma once

namespace spacearm::base {

extern const char* const kBuildVersion;
extern const char* const kBuildCommit;  // "unknown" outside a git checkout
extern const char* const kBuildType;
// The built-in three.js: "r111 (Debian libjs-three VERSION)", or "r111" when not dpkg's file.
extern const char* const kThreeJsVersion;

}  // namespace spacearm::base
