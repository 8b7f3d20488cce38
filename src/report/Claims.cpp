// The claims and the rules that give each its verdict from the measured numbers.
#include "report/Claims.h"

#include <algorithm>
#include <cmath>
#include <cstdio>

namespace spacearm::report {

namespace {

std::string num(double x, const char* fmt = "%.3g") {
  char buf[64];
  std::snprintf(buf, sizeof buf, fmt, x);
  return buf;
}

Claim make(std::string claim, std::string evidence, int verdict) {
  static const char* names[] = {"holds", "holds with caveat", "does not hold"};
  static const char* classes[] = {"holds", "caveat", "fails"};
  return {std::move(claim), std::move(evidence), names[verdict], classes[verdict]};
}

// The largest of a joint metric over the runs that match, or NaN when none do.
double worst(const nlohmann::json& runs, const std::string& controller, const std::string& tag,
             const std::string& metric) {
  double w = NAN;
  for (const auto& r : runs) {
    if (r["controller"] != controller) continue;
    if (std::string(r["case"]).find(tag) == std::string::npos) continue;
    for (const auto& [joint, m] : r["joints"].items()) {
      if (!m[metric].is_number()) return INFINITY;  // e.g. never settled
      const double v = m[metric];
      w = std::isnan(w) ? v : std::max(w, v);
    }
  }
  return w;
}

double runValue(const nlohmann::json& runs, const std::string& controller, const std::string& c,
                const std::string& key) {
  for (const auto& r : runs)
    if (r["controller"] == controller && r["case"] == c && r[key].is_number()) return r[key];
  return NAN;
}

}  // namespace

std::vector<Claim> auditClaims(const nlohmann::json& runs, const nlohmann::json& model) {
  std::vector<Claim> claims;
  // A claim is audited only when the report holds its evidence (a report of other cases, or
  // without some controller, leaves some out rather than judging them on nothing).
  auto measured = [](std::initializer_list<double> xs) {
    for (double x : xs)
      if (std::isnan(x)) return false;
    return true;
  };

  const double dq = model.value("equivalence_max_dq", NAN);
  if (measured({dq}))
    claims.push_back(
        make("Section 2: the DEM is dynamically equivalent to the free-floating manipulator: same "
             "torques and initial conditions give the same joint trajectories.",
             "Open loop, 20 s: largest joint-angle difference " + num(dq) + " rad, end effector " +
                 num(model.value("equivalence_max_dee", NAN)) +
                 " m (Simbody, both plants integrated separately).",
             dq < 1e-8 ? 0 : 2));

  const double sse = worst(runs, "fsmpid", "paper-", "steady_state_error");
  const double os = worst(runs, "fsmpid", "paper-step", "overshoot_pct");
  if (measured({sse, os}))
    claims.push_back(
        make("Abstract, Section 6: fuzzy sliding-mode-PID control gives tracking with zero error.",
             "fsmpid, every paper case: steady-state error at most " + num(sse) +
                 " rad; but the step response overshoots by up to " + num(os, "%.1f") +
                 " % (with no gravity or friction the integral of K_I e over a step must vanish).",
             sse < 1e-4 ? 1 : 2));

  const double sse_unc = worst(runs, "fsmpid", "-uncertain", "steady_state_error");
  const double rec = runValue(runs, "fsmpid", "paper-disturbance", "recovery_time_s");
  if (measured({sse_unc, rec}))
    claims.push_back(make(
        "Section 1: parametric uncertainties of the model and disturbances are handled entirely.",
        "Controller model off by +/-20 %: steady-state error at most " + num(sse_unc) +
            " rad; unit torque disturbance: error back under 1e-3 rad after " + num(rec) +
            " s. With k2 = 0.1 below the 1 N m disturbance, S leaves the boundary layer and "
            "settles "
            "at -(1 - k2)/k1 = -0.9: the rejection comes from the integral term, not the sliding "
            "mode.",
        (sse_unc < 1e-4 && std::isfinite(rec)) ? 1 : 2));

  const double dv = runValue(runs, "fsmpid", "paper-disturbance", "dV_positive_share");
  const double dvs = runValue(runs, "fsmpid", "paper-step", "dV_positive_share");
  if (measured({dv, dvs}))
    claims.push_back(make(
        "Eqs. (26)-(31), (44): V = 1/2 S^T S is a Lyapunov function, dV/dt <= -mu sum |S_i| <= 0.",
        "Share of the time outside the boundary layer with dV/dt > 0: step case " + num(dvs) +
            ", disturbance case " + num(dv) +
            ". Eq. (29) holds a sign-indefinite -S^T M^-1 C S, so V is not a Lyapunov function in "
            "general; V_M = 1/2 s^T M* s is (fixed gains, exact model).",
        (dv > 0 || dvs > 0) ? 2 : 1));

  const double ch_f = runValue(runs, "fsmpid", "paper-step", "chattering");
  const double ch_s = runValue(runs, "smpid", "paper-step", "chattering");
  const double os_s = worst(runs, "smpid", "paper-step", "overshoot_pct");
  if (measured({os, os_s, ch_f, ch_s}))
    claims.push_back(
        make("Section 4: fuzzy tuning of the PID-like surface avoids the oscillation of high fixed "
             "gains and gives a smoother response.",
             "Step case: overshoot fsmpid " + num(os, "%.1f") + " % vs fixed-gain smpid " +
                 num(os_s, "%.1f") + " %; torque total variation fsmpid " + num(ch_f) +
                 " vs smpid " + num(ch_s) + " N m.",
             (os < os_s) ? (ch_f <= ch_s ? 0 : 1) : 2));

  const double sse_lit = worst(runs, "fsmpid-literal", "paper-", "steady_state_error");
  if (measured({sse_lit}))
    claims.push_back(make(
        "Section 5: the printed parameters lambda_1 = lambda_3 = 1e-6, lambda_2 = I work.",
        "fsmpid-literal (printed lambdas and sign): steady-state error at most " + num(sse_lit) +
            " rad; its sigma_r is not consistent with S, so Eqs. (16)-(17) do not hold for it.",
        sse_lit < 1e-4 ? 1 : 2));
  return claims;
}

}  // namespace spacearm::report
