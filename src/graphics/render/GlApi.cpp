// Loads the GL entry points through OSMesaGetProcAddress, once per process.
#include "graphics/render/GlApi.h"

#include <mutex>
#include <string>

#include "graphics/render/OsMesa.h"
#include "graphics/render/RenderError.h"

namespace spacearm::graphics::render::detail {

void GlApi::load() {
  const auto find = osMesa().GetProcAddress;
#define SPACEARM_GL_LOAD(member, name, type)                                         \
  member = reinterpret_cast<type>(find(#name));                                      \
  if (member == nullptr) {                                                           \
    throw RenderError(std::string("OSMesa: OSMesaGetProcAddress found no " #name     \
                                  " (the GL 3.3 entry points the renderer needs)")); \
  }
  SPACEARM_GL_CORE_FUNCTIONS(SPACEARM_GL_LOAD)
  SPACEARM_GL_FUNCTIONS(SPACEARM_GL_LOAD)
#undef SPACEARM_GL_LOAD
}

const GlApi& gl() {
  static GlApi api;
  static std::once_flag once;
  std::call_once(once, [] { api.load(); });
  return api;
}

const char* glErrorName(GLenum error) {
  switch (error) {
    case GL_NO_ERROR:
      return "GL_NO_ERROR";
    case GL_INVALID_ENUM:
      return "GL_INVALID_ENUM";
    case GL_INVALID_VALUE:
      return "GL_INVALID_VALUE";
    case GL_INVALID_OPERATION:
      return "GL_INVALID_OPERATION";
    case GL_INVALID_FRAMEBUFFER_OPERATION:
      return "GL_INVALID_FRAMEBUFFER_OPERATION";
    case GL_OUT_OF_MEMORY:
      return "GL_OUT_OF_MEMORY";
    default:
      return "unknown GL error";
  }
}

}  // namespace spacearm::graphics::render::detail
