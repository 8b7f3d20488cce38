// Kind name -> controller.
#include "control/ControllerFactory.h"

#include <stdexcept>
#include <utility>

#include "base/JoinedText.h"

namespace spacearm::control {

namespace {

struct ControllerEntry {
  const char* kind;
  const char* description;
};

const std::vector<ControllerEntry>& controllerCatalog() {
  static const std::vector<ControllerEntry> catalog = {
      {"fsmpid",
       "the paper's law: sliding-mode PID of Eqs. (13-22), K_P, K_D and K_I scheduled by the fuzzy "
       "rules of Tables 1-3, on the controller's DEM model"},
      {"smpid",
       "the same sliding-mode PID law with fixed gains, the centre of the ranges (K_P = 8, K_D = "
       "4, K_I = 8)"},
      {"pid", "model-free joint PID with fixed gains (K_P = 10, K_D = 4, K_I = 25/3)"},
      {"ctc",
       "computed torque on the controller's reduced model, error poles at (s + w)^3, w = 4.5 "
       "rad/s"},
      {"fsmpid-literal",
       "fsmpid with the printed reference rate dq_r = lambda1 dq_d + lambda2 e + lambda3 int e "
       "read literally (docs/readings.md)"},
  };
  return catalog;
}

}  // namespace

std::vector<std::string> controllerKinds() {
  std::vector<std::string> kinds;
  for (const ControllerEntry& e : controllerCatalog()) kinds.push_back(e.kind);
  return kinds;
}

std::string controllerDescription(const std::string& kind) {
  for (const ControllerEntry& e : controllerCatalog())
    if (kind == e.kind) return e.description;
  return "";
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
  const std::string known = base::joined(controllerKinds(), ", ");
  if (kind == "open-loop")
    throw std::invalid_argument(
        "controller kind open-loop is prescribed torque, not a controller (known: " + known + ")");
  throw std::invalid_argument("unknown controller kind '" + kind + "' (known: " + known + ")");
}

}  // namespace spacearm::control
