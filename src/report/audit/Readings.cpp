// The readings, in the paper's order. Keep in step with docs/readings.md, which gives each in
// full.
#include "report/audit/Readings.h"

namespace spacearm::report {

const std::vector<Reading>& readingsOfThePaper() {
  static const std::vector<Reading> readings = {
      {"Eq. (11)",
       "m'_i = m_i M^2/(S_{i-1} S_i), W_1 = R_1 m_1/M, W_i = (R_i S_i + L_i S_{i-1})/M, "
       "l_c1 = 0, l_ci = L_i S_{i-1}/M, I'_i = I_i (Liang, Xu and Bergerman 1998).",
       "The printed equation is garbled; this form reproduces Table 5 digit for digit, while the "
       "text's R_i S_i/S_{i-1} gives W_2 = 0.958 against the printed 0.750."},
      {"Table 5", "Exact values (1/3, 3/4, 11/12, ...) are used, not the 3-digit rounding.",
       "The rounding alone moves open-loop joint angles by about 0.1 rad within 20 s."},
      {"Table 5, m'_1", "m'_1 is kept at m_1 = 4 kg, as printed.",
       "It has no effect: link 1's centre of mass sits on the fixed pivot C0."},
      {"Table 4, I_i", "The scalar I_i is an isotropic inertia diag(I, I, I) about C_i.",
       "Only I_zz matters while the motion stays planar; the 3-D cases need a full tensor."},
      {"Section 2, Z-Y-Z angles", "The base attitude is a quaternion (Simbody Free / Ball).",
       "Z-Y-Z angles are singular at the identity attitude, the start pose of every case."},
      {"Eqs. (18)-(20), lambdas",
       "lambda_1 = I, lambda_2 = K_D^-1 K_P, lambda_3 = K_D^-1 K_I (the Slotine-Li reference "
       "velocity); the printed lambda_1 = lambda_3 = 1e-6, lambda_2 = I run as fsmpid-literal.",
       "Only this choice makes sigma_r consistent with S (S = K_D (dq_r - dq)), which Eqs. "
       "(16)-(17) and (29)-(30) need."},
      {"Eq. (18), robust term", "+ k2 sat(S/delta).",
       "The printed - k2 sgn(S) pushes S away from zero under e = q_d - q."},
      {"Eq. (18), M', C'",
       "M*, C*: the controller's estimate of the reduced active-joint dynamics (the passive joint "
       "eliminated at zero angular momentum), not the active rows of M'.",
       "The active rows treat the base as clamped and over-estimate the inertia about 8x at q = 0 "
       "(2.03 against 0.255)."},
      {"Section 3, delta", "delta = 0.05.", "The boundary layer's width is not given."},
      {"Eqs. (26), (44), Lyapunov",
       "The paper's V = 1/2 S^T S is reported with dV/dt, and V_M = 1/2 s^T M* s (s = K_D^-1 S) "
       "beside it.",
       "Eq. (29) holds a sign-indefinite term -S^T M^-1 C S: V is not a Lyapunov function here; "
       "V_M provably decreases for fixed gains and an exact model."},
      {"Section 4, universe", "Inputs e, de are clamped to [-1, 1] before inference.",
       "Usual in fuzzy gain scheduling; Eqs. (39)-(41) have no saturation (unclamped is an "
       "option)."},
      {"Section 5, variance 0.3", "sigma = 0.3 in exp(-(x - c)^2/(2 sigma^2)).",
       "The paper's \"variance 0.3\" is MATLAB gaussmf's sigma."},
      {"Figs. 6-7, output centres",
       "Small = 0, Big = 1 for K'_p and K'_d; alpha takes the values 1, 2, 3 of Table 3.",
       "The figures are missing; the tables' symbols are read literally."},
      {"Eq. (38)", "K_I = K_P^2/(alpha K_D) from T_i = alpha T_d; Eq. (34) is not used.",
       "K_I follows from K_P, K_D and alpha; a separate normalization of K_I would contradict it."},
      {"Section 5, gain ranges", "K_P in [4, 12], K_D in [2, 6].",
       "The ranges are missing; this pair minimises step IAE with peak |tau| <= 20 N m and "
       "overshoot <= 25 %."},
      {"Section 5, cases",
       "Pulse 0 -> 0.5 rad on [5 s, 25 s); step 1 rad / 0.5 rad at t = 0; a +1 N m step "
       "disturbance on each joint from 20 s; 40 s each, from rest, zero integrators.",
       "The text names the cases but not all their values."},
      {"Section 2, uncertainties",
       "The controller's Table 4: base mass and inertia +20 %, link masses and inertias -20 %, "
       "mapped through Eq. (11).",
       "The paper names the mapping uncertainties dm, dW, dl_c, dI but gives no values."},
  };
  return readings;
}

}  // namespace spacearm::report
