// The files the report needs at run time (templates, style sheet, fonts), built into the
// program: it runs the same wherever it is installed or the source tree has gone.
#pragma once

#include <optional>
#include <string>
#include <string_view>
#include <vector>

namespace spacearm::base {

struct EmbeddedResource {
  std::string_view path;   // relative to the source tree: "templates/case.html.mustache"
  std::string_view bytes;  // the file's content
};

// Every embedded file, by path.
const std::vector<EmbeddedResource>& embeddedResources();

// The content of `path`, or nullopt when no such file is embedded.
std::optional<std::string_view> embeddedResource(std::string_view path);

}  // namespace spacearm::base
