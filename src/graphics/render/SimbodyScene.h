// Scenes from a Simbody system's decorative geometry, posed by a state realized to Position.
#pragma once

#include "graphics/render/Scene.h"

namespace SimTK {
class MultibodySystem;
class State;
}  // namespace SimTK

namespace spacearm::graphics::render {

struct DecorationOptions {
  Color defaultColor = Color(0.72f, 0.73f, 0.75f);  // geometry with no colour set
  float defaultLineWidthPx = 2.0f;                  // DecorativeLine with no thickness set
  double pointRadius = 0.015;                       // DecorativePoint, world units
  double circleThickness = 0.004;                   // DecorativeCircle, as a thin disc
};

struct DecorationStats {
  int drawn = 0;    // decorations turned into primitives
  int hidden = 0;   // Representation::Hide
  int skipped = 0;  // kinds the renderer does not draw (DecorativeText)
};

// Appends to `scene` the decorations of every stage from Topology to Position (body decorations
// come at Topology; Simbody's default geometry, shown when the matter subsystem's
// getShowDefaultGeometry() is true, at Instance; generated geometry at Position) -- what Simbody's
// own Visualizer draws. Each is placed by its body's transform in `state` composed with the
// geometry's transform and scale factors. Throws RenderError when the state is realized below
// Stage::Position or a decoration names a body the system does not have.
DecorationStats appendDecorations(const SimTK::MultibodySystem& system, const SimTK::State& state,
                                  Scene& scene,
                                  const DecorationOptions& options = DecorationOptions());

// A new scene (default grid, lighting, background) holding the system's decorations.
Scene sceneFromSystem(const SimTK::MultibodySystem& system, const SimTK::State& state,
                      const DecorationOptions& options = DecorationOptions(),
                      DecorationStats* stats = nullptr);

}  // namespace spacearm::graphics::render
