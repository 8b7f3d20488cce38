// The dynamically equivalent manipulator (DEM) and Eq. (11), the map that builds it.
#pragma once

#include <Eigen/Core>
#include <vector>

#include "model/ManipulatorParameters.h"

namespace spacearm::model {

// One DEM link i'. Its frame stays parallel to body i of the free-floating system; vectors are in
// that frame. J'_1 is the passive spherical joint at the fixed pivot C0.
struct DemLink {
  Eigen::Vector3d W = Eigen::Vector3d::Zero();   // J'_i -> J'_{i+1} (last: -> end effector), m
  Eigen::Vector3d lc = Eigen::Vector3d::Zero();  // J'_i -> C'_i, m
  double mass = 1.0;                             // m'_i, kg
  Eigen::Matrix3d inertia = Eigen::Matrix3d::Identity();  // I'_i = I_i about C'_i, kg m^2
};

struct DemParameters {
  std::vector<DemLink> links;               // links[0] = 1' (on the pivot), then 2', 3', ...
  std::vector<Eigen::Vector3d> joint_axes;  // as ManipulatorParameters::joint_axes

  int activeJointCount() const { return static_cast<int>(links.size()) - 1; }
};

// Eq. (11) in the form of Liang, Xu and Bergerman (1998), which reproduces Table 5 exactly:
// with M the total mass and S_i = m_1 + ... + m_i,
//   m'_i = m_i M^2 / (S_{i-1} S_i),  W_1 = R_1 m_1 / M,  W_i = (R_i S_i + L_i S_{i-1}) / M,
//   l_c1 = 0,  l_ci = L_i S_{i-1} / M,  I'_i = I_i.
// m'_1 is left at m_1 (Table 5 prints 4): its centre of mass sits on the pivot, so it has no
// effect.
DemParameters mapToDem(const ManipulatorParameters& p);

// Table 5 as printed (3 digits), for comparison only: the model never uses these values.
struct PrintedDemLink {
  double W, lc, m, I;
};
std::vector<PrintedDemLink> printedTable5();

}  // namespace spacearm::model
