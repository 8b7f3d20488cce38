// The desired angle, rate and acceleration of one joint at one instant.
#pragma once

namespace spacearm::control {

// q_d, dq_d, ddq_d at one instant.
struct ReferenceSample {
  double qd = 0.0;
  double dqd = 0.0;
  double ddqd = 0.0;
};

}  // namespace spacearm::control
