// The paper's V = 1/2 S^T S (Eqs. 26, 44), the inertia-weighted V_M, and their rates.
#pragma once

#include <Eigen/Core>

namespace spacearm::control {

using VectorRef = Eigen::Ref<const Eigen::VectorXd>;
using MatrixRef = Eigen::Ref<const Eigen::MatrixXd>;

// dS/dt = K_D dde + K_P de + K_I e, neglecting the rates of the gains (all vectors size n, gains
// the diagonals).
Eigen::VectorXd slidingSurfaceRate(const VectorRef& e, const VectorRef& de, const VectorRef& dde,
                                   const VectorRef& KP, const VectorRef& KD, const VectorRef& KI);

// V = 1/2 S^T S (Eq. 26) and dV/dt = S^T dS (Eq. 28).
double slidingLyapunov(const VectorRef& S);
double slidingLyapunovRate(const VectorRef& S, const VectorRef& dS);

// V_M = 1/2 s^T M* s with s = K_D^-1 S: the function that decreases for fixed gains on an exact
// model (dV_M/dt = -s^T (k1 K_D s + k2 sat(S/delta)) there, as dM*/dt - 2 C* is skew).
double inertiaLyapunov(const VectorRef& S, const VectorRef& KD, const MatrixRef& Mstar);
// dV_M/dt = s^T M* ds + 1/2 s^T dM*/dt s with ds = K_D^-1 dS (the rate of K_D neglected).
double inertiaLyapunovRate(const VectorRef& S, const VectorRef& dS, const VectorRef& KD,
                           const MatrixRef& Mstar, const MatrixRef& dMstar);

}  // namespace spacearm::control
