// Kind -> controller.
#include "control/ControllerFactory.h"

#include <stdexcept>
#include <utility>

#include "base/JoinedText.h"

namespace spacearm::control {

std::vector<ControllerKind> controllerKinds() {
  std::vector<ControllerKind> kinds;
  for (ControllerKind k : allControllerKinds())
    if (!traitsOf(k).open_loop) kinds.push_back(k);
  return kinds;
}

std::unique_ptr<Controller> makeController(const ControllerSettings& settings,
                                           const model::DemParameters& estimate,
                                           std::vector<Reference> references) {
  const ControllerKind kind = settings.kind;
  const std::string name = nameOf(kind);
  switch (kind) {
    case ControllerKind::Fsmpid:
      return std::make_unique<SlidingModePidController>(name, estimate, std::move(references),
                                                        settings.sliding_mode, settings.fuzzy);
    case ControllerKind::Smpid:
      return std::make_unique<SlidingModePidController>(name, estimate, std::move(references),
                                                        settings.sliding_mode, settings.smpid);
    case ControllerKind::FsmpidLiteral:
      return std::make_unique<SlidingModePidController>(name, estimate, std::move(references),
                                                        settings.sliding_mode, settings.fuzzy,
                                                        settings.literal);
    case ControllerKind::Pid:
      return std::make_unique<PidController>(estimate, std::move(references), settings.pid);
    case ControllerKind::Ctc:
      return std::make_unique<ComputedTorqueController>(estimate, std::move(references),
                                                        settings.ctc);
    case ControllerKind::GjmRmrc: {
      if (!settings.rmrc)
        throw std::invalid_argument("gjm-rmrc needs the arm's parameters and its initial pose");
      if (!isJointLaw(settings.rmrc_joint_law))
        throw std::invalid_argument("gjm-rmrc: joint law " + nameOf(settings.rmrc_joint_law) +
                                    " is not a joint law (known: " + joinedNames(jointLawKinds()) +
                                    ")");
      ControllerSettings joint = settings;
      joint.kind = settings.rmrc_joint_law;
      joint.rmrc.reset();
      return std::make_unique<GjmRmrcController>(
          *settings.rmrc, makeController(joint, estimate, std::move(references)));
    }
    case ControllerKind::OpenLoop:
      break;
  }
  throw std::invalid_argument(
      "controller kind " + name +
      " is prescribed torque, not a controller (known: " + joinedNames(controllerKinds()) + ")");
}

}  // namespace spacearm::control
