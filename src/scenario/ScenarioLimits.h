// The bounds on a scenario's numbers: they keep every run finite in work and memory
// (docs/command-line.md, "Limits").
#pragma once

#include <limits>

#include "scenario/LocatedToml.h"

namespace spacearm::scenario {

inline constexpr double kMaxTime = 1e5;     // s: any time or duration
inline constexpr double kMaxRows = 1e6;     // output rows of a run (duration / output_interval)
inline constexpr double kMaxSamples = 1e7;  // control samples of a sampled run (duration * rate)
inline constexpr double kMaxTorque = 1e6;   // N m: prescribed torques and disturbances
inline constexpr double kMaxForce = 1e6;    // N: external forces
inline constexpr double kMaxAngle = 1e3;    // rad: joint angles and reference values
inline constexpr double kMaxRate = 1e3;     // rad/s: joint and base rates
inline constexpr double kMaxAcceleration = 1e6;  // rad/s^2: reference accelerations
inline constexpr double kMaxFrequency = 1e4;     // rad/s: sinusoids
inline constexpr double kMaxMass = 1e9;          // kg
inline constexpr double kMaxInertia = 1e12;      // kg m^2
inline constexpr double kMaxLength = 1e3;        // m
inline constexpr double kMaxGain = 1e6;          // gains and gain ranges
inline constexpr int kMaxArmLinks = 32;
inline constexpr NumberRange kTime = closed(0, kMaxTime, "s");
inline constexpr NumberRange kAnyTorque = closed(-kMaxTorque, kMaxTorque, "N m");
inline constexpr NumberRange kAnyForce = closed(-kMaxForce, kMaxForce, "N");
inline constexpr NumberRange kAnyAngle = closed(-kMaxAngle, kMaxAngle, "rad");
inline constexpr NumberRange kAnyRate = closed(-kMaxRate, kMaxRate, "rad/s");
inline constexpr NumberRange kGain = closed(0, kMaxGain);

// A vector or quaternion already unit to the last few bits is kept as it is: normalising it
// again can move its last digit, and a resolved scenario (ScenarioWriter) must read back to the
// same numbers.
inline constexpr double kUnitNormSlack = 4 * std::numeric_limits<double>::epsilon();

}  // namespace spacearm::scenario
