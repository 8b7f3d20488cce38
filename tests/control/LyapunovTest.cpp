// V, V_M and their rates: hand values, and rates against finite differences along a path.
#include <gtest/gtest.h>

#include <Eigen/Core>
#include <cmath>

#include "control/Lyapunov.h"

namespace spacearm::control {
namespace {

TEST(Lyapunov, HandValues) {
  const Eigen::Vector2d S(2, -1), dS(0.5, 3), KD(4, 2);
  EXPECT_DOUBLE_EQ(slidingLyapunov(S), 2.5);
  EXPECT_DOUBLE_EQ(slidingLyapunovRate(S, dS), -2.0);
  Eigen::Matrix2d M;
  M << 2, 0.5, 0.5, 1;
  // s = (0.5, -0.5): s^T M s = 0.5 - 0.25 + 0.25.
  EXPECT_DOUBLE_EQ(inertiaLyapunov(S, KD, M), 0.25);
}

// A path: S(t), M(t) symmetric positive definite, K_D constant; rates by central differences.
Eigen::Vector2d pathS(double t) {
  return {2 + t, -1 + t * t};
}
Eigen::Vector2d pathdS(double t) {
  return {1, 2 * t};
}
Eigen::Matrix2d pathM(double t) {
  Eigen::Matrix2d M;
  M << 2 + std::sin(t), 0.5 * t, 0.5 * t, 1 + t * t;
  return M;
}
Eigen::Matrix2d pathdM(double t) {
  Eigen::Matrix2d M;
  M << std::cos(t), 0.5, 0.5, 2 * t;
  return M;
}

TEST(Lyapunov, RatesAreTimeDerivatives) {
  const Eigen::Vector2d KD(4, 2.5);
  const double h = 1e-5;
  for (double t : {0.0, 0.4, 1.3}) {
    const double dV = (slidingLyapunov(pathS(t + h)) - slidingLyapunov(pathS(t - h))) / (2 * h);
    EXPECT_NEAR(slidingLyapunovRate(pathS(t), pathdS(t)), dV, 1e-8);
    const double dVM = (inertiaLyapunov(pathS(t + h), KD, pathM(t + h)) -
                        inertiaLyapunov(pathS(t - h), KD, pathM(t - h))) /
                       (2 * h);
    EXPECT_NEAR(
        inertiaLyapunovRate(pathS(t), pathdS(t), KD, Eigen::Vector2d::Zero(), pathM(t), pathdM(t)),
        dVM, 1e-8);
  }
}

// K_D moving along the path too: V_M = 1/2 s^T M s with s = S / K_D(t).
TEST(Lyapunov, InertiaRateIncludesTheRateOfKD) {
  const auto KD = [](double t) { return Eigen::Vector2d(4 + std::sin(t), 2.5 - 0.3 * t); };
  const auto dKD = [](double t) { return Eigen::Vector2d(std::cos(t), -0.3); };
  const double h = 1e-5;
  for (double t : {0.0, 0.4, 1.3}) {
    const double dVM = (inertiaLyapunov(pathS(t + h), KD(t + h), pathM(t + h)) -
                        inertiaLyapunov(pathS(t - h), KD(t - h), pathM(t - h))) /
                       (2 * h);
    EXPECT_NEAR(inertiaLyapunovRate(pathS(t), pathdS(t), KD(t), dKD(t), pathM(t), pathdM(t)), dVM,
                1e-8);
  }
}

TEST(Lyapunov, SlidingSurfaceRateIsTheDerivativeOfS) {
  // e(t) = (sin 2t, 0.3 t^2), z = int K_I e, S = K_D de + K_P e + z.
  const Eigen::Vector2d KP(8, 10), KD(4, 3), KI(8, 25.0 / 3);
  const auto e = [](double t) { return Eigen::Vector2d(std::sin(2 * t), 0.3 * t * t); };
  const auto de = [](double t) { return Eigen::Vector2d(2 * std::cos(2 * t), 0.6 * t); };
  const auto dde = [](double t) { return Eigen::Vector2d(-4 * std::sin(2 * t), 0.6); };
  const auto z = [&](double t) {
    return Eigen::Vector2d(KI(0) * (1 - std::cos(2 * t)) / 2, KI(1) * 0.1 * t * t * t);
  };
  const auto S = [&](double t) -> Eigen::Vector2d {
    return KD.cwiseProduct(de(t)) + KP.cwiseProduct(e(t)) + z(t);
  };
  const double h = 1e-5;
  for (double t : {0.1, 0.8, 2.0}) {
    const Eigen::Vector2d numeric = (S(t + h) - S(t - h)) / (2 * h);
    const Eigen::Vector2d zero = Eigen::Vector2d::Zero();
    EXPECT_LT((slidingSurfaceRate(e(t), de(t), dde(t), KP, KD, KI, zero, zero) - numeric).norm(),
              1e-7);
  }
}

TEST(Lyapunov, SlidingSurfaceRateIncludesTheGainRates) {
  // K_P(t) = 8 + t, K_D(t) = 4 - 0.5 t^2 with fixed K_I: S = K_D de + K_P e + int K_I e.
  const Eigen::Vector2d KI(8, 25.0 / 3);
  const auto KP = [](double t) { return Eigen::Vector2d(8 + t, 10 - t); };
  const auto KD = [](double t) { return Eigen::Vector2d(4 - 0.5 * t * t, 3 + 0.2 * t); };
  const auto e = [](double t) { return Eigen::Vector2d(std::sin(2 * t), 0.3 * t * t); };
  const auto de = [](double t) { return Eigen::Vector2d(2 * std::cos(2 * t), 0.6 * t); };
  const auto dde = [](double t) { return Eigen::Vector2d(-4 * std::sin(2 * t), 0.6); };
  const auto z = [&](double t) {
    return Eigen::Vector2d(KI(0) * (1 - std::cos(2 * t)) / 2, KI(1) * 0.1 * t * t * t);
  };
  const auto S = [&](double t) -> Eigen::Vector2d {
    return KD(t).cwiseProduct(de(t)) + KP(t).cwiseProduct(e(t)) + z(t);
  };
  const double h = 1e-5;
  for (double t : {0.1, 0.8, 2.0}) {
    const Eigen::Vector2d numeric = (S(t + h) - S(t - h)) / (2 * h);
    const Eigen::Vector2d dKP(1, -1), dKD(-t, 0.2);
    EXPECT_LT(
        (slidingSurfaceRate(e(t), de(t), dde(t), KP(t), KD(t), KI, dKP, dKD) - numeric).norm(),
        1e-7);
  }
}

}  // namespace
}  // namespace spacearm::control
