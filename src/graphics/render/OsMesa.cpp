// Opens libOSMesa at run time and resolves its entry points.
#include "graphics/render/OsMesa.h"

#include <dlfcn.h>

#include <mutex>
#include <string>

#include "graphics/render/RenderError.h"

namespace spacearm::graphics::render::detail {

namespace {

// Debian's libosmesa6 (Mesa 22) names its library by this soname; the unversioned name is the
// development link, for a Mesa built by hand.
constexpr const char* kLibraryNames[] = {"libOSMesa.so.8", "libOSMesa.so"};

template <typename F>
void resolve(void* library, const char* name, F& out) {
  out = reinterpret_cast<F>(dlsym(library, name));
  if (out == nullptr)
    throw RenderError(std::string("OSMesa: ") + kLibraryNames[0] + " has no " + name);
}

OsMesa load() {
  void* library = nullptr;
  std::string why;
  for (const char* name : kLibraryNames) {
    // Never closed: the contexts and the JIT-compiled shaders live in it until the process ends.
    library = dlopen(name, RTLD_NOW | RTLD_LOCAL);
    if (library != nullptr) break;
    const char* e = dlerror();
    if (why.empty() && e != nullptr) why = e;
  }
  if (library == nullptr)
    throw RenderError("OSMesa: cannot load " + std::string(kLibraryNames[0]) + " (" + why +
                      "); frames need Mesa's OSMesa (Debian: libosmesa6), which the README's "
                      "setup installs");
  OsMesa m;
  resolve(library, "OSMesaCreateContextAttribs", m.CreateContextAttribs);
  resolve(library, "OSMesaMakeCurrent", m.MakeCurrent);
  resolve(library, "OSMesaDestroyContext", m.DestroyContext);
  resolve(library, "OSMesaGetProcAddress", m.GetProcAddress);
  return m;
}

}  // namespace

const OsMesa& osMesa() {
  // A failed load throws out of call_once, which then runs again on the next call.
  static OsMesa loaded;
  static std::once_flag once;
  std::call_once(once, [] { loaded = load(); });
  return loaded;
}

}  // namespace spacearm::graphics::render::detail
