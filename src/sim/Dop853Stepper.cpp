// DOP853 over a Simbody system: stages evaluated in a scratch state, steps accepted into the
// stepper's own state and projected there.
#include "sim/Dop853Stepper.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>

#include "sim/Dop853Tableau.h"
#include "sim/Trace.h"

namespace spacearm::sim {

using namespace SimTK;

namespace {

constexpr double kSafety = 0.9, kMinFactor = 0.2, kMaxFactor = 10;
constexpr int kStepsPerCall = 1000;

}  // namespace

Dop853Stepper::Dop853Stepper(const System& system, const IntegratorSettings& settings,
                             bool every_step, Projection project, const State& s0)
    : system_(system),
      accuracy_(settings.accuracy),
      max_step_(settings.max_step),
      every_step_(every_step),
      project_(std::move(project)),
      state_(s0),
      scratch_(s0) {
  const int n = s0.getNY();
  for (auto* v : {&y_, &ynew_, &stage_y_, &y_old_}) v->assign(n, 0.0);
  for (auto& k : k_) k.assign(n, 0.0);
  for (auto& d : dense_) d.assign(n, 0.0);
  project_(state_);
  restart();
}

void Dop853Stepper::takeDerivativeOfState(std::vector<double>& dydt) {
  system_.realize(state_, Stage::Acceleration);
  const Vector& y = state_.getY();
  const Vector& d = state_.getYDot();
  for (int i = 0; i < state_.getNY(); ++i) {
    y_[i] = y[i];
    dydt[i] = d[i];
  }
}

void Dop853Stepper::restart() {
  scratch_ = state_;  // the discrete inputs (the drive's epoch) as the state has them now
  takeDerivativeOfState(k_[0]);
  rejected_ = stepped_ = dense_ready_ = false;
}

void Dop853Stepper::derivative(double t, const std::vector<double>& y, std::vector<double>& dydt) {
  scratch_.setTime(t);
  Vector& sy = scratch_.updY();
  for (int i = 0; i < scratch_.getNY(); ++i) sy[i] = y[i];
  system_.realize(scratch_, Stage::Acceleration);
  const Vector& d = scratch_.getYDot();
  for (int i = 0; i < scratch_.getNY(); ++i) dydt[i] = d[i];
}

// Hairer's starting step: from the sizes of y, dy/dt and an estimate of d2y/dt2, the step whose
// leading error term would be the tolerance, at most 100 times the first guess.
double Dop853Stepper::initialStep(double target) {
  const int n = static_cast<int>(y_.size());
  auto norm = [&](const std::vector<double>& v) {
    double s = 0;
    for (int i = 0; i < n; ++i) {
      const double x = v[i] / (accuracy_ * std::max(1.0, std::abs(y_[i])));
      s += x * x;
    }
    return std::sqrt(s / n);
  };
  const double d0 = norm(y_), d1 = norm(k_[0]);
  double h0 = (d0 < 1e-5 || d1 < 1e-5) ? 1e-6 : 0.01 * d0 / d1;
  h0 = std::min(h0, target - state_.getTime());
  for (int i = 0; i < n; ++i) stage_y_[i] = y_[i] + h0 * k_[0][i];
  derivative(state_.getTime() + h0, stage_y_, k_[1]);
  for (int i = 0; i < n; ++i) ynew_[i] = (k_[1][i] - k_[0][i]) / h0;
  const double d2 = norm(ynew_);
  const double h1 = std::max(d1, d2) <= 1e-15 ? std::max(1e-6, h0 * 1e-3)
                                              : std::pow(0.01 / std::max(d1, d2), 1.0 / 8);
  return std::min(100 * h0, h1);
}

double Dop853Stepper::errorOfStep(double h) const {
  const int n = static_cast<int>(y_.size());
  double e5 = 0, e3 = 0;
  for (int i = 0; i < n; ++i) {
    double err5 = 0, err3 = 0;
    for (int j = 0; j < kStages; ++j) {
      err5 += dop853::e5[j] * k_[j][i];
      err3 += (dop853::b[j] - dop853::bhh[j]) * k_[j][i];
    }
    const double scale = accuracy_ * std::max({1.0, std::abs(y_[i]), std::abs(ynew_[i])});
    e5 += (err5 / scale) * (err5 / scale);
    e3 += (err3 / scale) * (err3 / scale);
  }
  if (e5 == 0 && e3 == 0) return 0;
  return std::abs(h) * e5 / std::sqrt((e5 + 0.01 * e3) * n);
}

void Dop853Stepper::stageInput(const std::vector<double>& y0, double h, const double* a,
                               int stages) {
  for (std::size_t i = 0; i < y0.size(); ++i) {
    double sum = 0;
    for (int j = 0; j < stages; ++j) sum += a[j] * k_[j][i];
    stage_y_[i] = y0[i] + h * sum;
  }
}

bool Dop853Stepper::attempt(double h, bool lands, double target) {
  const int n = static_cast<int>(y_.size());
  const double t = state_.getTime();
  for (int s = 1; s < kStages; ++s) {
    stageInput(y_, h, dop853::a[s], s);
    derivative(t + dop853::c[s] * h, stage_y_, k_[s]);
  }
  for (int i = 0; i < n; ++i) {
    double sum = 0;
    for (int j = 0; j < kStages; ++j) sum += dop853::b[j] * k_[j][i];
    ynew_[i] = y_[i] + h * sum;
  }
  const double err = errorOfStep(h);
  if (!std::isfinite(err) || err > 1) {
    const double f = std::isfinite(err) ? kSafety * std::pow(err, -1.0 / 8) : kMinFactor;
    h_ = h * std::max(kMinFactor, f);
    rejected_ = true;
    return false;
  }
  double f = err == 0 ? kMaxFactor : std::min(kMaxFactor, kSafety * std::pow(err, -1.0 / 8));
  if (rejected_) f = std::min(1.0, f);
  // A step cut short to land keeps the size proposed before it.
  h_ = lands ? std::max(h_, h * f) : h * f;
  rejected_ = false;
  y_old_.swap(y_);
  t_old_ = t;
  state_.setTime(lands ? target : t + h);
  h_old_ = state_.getTime() - t;
  Vector& y = state_.updY();
  for (int i = 0; i < n; ++i) y[i] = ynew_[i];
  project_(state_);
  takeDerivativeOfState(k_[12]);
  stepped_ = true;
  dense_ready_ = false;
  return true;
}

// The interpolant is sum_i F_i x^a (1 - x)^b over nested products, x = (t - t_old) / h, from y
// and dy/dt at both ends (F_0 to F_2) and the stages (F_3 to F_6).
void Dop853Stepper::makeDenseOutput() {
  const int n = static_cast<int>(y_.size());
  const double h = h_old_;
  for (int e = 0; e < 3; ++e) {
    const int s = 13 + e;
    stageInput(y_old_, h, dop853::a_extra[e], s);
    derivative(t_old_ + dop853::c_extra[e] * h, stage_y_, k_[s]);
  }
  for (int i = 0; i < n; ++i) {
    const double dy = y_[i] - y_old_[i];
    dense_[0][i] = dy;
    dense_[1][i] = h * k_[0][i] - dy;
    dense_[2][i] = 2 * dy - h * (k_[12][i] + k_[0][i]);
    for (int r = 0; r < 4; ++r) {
      double sum = 0;
      for (int j = 0; j < 16; ++j) sum += dop853::d[r][j] * k_[j][i];
      dense_[3 + r][i] = h * sum;
    }
  }
  dense_ready_ = true;
}

void Dop853Stepper::interpolate(double t, State& out) {
  if (!stepped_) throw std::logic_error("dop853: no step to interpolate in");
  if (!dense_ready_) makeDenseOutput();
  const double x = (t - t_old_) / h_old_;
  out.setTime(t);
  Vector& y = out.updY();
  for (int i = 0; i < static_cast<int>(y_.size()); ++i) {
    double v = 0;
    for (int r = 6; r >= 0; --r) {
      v += dense_[r][i];
      v *= (r % 2 == 0) ? x : 1 - x;
    }
    y[i] = y_old_[i] + v;
  }
  project_(out);
  system_.realize(out, Stage::Velocity);
}

bool Dop853Stepper::stepTo(double report, double limit) {
  const double target = std::min(report, limit);
  if (h_ == 0) h_ = initialStep(target);
  for (int taken = 0; state_.getTime() < target;) {
    if (stepped_) k_[0].swap(k_[12]);  // the last step's end starts the next
    stepped_ = dense_ready_ = false;
    const double t = state_.getTime(), left = target - t;
    double h = max_step_ > 0 ? std::min(h_, max_step_) : h_;
    const bool lands = t + 1.01 * h >= target;
    if (lands) h = left;
    if (!(h > 1e-14 * std::max(1.0, std::abs(t))))
      throw std::runtime_error("dop853: the step size fell below 1e-14 s at t = " +
                               formatNumber(t) + " s (the solution may be stiff or diverging)");
    if (!attempt(h, lands, target)) continue;
    ++steps_;
    if (every_step_ || ++taken >= kStepsPerCall) break;
  }
  return true;
}

}  // namespace spacearm::sim
