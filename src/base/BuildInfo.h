// The build's version, commit and type, as CMake found them when it configured the build, and
// the build's identity.
#pragma once

namespace spacearm::base {

extern const char* const kBuildVersion;
extern const char* const kBuildCommit;  // "unknown" outside a git checkout
extern const char* const kBuildType;
// The SHA-256 over the program's sources, the non-page resources, the compiled-in headers of its
// libraries, the compiler and its flags (cmake/BuildIdentity.cmake): not the pages' templates,
// style sheet or scripts. The run cache's program identity (docs/run-cache.md).
extern const char* const kBuildIdentity;
// The built-in three.js: "r111 (Debian libjs-three VERSION)", or "r111" when not dpkg's file.
extern const char* const kThreeJsVersion;

}  // namespace spacearm::base
