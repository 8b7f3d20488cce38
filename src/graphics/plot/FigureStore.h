// Where saveFigure may find a figure's files already drawn: a store set for the calling thread.
#pragma once

#include <filesystem>
#include <optional>
#include <string>

namespace spacearm::graphics::plot {

// A figure's three files' bytes.
struct FigureFiles {
  std::string png, svg, pdf;
};

// What saveFigure asks before it draws a figure and tells once it has (the report keeps them in
// its cache). The store alone knows whether the figure behind a stem is still the same: graphics
// sees only the files.
class FigureStore {
 public:
  virtual ~FigureStore() = default;
  virtual std::optional<FigureFiles> load(const std::filesystem::path& stem, double png_scale) = 0;
  virtual void store(const std::filesystem::path& stem, double png_scale,
                     const FigureFiles& files) = 0;
};

// Sets the store of the calling thread's saveFigure (nullptr: none, every figure is drawn) for
// the scope's life, then puts back the one before.
class FigureStoreScope {
 public:
  explicit FigureStoreScope(FigureStore* store);
  ~FigureStoreScope();
  FigureStoreScope(const FigureStoreScope&) = delete;
  FigureStoreScope& operator=(const FigureStoreScope&) = delete;

 private:
  FigureStore* previous_;
};

// The calling thread's store; nullptr when none is set.
FigureStore* currentFigureStore();

}  // namespace spacearm::graphics::plot
