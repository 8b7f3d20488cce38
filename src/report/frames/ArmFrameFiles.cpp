// The frame files of a run: its middle frame, its filmstrip and (when asked) its animation.
#include <stdexcept>
#include <string_view>

#include "base/AtomicFile.h"
#include "graphics/raster/Png.h"
#include "report/frames/ArmFramesImpl.h"

namespace spacearm::report {

ArmFrameFiles ArmFrames::writeAll(const std::filesystem::path& out_dir, const std::string& stem,
                                  const ArmFrames* animated,
                                  const std::vector<FilmstripInstant>* instants) const {
  if (stem.empty() || stem.find('/') != std::string::npos) {
    throw std::invalid_argument("ArmFrames::writeAll: the stem must be a non-empty file name");
  }
  std::filesystem::create_directories(out_dir);
  ArmFrameFiles f{stem + "-frame.png", stem + "-filmstrip.png", ""};
  base::writeFileAtomic(out_dir / f.frame, graphics::raster::encodePng(frame(middleRow())));
  base::writeFileAtomic(out_dir / f.filmstrip, graphics::raster::encodePng(
                                                   instants ? filmstrip(*instants) : filmstrip(6)));
  if (!animated) return f;
  f.animation = stem + "-animation.webp";
  const ArmFrames& a = *animated;
  const std::vector<std::uint8_t> webp =
      a.animation(a.options().animation_frames, a.options().animation_fps);
  base::writeFileAtomic(out_dir / f.animation,
                        std::string_view(reinterpret_cast<const char*>(webp.data()), webp.size()));
  return f;
}

}  // namespace spacearm::report
