// A system at its initial pose, rendered headless as the arm frames render it, with each body's
// name in a column beside the view and a leader line to the body: no label over the arm.
#pragma once

#include <Eigen/Geometry>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "graphics/raster/Image.h"
#include "model/ManipulatorParameters.h"
#include "report/frames/FrameView.h"

namespace spacearm::graphics::render {
class RendererCache;
}

namespace spacearm::report {

struct SystemPictureOptions {
  int width = 560, height = 400;  // the rendered view, px; the label columns come beside it
  double label_size = 12;         // px
  FrameView view;                 // "auto": top-down for a planar arm, else axonometric
  std::string font_path;          // empty: the bundled DejaVu Sans
  bool with_view = false;         // also the interactive view's data (SystemPicture::view)
};

// Where a label went: its text, the body point it names (pixel of the picture) and the left
// end, baseline and width of its text.
struct PictureLabel {
  int body = 0;  // params.bodies[body]
  std::string text;
  bool on_left = false;  // in the left column
  Eigen::Vector2d anchor;
  double x = 0, baseline = 0, width = 0;
};

struct SystemPicture {
  graphics::raster::Image image;
  std::vector<PictureLabel> labels;  // one a body, the base first
  int view_x = 0;                    // the rendered view's left edge in the image (its top is 0)
  int view_width = 0, view_height = 0;
  // With options.with_view: the view's scenes at the pose as a one-instant replay
  // (ArmFrames::replay, docs/replay.md), the picture's camera its camera; else null.
  nlohmann::json view;
};

// The free-floating system alone (its visuals when it has them) at joint angles q and base
// attitude `attitude`, framed on that pose as a run's frames are framed on the run. Each body
// is labelled model::bodyTitle (its name when it has one); bodies left of the view's middle
// take the left column, the others the right one, in the order of their heights, with a line
// from the label to a dot on the body's centre of mass. Throws std::invalid_argument for
// invalid parameters or a q of the wrong size.
SystemPicture drawSystemPicture(const model::ManipulatorParameters& params,
                                const Eigen::VectorXd& q, const Eigen::Quaterniond& attitude,
                                const SystemPictureOptions& options,
                                graphics::render::RendererCache* renderers = nullptr);

}  // namespace spacearm::report
