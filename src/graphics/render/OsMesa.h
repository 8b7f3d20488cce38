// OSMesa's four entry points, from libOSMesa loaded when the first frame is drawn (internal).
#pragma once

#include <GL/osmesa.h>

namespace spacearm::graphics::render::detail {

// The library is opened (dlopen) on first use rather than linked: it brings in LLVM, whose
// relocations cost every process about 50 ms at start-up, and most commands never draw a frame.
struct OsMesa {
  decltype(&::OSMesaCreateContextAttribs) CreateContextAttribs = nullptr;
  decltype(&::OSMesaMakeCurrent) MakeCurrent = nullptr;
  decltype(&::OSMesaDestroyContext) DestroyContext = nullptr;
  decltype(&::OSMesaGetProcAddress) GetProcAddress = nullptr;
};

// Loaded once per process (thread-safe); throws RenderError, naming the library and what the
// loader said, when it cannot be opened or lacks one of the four.
const OsMesa& osMesa();

}  // namespace spacearm::graphics::render::detail
