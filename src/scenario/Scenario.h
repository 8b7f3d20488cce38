// What to simulate: the system, the plant, the initial state, the run settings and the inputs.
#pragma once

#include <optional>
#include <string>
#include <vector>

#include "control/ControllerFactory.h"
#include "control/Reference.h"

#include "model/ManipulatorParameters.h"
#include "plant/PlantKind.h"
#include "scenario/GainScale.h"
#include "scenario/SweepSettings.h"
#include "sim/Disturbance.h"
#include "sim/Run.h"
#include "sim/TorqueProfile.h"

namespace spacearm::scenario {

// How the report shows a case (the [report] table).
struct ReportSettings {
  // The report's title (the first case's that gives one); none: made from the cases' names.
  std::optional<std::string> title;
  // The controllers whose runs get the per-run figures; none: every controller listed.
  std::optional<std::vector<control::ControllerKind>> figures_for;
  // The arm frames' camera: "auto" (top-down when the motion is planar, else an axonometric
  // view), "top", "front", "side", "iso", or "angles" with azimuth and elevation below.
  std::string view = "auto";
  double view_azimuth_deg = 0, view_elevation_deg = 90;  // with view = "angles"
};

// Where a joint's reference came from, for `spacearm show`'s comments.
enum class ReferenceOrigin {
  Given,             // a [[reference]] with every start value it has given
  StartFromInitial,  // a [[reference]] whose `initial` (step, piecewise) or `offset` is [initial] q
  Held,              // no [[reference]]: the joint holds its [initial] q
};

// Where the runs' integrator settings came from, for `spacearm show`'s comment.
enum class IntegratorOrigin {
  Given,               // the file's [integrator] gives the method or the accuracy
  OpenLoopDefault,     // neither given, an open-loop run listed: DOP853 at 1e-12
  ClosedLoopDefault,   // neither given, continuous closed loops only: CPodes at 1e-10
  SampledDefault,      // neither given, sampled closed loops only: RK-Merson at 1e-10
  SampledInsteadOfBdf  // the file's cpodes under sampled control: RK-Merson at its accuracy
};

struct Scenario {
  std::string name;  // the file's `name`, else its stem (a valid case name: CaseName.h)
  int name_line = 0, name_column = 0;  // where `name` is set (0: taken from the file name)
  std::string description;
  std::string source;  // where it came from: a path, or "embedded:NAME"
  model::ManipulatorParameters system = model::table4();
  // The URDF file the arm was read from, for the report's hashes; none: the arm is the
  // scenario's own (or the default).
  struct SourceFile {
    std::string source;  // its path, or "embedded:robots/NAME.urdf"
    std::string text;
  };
  std::optional<SourceFile> urdf;
  plant::PlantKind plant = plant::PlantKind::FreeFloating;
  plant::InitialConditions initial;
  sim::RunSettings run;
  IntegratorOrigin integrator_origin = IntegratorOrigin::Given;
  std::vector<sim::TorqueProfile> torques;  // prescribed torque per active joint (open loop)

  // Closed loop: every controller listed runs the same case (open-loop runs `torques`).
  std::vector<control::ControllerKind> controllers = {control::ControllerKind::OpenLoop};
  std::vector<control::Reference> references;      // per active joint (default: hold [initial] q)
  std::vector<ReferenceOrigin> reference_origins;  // per active joint (empty: all Given)
  sim::Disturbances disturbances;       // on the plant: torques per active joint, external wrenches
  control::ControllerSettings control;  // the kind is set per run
  // [control] torque_limit per active joint, N m (shorter, or an entry empty: the model's
  // effort, if any), and whether the controller's torque is clipped to the limit in force
  // ([control] saturate; off: the limit is only checked).
  std::vector<std::optional<double>> torque_limits;
  bool saturate = true;
  // [control] anti_windup = "clamp": a joint's integral state is held while its torque is clipped
  // (the paper's laws have none: "none", the default).
  bool anti_windup = false;
  std::optional<double> sample_rate;  // Hz: sampled with a zero-order hold; none: continuous
  // What `[control] gain_scale = "inertia"` chose (already applied to `control`); none: unscaled.
  std::optional<GainScale> gain_scale;
  // The controller's own model, mapped through Eq. (11); none: the plant's parameters.
  std::optional<model::ManipulatorParameters> estimate;
  std::optional<SourceFile> estimate_urdf;  // the file the estimate was read from, if any
  // The [[task]] gjm-rmrc follows (none: it holds the end effector where it starts).
  std::optional<control::EndEffectorTask> task;
  ReportSettings report;
  // The [sweep] table, when the file has one (`spacearm sweep` uses its defaults without).
  std::optional<SweepSettings> sweep;
  // Valid keys that have no effect here, as located messages ("FILE:LINE:COLUMN: KEY: ...").
  std::vector<std::string> warnings;
};

}  // namespace spacearm::scenario
