// Frames of a recorded run: the free-floating system and its DEM posed from a trace, rendered
// headless (OSMesa) as a frame, a filmstrip and an animated WebP for the report.
#pragma once

#include <cstdint>
#include <filesystem>
#include <memory>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "graphics/raster/Image.h"
#include "graphics/render/Camera.h"
#include "model/ManipulatorParameters.h"
#include "report/frames/FilmstripInstants.h"
#include "report/frames/FrameView.h"
#include "sim/Trace.h"

namespace spacearm::graphics::render {
class RendererCache;
}

namespace spacearm::report {

// The most triangles of URDF visual meshes a replay holds (all meshes, each counted once): about
// 96 characters a triangle (flat: 3 positions and normals), so at most about 1 MB in the page. A
// mesh that would pass it is left out of the replay, which says so; the frames still draw it.
inline constexpr std::size_t kReplayMeshTriangles = 10000;

struct ArmFrameOptions {
  int width = 640, height = 400;  // of one view: a side-by-side frame is two views and a gap wide
  int samples = 4;                // MSAA samples per pixel
  int supersample = 1;       // device pixels a side per frame pixel (graphics::render::Renderer)
  bool side_by_side = true;  // free-floating left, DEM right; false: the DEM as a ghost
                             // over the free-floating system in one view
  bool show_desired = true;  // the desired pose (qd columns, actual base attitude) as a
                             // faint ghost; skipped when the trace has no qd columns
  bool show_com = true;      // C0 (free-floating) / the pivot (DEM): a circled cross
  bool caption = true;       // time, joint angles, torques under the frame
  bool titles = true;        // a title in each view and a legend
  bool show_dem = true;      // false (overlay only): the free-floating system alone, no DEM ghost
  float desired_opacity = 0.24f;
  float dem_ghost_opacity = 0.45f;  // overlay mode only
  int gap_px = 8;                   // between the two views
  // Filmstrip tiles: one view of this size (side by side: the two views stacked in the tile).
  int tile_width = 300, tile_height = 188;
  // writeAll's animation: frames over the run and their rate.
  int animation_frames = 60;
  double animation_fps = 12;
  // Lossy at this quality (0..100) by default: about 1.5 s and 0.3 MB for 60 side-by-side
  // frames, against about 7.5 s and 0.5 MB lossless (exact pixels).
  bool animation_lossless = false;
  float animation_quality = 85;
  // The camera: "auto" is top-down when the motion is planar (planarMotion), else axonometric.
  FrameView view;
  // A font file for the captions. Empty: the bundled DejaVu Sans embedded in the program.
  std::string font_path;
};

// The files writeAll wrote, as names inside its directory (for relative links from a page).
struct ArmFrameFiles {
  std::string frame;      // <stem>-frame.png
  std::string filmstrip;  // <stem>-filmstrip.png
  std::string animation;  // <stem>-animation.webp; empty when no animation was asked for
};

// Poses the free-floating system and its DEM (built once from the parameters, with a drive that
// applies no torque: they are only posed, never integrated) from the rows of a trace: joint
// angles q2, q3, ... and base attitude base_qw..base_qz; the DEM takes the same attitude (its
// frames are parallel to the free-floating system's) and has its pivot at C0, the origin. One
// camera frames every row of both systems (and of the desired pose), so frames do not jump;
// one Renderer (one OSMesa context) draws every frame, and one the filmstrip tiles: from the
// given cache (which must outlive this), so that several runs' frames share them, or made
// here. Not thread-safe: use from one thread (the cache's).
//
// The trace needs t (non-decreasing), q<k> for k = 2 .. armLinkCount() + 1 and no further q<k>,
// and base_qw, base_qx, base_qy, base_qz; the constructor throws std::invalid_argument naming
// the first missing column (or the bad value) otherwise. tau<k> are shown when present;
// qd<k> (all of them) give the desired-pose ghost.
class ArmFrames {
 public:
  ArmFrames(const model::ManipulatorParameters& params, const sim::Trace& trace,
            const ArmFrameOptions& options = ArmFrameOptions(),
            graphics::render::RendererCache* renderers = nullptr);
  ~ArmFrames();
  ArmFrames(const ArmFrames&) = delete;
  ArmFrames& operator=(const ArmFrames&) = delete;

  const ArmFrameOptions& options() const;
  std::size_t rowCount() const;
  bool hasDesired() const;  // the desired ghost is drawn (asked for and qd columns present)

  // The frame of one trace row (std::out_of_range beyond the rows), with caption when asked.
  graphics::raster::Image frame(std::size_t row) const;
  // The row nearest the middle of the run (writeAll's representative frame).
  std::size_t middleRow() const;

  // count poses evenly spaced in time over the run (nearest rows), each with its time stamp.
  graphics::raster::Image filmstrip(int count = 6) const;
  // The poses at the given instants (nearest rows), each labelled with filmstripLabel.
  graphics::raster::Image filmstrip(const std::vector<FilmstripInstant>& instants) const;

  // frame_count frames evenly spaced in time over the run (nearest rows), shown at fps frames
  // per second, as an animated WebP (lossy or lossless by the options; same input, same bytes).
  std::vector<std::uint8_t> animation(int frame_count, double fps) const;

  // Writes <stem>-frame.png (the middle row) and <stem>-filmstrip.png into out_dir (created),
  // and <stem>-animation.webp when `animated` is given: its animation, with its options (e.g.
  // an overlay of the same run beside this side-by-side one, or this one itself); nullptr: no
  // animation. Returns their names. The filmstrip shows the poses at `instants` when given, else
  // six evenly spaced.
  ArmFrameFiles writeAll(const std::filesystem::path& out_dir, const std::string& stem,
                         const ArmFrames* animated = nullptr,
                         const std::vector<FilmstripInstant>* instants = nullptr) const;

  // The interactive replay's data (docs/replay.md): the frame's scenes at `count` instants evenly
  // spaced in time (nearest rows; count >= 1, one: the first row, as a system picture's view
  // holds it): each view's solids (shape, colour, opacity) and
  // lines, each solid's transform at each instant (float32, base64), the camera, light and grid,
  // and the joint angles, torques, end-effector and C0 of `trace` (the one the frames were made
  // from) at those rows; the URDF visuals' meshes once each (positions, normals, indices), and
  // a note of those left out over kReplayMeshTriangles.
  nlohmann::json replay(const sim::Trace& trace, int count) const;

  // Where the camera of each view looks (the same for both views), its view size, and the
  // pixel of a world point in a view of the full frame: view 0 is the free-floating system
  // (or the overlay), view 1 the DEM (side by side only).
  const graphics::render::Camera& camera() const;
  bool planar() const;  // planarMotion of the parameters and the trace's attitudes
  Eigen::Vector2d toFramePixel(const Eigen::Vector3d& world, int view) const;
  // Where the free-floating system's body frames (each at its body's centre of mass, the base
  // first) are in the world at a row (std::out_of_range beyond the rows).
  std::vector<Eigen::Vector3d> bodyOrigins(std::size_t row) const;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace spacearm::report
