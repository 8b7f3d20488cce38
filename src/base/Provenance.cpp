// Versions compiled in or asked of the libraries themselves.
#include "base/Provenance.h"

#include <SimTKcommon.h>
#include <cairo.h>
#include <ft2build.h>
#include <Eigen/Core>
#include FT_FREETYPE_H
#include <toml++/toml.h>
#include <webp/encode.h>

#include <string>

#include "base/BuildInfo.h"

namespace spacearm::base {

std::string versionLine() {
  return std::string("spacearm ") + kBuildVersion + " (commit " + kBuildCommit + ")";
}

nlohmann::json threeJsDependency() {
  // Debian's copyright file for libjs-three ("Files: *", "License: Expat"), copied beside it.
  return {{"name", "three.js"}, {"version", kThreeJsVersion}, {"licence", "MIT (Expat)"}};
}

nlohmann::json provenance() {
  const int webp = WebPGetEncoderVersion();
  auto dep = [](const std::string& name, const std::string& version) {
    return nlohmann::json{{"name", name}, {"version", version}};
  };
  nlohmann::json deps = nlohmann::json::array();
  int major = 0, minor = 0, patch = 0;
  SimTK_version_SimTKcommon(&major, &minor, &patch);
  deps.push_back(dep("Simbody (SimTKcommon)", std::to_string(major) + "." + std::to_string(minor) +
                                                  "." + std::to_string(patch)));
  deps.push_back(dep("Eigen", std::to_string(EIGEN_WORLD_VERSION) + "." +
                                  std::to_string(EIGEN_MAJOR_VERSION) + "." +
                                  std::to_string(EIGEN_MINOR_VERSION)));
  deps.push_back(dep("Cairo", cairo_version_string()));
  deps.push_back(dep("FreeType", std::to_string(FREETYPE_MAJOR) + "." +
                                     std::to_string(FREETYPE_MINOR) + "." +
                                     std::to_string(FREETYPE_PATCH)));
  deps.push_back(dep("libwebp", std::to_string(webp >> 16) + "." +
                                    std::to_string((webp >> 8) & 0xff) + "." +
                                    std::to_string(webp & 0xff)));
  deps.push_back(dep("toml++", std::to_string(TOML_LIB_MAJOR) + "." +
                                   std::to_string(TOML_LIB_MINOR) + "." +
                                   std::to_string(TOML_LIB_PATCH)));
  deps.push_back(dep("nlohmann-json", std::to_string(NLOHMANN_JSON_VERSION_MAJOR) + "." +
                                          std::to_string(NLOHMANN_JSON_VERSION_MINOR) + "." +
                                          std::to_string(NLOHMANN_JSON_VERSION_PATCH)));
  return {{"version", kBuildVersion},
          {"commit", kBuildCommit},
          {"build", kBuildType},
          {"dependencies", deps}};
}

}  // namespace spacearm::base
