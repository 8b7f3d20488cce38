// Fuzz build only, force-included into src/sim/Simulation.cpp (tests/fuzz/CMakeLists.txt): there,
// under `using namespace SimTK`, `Eigen::` is ambiguous between the library and SimTK's class
// Eigen (clang rejects it; gcc picks the namespace). The alias makes it the library, as
// src/plant/Plant.cpp does itself. Remove this file once Simulation.cpp has the alias.
#pragma once

#include <Eigen/Core>

namespace spacearm::sim {
namespace Eigen = ::Eigen;
}  // namespace spacearm::sim
