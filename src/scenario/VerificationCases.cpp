// Verification runs made for a system's own inertias, or the paper's embedded ones.
#include "scenario/VerificationCases.h"

#include "model/DemParameters.h"
#include "model/ReducedDynamics.h"
#include "scenario/EmbeddedScenarios.h"

namespace spacearm::scenario {
namespace {

// A pose away from every singular stretch and a motion of every joint: alternating signs so
// neighbouring links fold against each other.
Eigen::VectorXd startPose(int n) {
  const double q[] = {0.3, -0.4, 0.5, -0.3, 0.4, -0.2};
  Eigen::VectorXd v(n);
  for (int k = 0; k < n; ++k) v[k] = q[k % 6];
  return v;
}

Eigen::VectorXd startRates(int n) {
  const double dq[] = {0.2, -0.3, 0.25, -0.15, 0.3, -0.2};
  Eigen::VectorXd v(n);
  for (int k = 0; k < n; ++k) v[k] = dq[k % 6];
  return v;
}

Scenario base(const model::ManipulatorParameters& system, const std::string& name,
              const std::string& what, double duration) {
  Scenario s;
  s.name = name + "-" + what;
  s.source = "derived:" + name;
  s.system = system;
  s.controllers = {control::ControllerKind::OpenLoop};
  s.run.duration = duration;
  s.run.output_interval = 0.01;
  s.run.integrator.method = sim::IntegratorMethod::Dop853;
  s.run.integrator.accuracy = kVerificationAccuracy;
  const int n = system.armLinkCount();
  s.initial.q = startPose(n);
  s.initial.dq = startRates(n);
  return s;
}

}  // namespace

std::vector<double> verificationTorques(const model::ManipulatorParameters& system,
                                        const Eigen::VectorXd& q0) {
  const model::DemParameters dem = model::mapToDem(system);
  model::ReducedDynamics r(dem);
  model::computeReducedDynamics(dem, q0, Eigen::VectorXd::Zero(q0.size()), r);
  std::vector<double> a;
  for (int k = 0; k < q0.size(); ++k) a.push_back(0.5 * r.M(k, k));
  return a;
}

VerificationCases verificationCases(const model::ManipulatorParameters& system,
                                    const std::string& name, double duration) {
  if (model::sameSystem(system, model::table4()))
    return {embeddedScenario("open-loop-sinusoid-free-floating"),
            embeddedScenario("open-loop-sinusoid-dem"),
            embeddedScenario("open-loop-coast-free-floating"), "open-loop-sinusoid",
            "open-loop-coast"};
  VerificationCases v;
  v.free_floating = base(system, name, "sinusoid-free-floating", duration);
  v.free_floating.description =
      "Sinusoidal torques on every joint from a bent, moving pose; compare with the DEM plant.";
  const int n = system.armLinkCount();
  const std::vector<double> amplitude = verificationTorques(system, v.free_floating.initial.q);
  v.free_floating.torques.resize(n);
  for (int k = 0; k < n; ++k)
    v.free_floating.torques[k].sinusoids = {{amplitude[k], 1.0 + 0.3 * k, 0.2 * k}};
  v.dem = v.free_floating;
  v.dem.name = name + "-sinusoid-dem";
  v.dem.plant = plant::PlantKind::Dem;
  v.dem.description = "The DEM twin of " + v.free_floating.name + " (same torques and start).";
  v.coast = base(system, name, "coast-free-floating", duration);
  v.coast.description = "No torque; the arm starts with joint rates and coasts.";
  v.coast.torques.resize(n);
  v.equivalence_name = name + "-sinusoid";
  v.conservation_name = name + "-coast";
  return v;
}

}  // namespace spacearm::scenario
