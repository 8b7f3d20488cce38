// SplitMix64, its map to [0, 1) and the plant it gives.
#include "sweep/PlantDraws.h"

#include <algorithm>
#include <stdexcept>

namespace spacearm::sweep {

namespace {
constexpr std::uint64_t kGolden = 0x9E3779B97F4A7C15ull;  // SplitMix64's increment

bool chosen(const std::vector<std::string>& parameters, const char* name) {
  return std::find(parameters.begin(), parameters.end(), name) != parameters.end();
}
}  // namespace

std::uint64_t mix64(std::uint64_t z) {
  z = (z ^ (z >> 30)) * 0xBF58476D1CE4E5B9ull;
  z = (z ^ (z >> 27)) * 0x94D049BB133111EBull;
  return z ^ (z >> 31);
}

std::uint64_t SplitMix64::next() {
  state_ += kGolden;
  return mix64(state_);
}

double unitInterval(std::uint64_t x) {
  return static_cast<double>(x >> 11) * 0x1.0p-53;
}

std::uint64_t runSeed(std::uint64_t sweep_seed, long k) {
  // Unsigned arithmetic wraps modulo 2^64, as the generator's own state does.
  return mix64(sweep_seed + (static_cast<std::uint64_t>(k) + 1) * kGolden);
}

PlantFactors drawFactors(std::uint64_t run_seed, std::size_t bodies, double spread,
                         const std::string& distribution) {
  const bool normal = distribution == "normal";
  if (!normal && distribution != "uniform")
    throw std::invalid_argument("drawFactors: no distribution \"" + distribution + "\"");
  SplitMix64 g(run_seed);
  const auto irwinHall = [&] {
    double z;
    do {
      double sum = 0;
      for (int k = 0; k < 12; ++k) sum += unitInterval(g.next());
      z = sum - 6;
    } while (z > 3 || z < -3);
    return z;
  };
  PlantFactors f;
  for (auto* v : {&f.mass, &f.inertia, &f.length})
    for (std::size_t i = 0; i < bodies; ++i)
      v->push_back(normal ? 1 + spread / 3 * irwinHall()
                          : 1 + spread * (2 * unitInterval(g.next()) - 1));
  return f;
}

model::ManipulatorParameters drawnPlant(const model::ManipulatorParameters& model,
                                        const PlantFactors& f,
                                        const std::vector<std::string>& parameters) {
  model::ManipulatorParameters p = model;
  for (std::size_t i = 0; i < p.bodies.size(); ++i) {
    auto& b = p.bodies[i];
    if (chosen(parameters, "mass")) b.mass *= f.mass[i];
    if (chosen(parameters, "inertia")) b.inertia *= f.inertia[i];
    if (chosen(parameters, "length")) {
      b.L *= f.length[i];
      b.R *= f.length[i];
    }
  }
  return p;
}

std::vector<std::string> drawColumns(std::size_t bodies,
                                     const std::vector<std::string>& parameters) {
  std::vector<std::string> out;
  if (chosen(parameters, "mass"))
    for (std::size_t i = 0; i < bodies; ++i) out.push_back("m" + std::to_string(i));
  if (chosen(parameters, "inertia"))
    for (std::size_t i = 0; i < bodies; ++i) out.push_back("I" + std::to_string(i) + "_zz");
  if (chosen(parameters, "length"))
    for (std::size_t i = 0; i < bodies; ++i) out.push_back("len" + std::to_string(i));
  return out;
}

std::vector<double> drawValues(const model::ManipulatorParameters& plant,
                               const std::vector<std::string>& parameters) {
  std::vector<double> out;
  if (chosen(parameters, "mass"))
    for (const auto& b : plant.bodies) out.push_back(b.mass);
  if (chosen(parameters, "inertia"))
    for (const auto& b : plant.bodies) out.push_back(b.inertia(2, 2));
  if (chosen(parameters, "length"))
    for (const auto& b : plant.bodies) out.push_back(b.L.norm() + b.R.norm());
  return out;
}

}  // namespace spacearm::sweep
