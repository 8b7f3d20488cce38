// End-effector and base metrics of a task run: position and orientation errors, base rate.
#include "sim/TaskMetrics.h"

#include <Eigen/Core>
#include <algorithm>
#include <cmath>

#include "sim/Metrics.h"

namespace spacearm::sim {

std::optional<TaskMetrics> computeTaskMetrics(const Trace& tr, bool orientation,
                                              double damping_threshold) {
  if (tr.indexOf("ee_d_x") < 0 || tr.rowCount() == 0) return std::nullopt;
  const Series& t = tr.column("t");
  const Series* ee[3] = {&tr.column("ee_x"), &tr.column("ee_y"), &tr.column("ee_z")};
  const Series* d[3] = {&tr.column("ee_d_x"), &tr.column("ee_d_y"), &tr.column("ee_d_z")};
  const Series* w[3] = {&tr.column("w_base_x"), &tr.column("w_base_y"), &tr.column("w_base_z")};
  Series error(t.size()), rate(t.size());
  for (std::size_t i = 0; i < t.size(); ++i) {
    double e2 = 0, w2 = 0;
    for (int a = 0; a < 3; ++a) {
      e2 += ((*ee[a])[i] - (*d[a])[i]) * ((*ee[a])[i] - (*d[a])[i]);
      w2 += (*w[a])[i] * (*w[a])[i];
    }
    error[i] = std::sqrt(e2);
    rate[i] = std::sqrt(w2);
  }
  TaskMetrics m;
  m.ee_error_final = error.back();
  m.ee_error_max = peakAbs(error);
  const double span = t.back() - t.front();
  m.ee_error_rms = span > 0 ? std::sqrt(integralSquaredError(t, error) / span) : error.back();
  m.base_rate_max = peakAbs(rate);
  if (orientation) {
    const Series& r = tr.column("ee_rot_err");
    m.ee_rotation_error_final = r.back();
    m.ee_rotation_error_max = peakAbs(r);
  }
  const Series& sigma = tr.column("gjm_sigma_min");
  m.sigma_min = *std::min_element(sigma.begin(), sigma.end());
  for (std::size_t i = 0; i < t.size() && !m.singular_time_s; ++i)
    if (sigma[i] < damping_threshold) m.singular_time_s = t[i];
  return m;
}

}  // namespace spacearm::sim
