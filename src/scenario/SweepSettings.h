// How `spacearm sweep` draws its plants around the controller's model (the [sweep] table).
#pragma once

#include <cstdint>
#include <string>
#include <vector>

namespace spacearm::scenario {

// The parameters a sweep can draw: each body's mass, its inertia tensor (scaled as a whole, so
// it stays positive definite) and its lengths (its L and R vectors, scaled together).
inline const std::vector<std::string>& sweepParameterNames() {
  static const std::vector<std::string> names = {"mass", "inertia", "length"};
  return names;
}

// How the factors are drawn (sweep/PlantDraws.h): uniform over +-spread, or a normal of sigma
// spread / 3 truncated at +-spread.
inline const std::vector<std::string>& sweepDistributionNames() {
  static const std::vector<std::string> names = {"uniform", "normal"};
  return names;
}

struct SweepSettings {
  long runs = 20;       // runs per controller
  double spread = 0.2;  // each factor within [1 - spread, 1 + spread]
  std::uint64_t seed = 1;
  std::vector<std::string> parameters = sweepParameterNames();  // in this order
  std::string distribution = "uniform";                         // sweepDistributionNames()
};

// The bounds the loader and the command line check: a spread below 1 keeps every factor
// positive, so masses and inertias stay physical.
inline constexpr long kMaxSweepRuns = 100000;
inline constexpr double kMaxSweepSpread = 0.95;
inline constexpr std::uint64_t kMaxSweepSeed = std::uint64_t{1} << 53;  // exact in TOML and JSON

}  // namespace spacearm::scenario
