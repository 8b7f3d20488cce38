// V, V_M and their rates from S, dS, K_D, M*, dM*/dt.
#include "control/Lyapunov.h"

namespace spacearm::control {

Eigen::VectorXd slidingSurfaceRate(const VectorRef& e, const VectorRef& de, const VectorRef& dde,
                                   const VectorRef& KP, const VectorRef& KD, const VectorRef& KI,
                                   const VectorRef& dKP, const VectorRef& dKD) {
  return KD.cwiseProduct(dde) + KP.cwiseProduct(de) + KI.cwiseProduct(e) + dKD.cwiseProduct(de) +
         dKP.cwiseProduct(e);
}

SurfaceRates surfaceRates(const ControlOutput& out, const VectorRef& ddq) {
  SurfaceRates r;
  const Eigen::VectorXd dde = out.ddqd - ddq;
  r.dKP = out.KP_e.cwiseProduct(out.de) + out.KP_de.cwiseProduct(dde);
  r.dKD = out.KD_e.cwiseProduct(out.de) + out.KD_de.cwiseProduct(dde);
  r.dS = slidingSurfaceRate(out.e, out.de, dde, out.KP, out.KD, out.KI, r.dKP, r.dKD);
  return r;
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
                           const VectorRef& dKD, const MatrixRef& Mstar, const MatrixRef& dMstar) {
  const Eigen::VectorXd s = S.cwiseQuotient(KD);
  const Eigen::VectorXd ds = (dS - dKD.cwiseProduct(s)).cwiseQuotient(KD);
  return s.dot(Mstar * ds) + 0.5 * s.dot(dMstar * s);
}

}  // namespace spacearm::control
