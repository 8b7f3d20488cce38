// The calling thread's figure store.
#include "graphics/plot/FigureStore.h"

namespace spacearm::graphics::plot {

namespace {
thread_local FigureStore* current = nullptr;
}  // namespace

FigureStoreScope::FigureStoreScope(FigureStore* store) : previous_(current) {
  current = store;
}

FigureStoreScope::~FigureStoreScope() {
  current = previous_;
}

FigureStore* currentFigureStore() {
  return current;
}

}  // namespace spacearm::graphics::plot
