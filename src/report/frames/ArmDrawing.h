// How the arm frames draw a system: each body's solids in its own frame, sized to the arm (its
// visuals when the model has them), posed by the plant's body transforms (docs/frames.md).
#pragma once

#include <string>
#include <vector>

#include "graphics/render/Scene.h"
#include "model/ManipulatorParameters.h"
#include "plant/Plant.h"

namespace spacearm::report {

// The radii of the stick figure, m: all in proportion to the link radius, which is kLinkShare of
// the arm's length (the base's centre of mass to its first joint, then each link's joint to its
// centre of mass to its next joint or end effector), and at least kLinkFloorShare of the whole
// figure's size (that length plus the base box's longest edge), so that a short arm on a large
// bus still shows.
constexpr double kLinkShare = 0.02;
constexpr double kLinkFloorShare = 0.008;
struct ArmSizes {
  double armLength = 0;  // m
  double link = 0;       // free-floating rods; the DEM's are 0.6 of it
  double joint = 0;      // joint balls: 1.6 link (with visuals: joint discs of 0.8 link)
  double com = 0;        // centre-of-mass balls: 1.15 link, so they stand out of the rods
  double tip = 0;        // the end effector's ball: 1.25 link
  double mount = 0;      // the rod from the base box to the first joint: 1.2 link
  double marker = 0;     // C0's circled cross (report::ArmScene): radius 1.7 link
};
ArmSizes armSizes(const model::ManipulatorParameters& params);

class ArmDrawing {
 public:
  // The free-floating system (its base as its visuals, else as its equivalent box with a mount
  // to the first joint; each link as its visuals, else as a rod with joint and centre-of-mass
  // balls), or the DEM (always the stick figure, thinner). A visual's mesh that cannot be read
  // leaves its body a stick figure, with a warning naming the file.
  ArmDrawing(plant::PlantKind kind, const model::ManipulatorParameters& params);

  // The solids of every body where the state (realized to Position) puts them.
  graphics::render::Scene posed(const plant::Plant& plant, const SimTK::State& state) const;

  const ArmSizes& sizes() const { return sizes_; }
  const std::vector<std::string>& warnings() const { return warnings_; }

 private:
  ArmSizes sizes_;
  std::vector<graphics::render::Scene> bodies_;  // bodies_[i]: body i's solids, in its frame
  std::vector<std::string> warnings_;
};

}  // namespace spacearm::report
