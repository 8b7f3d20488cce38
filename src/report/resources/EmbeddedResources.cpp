// Lookup of the embedded files (their bytes are generated from templates/ and assets/).
#include "report/resources/EmbeddedResources.h"

namespace spacearm::report::resources {

extern const std::vector<Resource> kResources;  // EmbeddedResourceTable.cpp

const std::vector<Resource>& all() {
  return kResources;
}

std::optional<std::string_view> find(std::string_view path) {
  for (const Resource& r : kResources)
    if (r.path == path) return r.bytes;
  return std::nullopt;
}

}  // namespace spacearm::report::resources
