// V, V_M and their rates from S, dS, K_D, M*, dM*/dt.
#include "control/Lyapunov.h"

namespace spacearm::control {

Eigen::VectorXd slidingSurfaceRate(const VectorRef& e, const VectorRef& de, const VectorRef& dde,
                                   const VectorRef& KP, const VectorRef& KD, const VectorRef& KI) {
  return KD.cwiseProduct(dde) + KP.cwiseProduct(de) + KI.cwiseProduct(e);
}

double slidingLyapunov(const VectorRef& S) {
  return 0.5 * S.squaredNorm();
}

double slidingLyapunovRate(const VectorRef& S, const VectorRef& dS) {
  return S.dot(dS);
}

double inertiaLyapunov(const VectorRef& S, const VectorRef& KD, const MatrixRef& Mstar) {
  const Eigen::VectorXd s = S.cwiseQuotient(KD);
  return 0.5 * s.dot(Mstar * s);
}

double inertiaLyapunovRate(const VectorRef& S, const VectorRef& dS, const VectorRef& KD,
                           const MatrixRef& Mstar, const MatrixRef& dMstar) {
  const Eigen::VectorXd s = S.cwiseQuotient(KD);
  const Eigen::VectorXd ds = dS.cwiseQuotient(KD);
  return s.dot(Mstar * ds) + 0.5 * s.dot(dMstar * s);
}

}  // namespace spacearm::control
