// What ArmFrames holds: the trace's rows, the two posed plants, the run's one framing and the
// renderers; its parts are defined by idea in ArmFrames.cpp (reading the trace), ArmScene.cpp,
// ArmFrame.cpp, ArmFilmstrip.cpp, ArmAnimation.cpp and ArmFrameFiles.cpp.
#pragma once

#include <Simbody.h>

#include <memory>
#include <string>
#include <vector>

#include "graphics/raster/Font.h"
#include "graphics/raster/Image.h"
#include "graphics/raster/Text.h"
#include "graphics/render/Caption.h"
#include "graphics/render/Renderer.h"
#include "graphics/render/RendererCache.h"
#include "graphics/render/Views.h"
#include "plant/Plant.h"
#include "report/frames/ArmDrawing.h"
#include "report/frames/ArmFrames.h"

namespace spacearm::report {

inline constexpr graphics::raster::Rgba8 kFrameGap{214, 217, 222, 255};  // between the views
inline constexpr graphics::raster::Rgba8 kFrameTitle{52, 54, 60, 255};
inline constexpr graphics::raster::Rgba8 kFrameLegend{98, 101, 110, 255};
inline const graphics::render::Color kTaskMark(0.08f, 0.08f, 0.09f);  // desired path, target
inline constexpr double kTitleSize = 15;                              // a view's title, px
inline constexpr double kTileTitleSize = 11;  // a filmstrip tile's view's title, px

// The trace's columns ArmFrames reads (indices); tau and qd empty when absent (or not asked).
struct TraceColumns {
  int t = -1, qw = -1, qx = -1, qy = -1, qz = -1;
  std::vector<int> q, tau, qd;
  std::string torque_symbol;  // of the torque columns read: "u" (the controller's) or "τ"
};

struct ArmFrames::Impl {
  ArmFrameOptions opt;
  int n = 0;                            // arm joints
  std::vector<std::string> jointNames;  // model::jointName of each ("" for none)
  std::vector<double> t;
  std::vector<Eigen::VectorXd> q, qd, tau;
  std::string torqueSymbol = "τ";
  std::vector<Eigen::Quaterniond> attitude;

  std::unique_ptr<plant::Plant> ff, dem;
  std::unique_ptr<ArmDrawing> ffDrawing, demDrawing;  // how each is drawn (sized to the arm)
  mutable SimTK::State ffState, demState;
  std::unique_ptr<graphics::raster::Font> font;
  // The renderers of the frames and of the filmstrip tiles: the caller's, or our own.
  std::unique_ptr<graphics::render::RendererCache> ownRenderers;
  graphics::render::RendererCache* renderers = nullptr;

  graphics::render::Bounds motion;    // every pose of both systems, with the markers
  bool planar = false;                // planarMotion
  graphics::render::Framing framing;  // the view's direction, up and projection
  bool planView = true;               // topView: the lighting of the scenes is left as it is
  Eigen::Vector3d toLight = Eigen::Vector3d::UnitZ();  // other views: from the camera's side
  // The grid's and the marker's planes: normal to world axis gridAxis, at these offsets.
  int gridAxis = 2;
  double markerOffset = 0, gridOffset = 0, gridStep = 0;
  graphics::render::Camera camera;      // a view of the frame
  graphics::render::Camera tileCamera;  // a view of a filmstrip tile

  // Overlay: the DEM ghost's shift towards the camera above the free-floating system.
  Eigen::Vector3d lift = Eigen::Vector3d::Zero();
  // A task run's desired end-effector path (ee_d_*, its finite rows) and its marks: the path's
  // dashes and the target's X (ArmTask.cpp), drawn in both views. Empty without a task.
  std::vector<Eigen::Vector3d> desiredPath;
  std::vector<graphics::render::Segment> taskPath, taskCross;
  int jointsPerLine = 0;  // of the caption (captionJointsPerLine)
  // The bands at the top of a view (a filmstrip tile's view) kept for its title, above what the
  // camera frames: a title is never drawn over the arm. 0 without titles.
  int viewBand = 0, tileBand = 0;
  bool legendLine = false;             // legendNeedsALine
  std::vector<std::string> ownLegend;  // legendRows: the legend on lines of its own

  // The construction's steps, in this order (ArmFrames.cpp, ArmScene.cpp).
  TraceColumns findColumns(const sim::Trace& trace) const;
  void readRows(const sim::Trace& trace, const TraceColumns& columns);
  void chooseView(const model::ManipulatorParameters& params);
  void makeSystems(const model::ManipulatorParameters& params);
  void readTask(const sim::Trace& trace);  // desiredPath and taskCross (after chooseView)
  void frameTheRun();
  void dashTheTask();  // taskPath, in the frame's pixels (after frameTheRun)
  // The task's marks as undashed segments: what the framing keeps in view.
  graphics::render::Scene taskOutline() const;
  bool task() const { return !desiredPath.empty(); }
  // The replay's "task" (ArmReplay.cpp): the marks, the target, ee_d_* at the rows.
  nlohmann::json taskJson(const sim::Trace& trace, const std::vector<std::size_t>& rows) const;

  bool desired() const { return !qd.empty(); }
  bool sideBySide() const { return opt.side_by_side; }
  int frameWidth() const { return sideBySide() ? 2 * opt.width + opt.gap_px : opt.width; }

  // The scenes of a pose (ArmScene.cpp). The posed system's decorations, with a ghost of the
  // desired pose when there is one.
  graphics::render::Scene systemScene(const plant::Plant& p, const ArmDrawing& drawing,
                                      SimTK::State& s, std::size_t row) const;
  // What scenes() adds to the systems: nothing (what the framing measures); C0's marker, the
  // task's marks, the grid and the light (the frames); or all but the task's marks (the replay,
  // which holds them once, apart).
  enum class Decor { None, All, NoTaskMarks };
  // What view 0 and (side by side) view 1 show for a row. `view`: the camera the scenes are
  // drawn with (an overlay's ghost is lifted towards it).
  std::vector<graphics::render::Scene> scenes(std::size_t row, Decor decor = Decor::All,
                                              const graphics::render::Camera* view = nullptr) const;

  // One frame (ArmFrame.cpp): the views with their titles, then the caption band under them and
  // the legend in it (or, where it does not fit beside the caption, on lines of its own under
  // it: legendRows).
  graphics::render::Renderer& frameRenderer() const;
  std::vector<graphics::render::Viewport> frameViewports() const;
  // The part of each view under its title band: what the camera frames and draws.
  std::vector<graphics::render::Viewport> contentViewports() const;
  std::vector<std::string> titles() const;
  std::vector<std::string> legendItems() const;  // what the marks mean, one item each
  std::vector<std::string> legend() const;       // the items on the two lines beside a caption
  // The items on lines of their own under the views, as many on a line as fit the frame's width
  // inside the caption's padding (the animation's one view is too narrow for them all).
  std::vector<std::string> legendRows() const;
  double legendWidth(const std::vector<std::string>& lines) const;  // of the widest, px
  // The legend's lines `lg` as they go beside a caption of these lines in a band this wide:
  // joined on one line when the caption has fewer lines; none when they do not fit right of its
  // columns (legendNeedsALine for the run's widest caption, withCaption for a row's).
  std::vector<std::string> legendBeside(std::vector<std::string> lg,
                                        const std::vector<std::string>& captionLines,
                                        int width) const;
  // The width addCaption's columns take, from the left edge.
  double captionWidth(const std::vector<std::string>& lines) const;
  graphics::raster::Image drawViews(std::size_t row,
                                    const std::vector<graphics::render::Viewport>& vps) const;
  // The views with the caption of the row under them; the legend put in its band when it fits
  // there (then emptied).
  graphics::raster::Image withCaption(const graphics::raster::Image& views, std::size_t row,
                                      std::vector<std::string>& legend_lines) const;
  // The caption's joints per line: chosen once, from the widest value each column shows over
  // the run, so that every frame has the same lines (and so the same size).
  int captionJointsPerLine() const;
  graphics::render::FrameStatus widestStatus() const;  // each joint's widest values of the run
  // The legend does not fit beside the run's widest caption: it takes lines of its own under it
  // (for the whole run, so that every frame has one size), never the view's corner over the arm.
  bool legendNeedsALine() const;
  graphics::raster::Image render(std::size_t row) const;
  // ownLegend at the caption's left padding, line r's baseline at lineZero + (first + r) * step:
  // on the caption band's last lines (withCaption) or on a band of its own (render).
  void drawOwnLegend(graphics::raster::Image& img, double lineZero, std::size_t first,
                     double step) const;
  // Text on the band of the image its line occupies: Cairo then wraps (and converts) only that
  // band, not the whole frame (about 4 ms a call for a side-by-side frame).
  void drawInBand(graphics::raster::Image& img, std::vector<graphics::raster::TextItem> items,
                  const graphics::raster::TextMetrics& m) const;

  // The filmstrip (ArmFilmstrip.cpp).
  graphics::raster::Image tile(std::size_t row) const;
  std::vector<std::size_t> rowsAt(int count) const;  // count rows evenly spaced in time
};

}  // namespace spacearm::report
