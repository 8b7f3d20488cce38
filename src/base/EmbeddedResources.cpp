// Lookup of the embedded files (their bytes are generated from templates/ and assets/).
#include "base/EmbeddedResources.h"

namespace spacearm::base {

extern const std::vector<EmbeddedResource> kResources;  // EmbeddedResourceTable.cpp

const std::vector<EmbeddedResource>& embeddedResources() {
  return kResources;
}

std::optional<std::string_view> embeddedResource(std::string_view path) {
  for (const EmbeddedResource& r : kResources)
    if (r.path == path) return r.bytes;
  return std::nullopt;
}

}  // namespace spacearm::base
