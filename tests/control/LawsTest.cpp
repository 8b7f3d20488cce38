// The control laws against closed forms and against the closed loop on the exact reduced model.
#include <gtest/gtest.h>

#include <Eigen/Cholesky>
#include <Eigen/Core>
#include <cmath>
#include <memory>
#include <random>
#include <vector>

#include "control/ControllerFactory.h"
#include "control/Lyapunov.h"
#include "model/DemParameters.h"
#include "model/ManipulatorParameters.h"
#include "model/ReducedDynamics.h"

namespace spacearm::control {
namespace {

model::DemParameters nominal() {
  return model::mapToDem(model::table4());
}

std::vector<Reference> smoothReferences() {
  return {SinusoidReference{0.3, 1.5, 0.4, 0.2}, SinusoidReference{-0.2, 0.8, 1.1, 0.5}};
}

std::unique_ptr<Controller> make(const std::string& kind, const model::DemParameters& dem,
                                 std::vector<Reference> references,
                                 RobustTerm robust = RobustTerm::Saturation) {
  ControllerSettings settings;
  settings.kind = controllerKindNamed(kind).value();
  settings.sliding_mode.robust_term = robust;
  return makeController(settings, dem, std::move(references));
}

ControlInput input(double t, Eigen::VectorXd q, Eigen::VectorXd dq, Eigen::VectorXd z) {
  ControlInput in;
  in.t = t;
  in.q = std::move(q);
  in.dq = std::move(dq);
  in.z = std::move(z);
  return in;
}

struct Dynamics {
  Eigen::MatrixXd M, C;
  std::vector<Eigen::MatrixXd> dM;
};
Dynamics reduced(const model::DemParameters& dem, const Eigen::VectorXd& q,
                 const Eigen::VectorXd& dq) {
  model::ReducedDynamics r(dem);
  model::computeReducedDynamics(dem, q, dq, r);
  return {r.M, r.C, r.dM};
}

Eigen::VectorXd sat(const Eigen::VectorXd& x) {
  return x.cwiseMax(-1.0).cwiseMin(1.0);
}

TEST(Laws, ZeroErrorGivesTheModelFeedforward) {
  const auto dem = nominal();
  const auto refs = smoothReferences();
  for (const char* kind : {"fsmpid", "smpid", "ctc"}) {
    auto c = make(kind, dem, refs);
    for (double t : {0.0, 0.9, 3.1}) {
      Eigen::VectorXd q(2), dq(2), ddq(2);
      for (int i = 0; i < 2; ++i) {
        const ReferenceSample r = refs[i].at(t);
        q(i) = r.qd;
        dq(i) = r.dqd;
        ddq(i) = r.ddqd;
      }
      ControlOutput out;
      c->evaluate(input(t, q, dq, Eigen::VectorXd::Zero(2)), out);
      const Dynamics d = reduced(dem, q, dq);
      // e = de = z = 0: S = 0, dq_r = dq_d, ddq_r = ddq_d.
      const Eigen::VectorXd expected = d.M * ddq + d.C * dq;
      EXPECT_LT((out.tau - expected).norm(), 1e-12) << kind << " t = " << t;
      EXPECT_LT(out.S.norm(), 1e-15);
      EXPECT_LT(out.dz.norm(), 1e-15);
    }
  }
  // The PID law has no model: zero error, zero torque.
  auto pid = make("pid", dem, refs);
  ControlOutput out;
  const ReferenceSample r0 = refs[0].at(1), r1 = refs[1].at(1);
  pid->evaluate(input(1, Eigen::Vector2d(r0.qd, r1.qd), Eigen::Vector2d(r0.dqd, r1.dqd),
                      Eigen::VectorXd::Zero(2)),
                out);
  EXPECT_LT(out.tau.norm(), 1e-15);
}

TEST(Laws, SlidingModeTorqueInClosedFormWhenOnlyTheIntegralIsNonzero) {
  // q = q_d, dq = dq_d: S = z, dq_r = dq_d + z / K_D, ddq_r = ddq_d (smpid: K_D = 4), so
  // tau = M* ddq_d + C* (dq_d + z/4) + k1 z + k2 f(z / delta).
  const auto dem = nominal();
  const auto refs = smoothReferences();
  const double t = 0.7;
  Eigen::VectorXd q(2), dq(2), ddq(2);
  for (int i = 0; i < 2; ++i) {
    q(i) = refs[i].at(t).qd;
    dq(i) = refs[i].at(t).dqd;
    ddq(i) = refs[i].at(t).ddqd;
  }
  const Eigen::Vector2d z(0.3, -0.02);  // beyond the boundary layer, and inside it
  const Dynamics d = reduced(dem, q, dq);
  const Eigen::VectorXd base = d.M * ddq + d.C * (dq + z / 4) + 1.0 * z;

  ControlOutput out;
  make("smpid", dem, refs)->evaluate(input(t, q, dq, z), out);
  EXPECT_LT((out.tau - (base + Eigen::Vector2d(0.1, -0.1 * 0.02 / 0.05))).norm(), 1e-12);
  make("smpid", dem, refs, RobustTerm::Sign)->evaluate(input(t, q, dq, z), out);
  EXPECT_LT((out.tau - (base + Eigen::Vector2d(0.1, -0.1))).norm(), 1e-12);
}

TEST(Laws, RobustTermSaturatesAtK2) {
  const auto dem = nominal();
  std::mt19937 rng(7);
  std::uniform_real_distribution<double> u(-1, 1);
  for (const char* kind : {"fsmpid", "smpid", "fsmpid-literal"}) {
    auto c = make(kind, dem, smoothReferences());
    const double sign = std::string(kind) == "fsmpid-literal" ? -1.0 : 1.0;
    int saturated = 0, inside = 0;
    for (int trial = 0; trial < 200; ++trial) {
      const double scale = trial % 2 ? 1.0 : 0.01;  // half of them near the surface
      const Eigen::Vector2d q(u(rng), u(rng)), dq(scale * u(rng), scale * u(rng));
      Eigen::VectorXd z = Eigen::VectorXd::Zero(c->integralStateSize());
      z(0) = scale * u(rng);
      ControlOutput out;
      c->evaluate(input(2 * std::abs(u(rng)), q, dq, z), out);
      const Dynamics d = reduced(dem, q, dq);
      const Eigen::VectorXd robust = out.tau - d.M * out.ddqr - d.C * out.dqr - out.S;
      const Eigen::VectorXd expected = sign * 0.1 * sat(out.S / 0.05);
      EXPECT_LT((robust - expected).norm(), 1e-11) << kind;
      EXPECT_LE(robust.cwiseAbs().maxCoeff(), 0.1 + 1e-12);
      for (int i = 0; i < 2; ++i) (std::abs(out.S(i)) > 0.05 ? saturated : inside)++;
    }
    EXPECT_GT(saturated, 0);
    EXPECT_GT(inside, 0);
  }
}

TEST(Laws, SlotineLiReferenceVelocityMatchesSButThePrintedOneDoesNot) {
  const auto dem = nominal();
  std::mt19937 rng(11);
  std::uniform_real_distribution<double> u(-1, 1);
  for (const char* kind : {"fsmpid", "smpid", "pid", "ctc", "fsmpid-literal"}) {
    auto c = make(kind, dem, smoothReferences());
    double worst = 0;
    for (int trial = 0; trial < 50; ++trial) {
      const double t = 3 * std::abs(u(rng));
      const Eigen::Vector2d q(u(rng), u(rng)), dq(u(rng), u(rng));
      Eigen::VectorXd z(c->integralStateSize());
      for (int i = 0; i < z.size(); ++i) z(i) = u(rng);
      ControlOutput out;
      c->evaluate(input(t, q, dq, z), out);
      // S from its definition (Eq. 14) with the reported gains; ctc's integral state is int e.
      const Eigen::Vector2d e(smoothReferences()[0].at(t).qd - q(0),
                              smoothReferences()[1].at(t).qd - q(1));
      const Eigen::Vector2d de(smoothReferences()[0].at(t).dqd - dq(0),
                               smoothReferences()[1].at(t).dqd - dq(1));
      const Eigen::Vector2d zS = std::string(kind) == "ctc"
                                     ? Eigen::Vector2d(out.KI.cwiseProduct(z.head(2)))
                                     : Eigen::Vector2d(z.head(2));
      const Eigen::Vector2d S = out.KD.cwiseProduct(de) + out.KP.cwiseProduct(e) + zS;
      EXPECT_LT((out.S - S).norm(), 1e-12) << kind;
      worst = std::max(worst, (out.S - out.KD.cwiseProduct(out.dqr - dq)).norm());
    }
    if (std::string(kind) == "fsmpid-literal")
      EXPECT_GT(worst, 0.5) << kind;
    else
      EXPECT_LT(worst, 1e-12) << kind;
  }
}

TEST(Laws, ReferenceAccelerationIsTheRateOfTheReferenceVelocity) {
  // Fixed gains: along q(t) = q0 + v t + a t^2 / 2 with z(t) = z0 + dz(0) t, the central
  // difference of dq_r is ddq_r (the literal law too: its dq_r holds no gains).
  const auto dem = nominal();
  for (const char* kind : {"smpid", "pid", "ctc", "fsmpid-literal"}) {
    auto c = make(kind, dem, smoothReferences());
    const int nz = c->integralStateSize();
    const Eigen::Vector2d q0(0.3, -0.4), v(0.7, 0.2), a(-1.1, 0.6);
    Eigen::VectorXd z0(nz);
    for (int i = 0; i < nz; ++i) z0(i) = 0.1 * (i + 1);
    const double t0 = 1.3, h = 1e-5;
    ControlOutput at0, plus, minus;
    c->evaluate(input(t0, q0, v, z0), at0);
    const Eigen::VectorXd dz0 = at0.dz;
    c->evaluate(input(t0 + h, q0 + v * h + a * h * h / 2, v + a * h, z0 + dz0 * h), plus);
    c->evaluate(input(t0 - h, q0 - v * h + a * h * h / 2, v - a * h, z0 - dz0 * h), minus);
    const Eigen::VectorXd numeric = (plus.dqr - minus.dqr) / (2 * h);
    EXPECT_LT((at0.ddqr - numeric).norm(), 1e-7) << kind;
    // ... and the sliding-surface rate is the rate of S (the literal law's gains scheduled).
    const Eigen::VectorXd dS = surfaceRates(at0, a).dS;
    EXPECT_LT((dS - (plus.S - minus.S) / (2 * h)).norm(), 1e-6) << kind;
  }
}

TEST(Laws, FuzzyLawUsesOneSchedulerPerJointOnItsOwnError) {
  const auto dem = nominal();
  auto c = make("fsmpid", dem, {StepReference{1.0, 0.0}, StepReference{0.5, 0.0}});
  ControlOutput out;
  c->evaluate(
      input(0.5, Eigen::Vector2d(0.2, 0.6), Eigen::Vector2d(-0.3, 0.4), Eigen::Vector2d(0.1, 0.2)),
      out);
  const FuzzyGainScheduler scheduler;
  const ScheduledGains g0 = scheduler.evaluate(0.8, 0.3), g1 = scheduler.evaluate(-0.1, -0.4);
  EXPECT_DOUBLE_EQ(out.KP(0), g0.KP);
  EXPECT_DOUBLE_EQ(out.KD(0), g0.KD);
  EXPECT_DOUBLE_EQ(out.KI(0), g0.KI);
  EXPECT_DOUBLE_EQ(out.alpha(1), g1.alpha);
  EXPECT_DOUBLE_EQ(out.KP(1), g1.KP);
  EXPECT_DOUBLE_EQ(out.dz(1), g1.KI * -0.1);
}

TEST(Laws, PidTorqueByHand) {
  auto c = make("pid", nominal(), {StepReference{1.0, 0.0}, StepReference{0.5, 0.0}});
  ControlOutput out;
  c->evaluate(
      input(1.0, Eigen::Vector2d(0.2, 0.1), Eigen::Vector2d(0.5, -0.5), Eigen::Vector2d(0.3, -0.1)),
      out);
  // e = (0.8, 0.4), de = (-0.5, 0.5); K_P = 10, K_D = 4, K_I = 25/3.
  EXPECT_NEAR(out.tau(0), 4 * -0.5 + 10 * 0.8 + 0.3, 1e-14);
  EXPECT_NEAR(out.tau(1), 4 * 0.5 + 10 * 0.4 - 0.1, 1e-14);
  EXPECT_NEAR(out.dz(0), 25.0 / 3 * 0.8, 1e-14);
  EXPECT_NEAR(out.dz(1), 25.0 / 3 * 0.4, 1e-14);
}

TEST(Laws, ControllerComputesWithItsOwnEstimate) {
  // Base mass and inertia +20 %, link masses and inertias -20 % (docs/readings.md).
  model::ManipulatorParameters p = model::table4();
  p.bodies[0].mass *= 1.2;
  p.bodies[0].inertia *= 1.2;
  for (std::size_t k = 1; k < p.bodies.size(); ++k) {
    p.bodies[k].mass *= 0.8;
    p.bodies[k].inertia *= 0.8;
  }
  const auto estimate = model::mapToDem(p);
  const Eigen::Vector2d q(0.4, -0.7), dq(0.3, 0.2);
  ControlOutput out;
  make("smpid", estimate, smoothReferences())
      ->evaluate(input(0.2, q, dq, Eigen::Vector2d::Zero()), out);
  const Dynamics own = reduced(estimate, q, dq), plant = reduced(nominal(), q, dq);
  EXPECT_LT((out.Mstar - own.M).norm(), 1e-14);
  EXPECT_GT((out.Mstar - plant.M).norm(), 1e-3);
  const Eigen::MatrixXd dM = own.dM[0] * dq(0) + own.dM[1] * dq(1);
  EXPECT_LT((out.dMstar - dM).norm(), 1e-14);
  EXPECT_LT(
      (out.tau - (own.M * out.ddqr + own.C * out.dqr + out.S + 0.1 * sat(out.S / 0.05))).norm(),
      1e-12);
}

// The plant: M* ddq + C* dq = tau on the reduced model, state x = [q; dq; z].
struct ClosedLoop {
  model::DemParameters dem;
  Controller& controller;

  Eigen::VectorXd rate(double t, const Eigen::VectorXd& x, ControlOutput& out) const {
    const int nz = controller.integralStateSize();
    const Eigen::VectorXd q = x.head(2), dq = x.segment(2, 2);
    controller.evaluate(input(t, q, dq, x.tail(nz)), out);
    const Dynamics d = reduced(dem, q, dq);
    Eigen::VectorXd dx(x.size());
    dx.head(2) = dq;
    dx.segment(2, 2) = d.M.ldlt().solve(out.tau - d.C * dq);
    dx.tail(nz) = out.dz;
    return dx;
  }

  Eigen::VectorXd step(double t, const Eigen::VectorXd& x, double h) const {
    ControlOutput out;
    const Eigen::VectorXd k1 = rate(t, x, out);
    const Eigen::VectorXd k2 = rate(t + h / 2, x + h / 2 * k1, out);
    const Eigen::VectorXd k3 = rate(t + h / 2, x + h / 2 * k2, out);
    const Eigen::VectorXd k4 = rate(t + h, x + h * k3, out);
    return x + h / 6 * (k1 + 2 * k2 + 2 * k3 + k4);
  }
};

TEST(Laws, ComputedTorqueOnTheExactModelHasTheTriplePole) {
  // e''' + 3w e'' + 3w^2 e' + w^3 e = 0 with y = z' = int e, y(0) = 0, y'(0) = e0,
  // y''(0) = de0: y = (B t + C t^2) exp(-w t), B = e0, C = (de0 + 2 w e0) / 2, e = y'.
  const double w = 4.5;
  const auto dem = nominal();
  const std::vector<Reference> refs = {SinusoidReference{0.3, 1.5, 0.4, 0.2},
                                       StepReference{0.5, 0.0}};
  auto c = make("ctc", dem, refs);
  const ClosedLoop loop{dem, *c};
  Eigen::VectorXd x = Eigen::VectorXd::Zero(6);
  x.segment(2, 2) = Eigen::Vector2d(0.1, -0.2);
  Eigen::Vector2d e0, de0;
  for (int i = 0; i < 2; ++i) {
    e0(i) = refs[i].at(0).qd - x(i);
    de0(i) = refs[i].at(0).dqd - x(2 + i);
  }
  const auto analytic = [&](double t) -> Eigen::Vector2d {
    const Eigen::Vector2d B = e0, C = (de0 + 2 * w * e0) / 2;
    return (B + (2 * C - w * B) * t - w * C * t * t) * std::exp(-w * t);
  };
  const double h = 1.0 / 1024;
  double t = 0;
  double worst = 0;
  for (int k = 0; k < 3 * 1024; ++k) {
    x = loop.step(t, x, h);
    t = (k + 1) * h;
    if ((k + 1) % 128 == 0) {
      Eigen::Vector2d e;
      for (int i = 0; i < 2; ++i) e(i) = refs[i].at(t).qd - x(i);
      worst = std::max(worst, (e - analytic(t)).cwiseAbs().maxCoeff());
    }
  }
  EXPECT_LT(worst, 1e-9);
  // The error has decayed as the poles say (not trivially zero throughout).
  EXPECT_GT(analytic(0.25).cwiseAbs().maxCoeff(), 0.1);
}

// dV_M/dt and dV/dt of smpid on the exact model at a state, from the plant's acceleration.
struct LyapunovRates {
  double dV, dVM, expected_dVM;
};
LyapunovRates lyapunovRates(Controller& c, const model::DemParameters& dem,
                            const ControlInput& in) {
  ControlOutput out;
  c.evaluate(in, out);
  const Dynamics d = reduced(dem, in.q, in.dq);
  const Eigen::VectorXd ddq = d.M.ldlt().solve(out.tau - d.C * in.dq);
  const SurfaceRates r = surfaceRates(out, ddq);
  const Eigen::VectorXd s = out.S.cwiseQuotient(out.KD);
  return {slidingLyapunovRate(out.S, r.dS),
          inertiaLyapunovRate(out.S, r.dS, out.KD, r.dKD, out.Mstar, out.dMstar),
          -s.dot(out.S + 0.1 * sat(out.S / 0.05))};
}

TEST(Laws, InertiaLyapunovDecreasesOnTheExactModelWithFixedGains) {
  // With tau from smpid and M* ddq + C* dq = tau exactly, M* ds = -C* s - k1 S - k2 sat(S/delta)
  // for s = K_D^-1 S, and dM*/dt - 2 C* skew gives dV_M/dt = -s^T (k1 S + k2 sat(S/delta)).
  const auto dem = nominal();
  auto c = make("smpid", dem, smoothReferences());
  std::mt19937 rng(3);
  std::uniform_real_distribution<double> u(-1, 1);
  for (int trial = 0; trial < 200; ++trial) {
    const ControlInput in =
        input(3 * std::abs(u(rng)), Eigen::Vector2d(2 * u(rng), 2 * u(rng)),
              Eigen::Vector2d(4 * u(rng), 4 * u(rng)), Eigen::Vector2d(u(rng), u(rng)));
    const LyapunovRates r = lyapunovRates(*c, dem, in);
    EXPECT_NEAR(r.dVM, r.expected_dVM, 1e-9 * (1 + std::abs(r.expected_dVM)));
    EXPECT_LE(r.dVM, 1e-12);
  }
}

TEST(Laws, PaperLyapunovCanGrowWhereTheInertiaWeightedOneDoesNot) {
  // dV/dt = S^T dS holds the sign-indefinite -S^T M*^-1 C* S (Eq. 29). On the exact model with
  // K_D = 4 I it beats the damping only at fast joint rates (about 30 rad/s and more here).
  const auto dem = nominal();
  auto c = make("smpid", dem, smoothReferences());
  std::mt19937 rng(5);
  std::uniform_real_distribution<double> u(-1, 1);
  int grows = 0;
  for (int trial = 0; trial < 5000; ++trial) {
    const ControlInput in =
        input(1.0, Eigen::Vector2d(3 * u(rng), 3 * u(rng)),
              Eigen::Vector2d(40 * u(rng), 40 * u(rng)), Eigen::Vector2d(3 * u(rng), 3 * u(rng)));
    const LyapunovRates r = lyapunovRates(*c, dem, in);
    EXPECT_NEAR(r.dVM, r.expected_dVM, 1e-9 * (1 + std::abs(r.expected_dVM)));
    EXPECT_LE(r.dVM, 1e-9 * (1 + std::abs(r.expected_dVM)));
    if (r.dV > 0) ++grows;
  }
  EXPECT_GT(grows, 0);
}

TEST(Laws, SlidingModeLawTracksOnTheExactModel) {
  // A closed-loop sanity check of fsmpid: a 0.5 rad step on both joints is taken up within 10 s.
  const auto dem = nominal();
  auto c = make("fsmpid", dem, {StepReference{0.5, 0.0}, StepReference{0.5, 0.0}});
  const ClosedLoop loop{dem, *c};
  Eigen::VectorXd x = Eigen::VectorXd::Zero(6);
  const double h = 1.0 / 512;
  double peak_tau = 0;
  for (int k = 0; k < 10 * 512; ++k) {
    ControlOutput out;
    loop.rate(k * h, x, out);
    peak_tau = std::max(peak_tau, out.tau.cwiseAbs().maxCoeff());
    x = loop.step(k * h, x, h);
  }
  EXPECT_LT(std::abs(0.5 - x(0)), 1e-3);
  EXPECT_LT(std::abs(0.5 - x(1)), 1e-3);
  EXPECT_LT(peak_tau, 20.0);
}

}  // namespace
}  // namespace spacearm::control
