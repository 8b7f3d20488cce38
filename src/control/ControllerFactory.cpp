// Kind name -> controller.
#include "control/ControllerFactory.h"

#include <stdexcept>
#include <utility>

namespace spacearm::control {

std::vector<std::string> controllerKinds() {
  return {"fsmpid", "smpid", "pid", "ctc", "fsmpid-literal"};
}

std::unique_ptr<Controller> makeController(const ControllerSettings& settings,
                                           const model::DemParameters& estimate,
                                           std::vector<Reference> references) {
  const std::string& kind = settings.kind;
  if (kind == "fsmpid")
    return std::make_unique<SlidingModePidController>(kind, estimate, std::move(references),
                                                      settings.sliding_mode, settings.fuzzy);
  if (kind == "smpid")
    return std::make_unique<SlidingModePidController>(kind, estimate, std::move(references),
                                                      settings.sliding_mode, settings.smpid);
  if (kind == "fsmpid-literal")
    return std::make_unique<SlidingModePidController>(kind, estimate, std::move(references),
                                                      settings.sliding_mode, settings.fuzzy,
                                                      settings.literal);
  if (kind == "pid")
    return std::make_unique<PidController>(estimate, std::move(references), settings.pid);
  if (kind == "ctc")
    return std::make_unique<ComputedTorqueController>(estimate, std::move(references),
                                                      settings.ctc);
  std::string known;
  for (const auto& k : controllerKinds()) known += (known.empty() ? "" : ", ") + k;
  if (kind == "open-loop")
    throw std::invalid_argument(
        "controller kind open-loop is prescribed torque, not a controller (known: " + known + ")");
  throw std::invalid_argument("unknown controller kind '" + kind + "' (known: " + known + ")");
}

}  // namespace spacearm::control
