// The paper's V = 1/2 S^T S (Eqs. 26, 44), the inertia-weighted V_M, and their rates.
#pragma once

#include <Eigen/Core>

#include "control/Controller.h"

namespace spacearm::control {

using VectorRef = Eigen::Ref<const Eigen::VectorXd>;
using MatrixRef = Eigen::Ref<const Eigen::MatrixXd>;

// dS/dt = K_D dde + K_P de + K_I e + dK_D/dt de + dK_P/dt e for S = K_D de + K_P e + z with
// dz = K_I e (all vectors size n, gains the diagonals; dKP, dKD the gains' time rates).
Eigen::VectorXd slidingSurfaceRate(const VectorRef& e, const VectorRef& de, const VectorRef& dde,
                                   const VectorRef& KP, const VectorRef& KD, const VectorRef& KI,
                                   const VectorRef& dKP, const VectorRef& dKD);

// The rates of a controller's gains and S at its output, given the plant's joint acceleration
// (dde = ddq_d - ddq): the scheduled gains move with (e, de), dK/dt = K_e de + K_de dde.
struct SurfaceRates {
  Eigen::VectorXd dKP, dKD, dS;
};
SurfaceRates surfaceRates(const ControlOutput& out, const VectorRef& ddq);

// V = 1/2 S^T S (Eq. 26) and dV/dt = S^T dS (Eq. 28).
double slidingLyapunov(const VectorRef& S);
double slidingLyapunovRate(const VectorRef& S, const VectorRef& dS);

// V_M = 1/2 s^T M* s with s = K_D^-1 S: the function that decreases for fixed gains on an exact
// model (dV_M/dt = -s^T (k1 K_D s + k2 sat(S/delta)) there, as dM*/dt - 2 C* is skew).
double inertiaLyapunov(const VectorRef& S, const VectorRef& KD, const MatrixRef& Mstar);
// dV_M/dt = s^T M* ds + 1/2 s^T dM*/dt s with ds = K_D^-1 (dS - dK_D/dt s).
double inertiaLyapunovRate(const VectorRef& S, const VectorRef& dS, const VectorRef& KD,
                           const VectorRef& dKD, const MatrixRef& Mstar, const MatrixRef& dMstar);

}  // namespace spacearm::control
