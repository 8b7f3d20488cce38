// Eq. (11): the free-floating parameters mapped to the DEM's.
#include "model/DemParameters.h"

namespace spacearm::model {

DemParameters mapToDem(const ManipulatorParameters& p) {
  const double M = p.totalMass();
  DemParameters dem;
  dem.joint_axes = p.joint_axes;
  double S_prev = 0;  // S_{i-1}
  for (std::size_t i = 0; i < p.bodies.size(); ++i) {
    const BodyParameters& b = p.bodies[i];
    const double S = S_prev + b.mass;  // S_i
    DemLink link;
    link.inertia = b.inertia;
    if (i == 0) {
      link.mass = b.mass;
      link.W = b.R * b.mass / M;
      link.lc.setZero();
    } else {
      link.mass = b.mass * M * M / (S_prev * S);
      link.W = (b.R * S + b.L * S_prev) / M;
      link.lc = b.L * S_prev / M;
    }
    dem.links.push_back(link);
    S_prev = S;
  }
  return dem;
}

std::vector<PrintedDemLink> printedTable5() {
  return {{0.333, 0, 4, 0.4}, {0.750, 0.333, 1.8, 0.1}, {0.917, 0.417, 1.2, 0.1}};
}

}  // namespace spacearm::model
