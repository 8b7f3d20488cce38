// The build's version, commit and type, as CMake found them when it configured the build.
#pragma once

namespace spacearm::base {

extern const char* const kBuildVersion;
extern const char* const kBuildCommit;  // "unknown" outside a git checkout
extern const char* const kBuildType;

}  // namespace spacearm::base
