// The open-loop runs that check a system's model: free-floating plant against its DEM, and a coast.
#pragma once

#include <string>

#include "scenario/Scenario.h"

namespace spacearm::scenario {

// For any system: the same sinusoidal torques from a bent, moving pose on the free-floating plant
// and on its DEM (their traces must agree: the DEM's premise), and the free-floating plant
// coasting torque-free from the same pose (the centre of mass, the angular momentum and the
// kinetic energy must keep their initial values). `name` prefixes the runs' names.
struct VerificationCases {
  Scenario free_floating, dem, coast;
  std::string equivalence_name, conservation_name;  // the pair's and the coast's, for titles
};

// The integrator accuracy of the cases made for a system (under DOP853, as the embedded open-loop
// cases): the paper's embedded ones run at 1e-12 for 20 s; these run 3 s at 1e-11, which
// measures the equivalence to about 1e-11 rad on the 6-joint servicing arm (the bound checked is
// 1e-8) at a small part of the cost.
inline constexpr double kVerificationAccuracy = 1e-11;

// The paper's system gets the embedded open-loop-sinusoid-* and open-loop-coast-free-floating
// cases (20 s); any other gets cases made for its own inertias (see verificationTorques), of
// `duration` seconds.
VerificationCases verificationCases(const model::ManipulatorParameters& system,
                                    const std::string& name, double duration = 3.0);

// The torque amplitude per joint: half the joint's own reduced inertia M*_kk at the starting
// pose, so every joint accelerates at about 0.5 rad/s^2 whatever the arm's size.
std::vector<double> verificationTorques(const model::ManipulatorParameters& system,
                                        const Eigen::VectorXd& q0);

}  // namespace spacearm::scenario
