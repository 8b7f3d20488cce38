// The seeded draws of a sweep: run k's plant from (seed, k) alone, with the same bits everywhere.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "model/ManipulatorParameters.h"
#include "scenario/SweepSettings.h"

namespace spacearm::sweep {

// SplitMix64 (Steele, Lea and Flood 2014): its output is fixed by its few lines, unlike the
// standard library's distributions, so draws are the same with every compiler and library.
class SplitMix64 {
 public:
  explicit SplitMix64(std::uint64_t state) : state_(state) {}
  std::uint64_t next();

 private:
  std::uint64_t state_;
};

// The SplitMix64 finalizer of z (the output function of next()).
std::uint64_t mix64(std::uint64_t z);

// The 53 high bits of x as a double in [0, 1): exact, no rounding.
double unitInterval(std::uint64_t x);

// Run k's own seed: output k (from 0) of SplitMix64 seeded with the sweep's seed, computed
// directly, so a shard reaches run k without drawing the runs before it.
std::uint64_t runSeed(std::uint64_t sweep_seed, long k);

// The factors of one run, one per body for each parameter, in the order the stream gives them:
// every body's mass factor, then every body's inertia factor, then every body's length factor.
// All three are always drawn, so leaving a parameter out changes none of the others.
struct PlantFactors {
  std::vector<double> mass, inertia, length;
};

// How a factor is drawn from the stream (the [sweep] table's `distribution`):
// - "uniform": 1 + spread (2u - 1), u from unitInterval: uniform over [1 - spread, 1 + spread);
// - "normal": 1 + (spread / 3) z, z approximately standard normal as the Irwin-Hall sum of twelve
//   u less 6 (arithmetic only, so the same bits everywhere, unlike a libm's log and cos), drawn
//   again while |z| > 3: a normal truncated at +-3 sigma = +-spread.
PlantFactors drawFactors(std::uint64_t run_seed, std::size_t bodies, double spread,
                         const std::string& distribution = "uniform");

// The model with the chosen parameters scaled (mass, the inertia tensor as a whole, the L and R
// vectors); the others as in the model. Factors are positive (spread < 1): a valid system stays
// one.
model::ManipulatorParameters drawnPlant(const model::ManipulatorParameters& model,
                                        const PlantFactors& f,
                                        const std::vector<std::string>& parameters);

// The columns of the drawn parameters, one per body and chosen parameter: "m0".. (kg), "I0_zz"..
// (kg m^2, the zz entry of the scaled tensor), "len0".. (m, |L_i| + |R_i|); body 0 is the base.
std::vector<std::string> drawColumns(std::size_t bodies,
                                     const std::vector<std::string>& parameters);
// Their values for a drawn plant, in the order of drawColumns.
std::vector<double> drawValues(const model::ManipulatorParameters& plant,
                               const std::vector<std::string>& parameters);

}  // namespace spacearm::sweep
