// The JSON form of RunMetrics.
#include "report/MetricsJson.h"

#include "base/Provenance.h"
#include "model/JointNumbering.h"
#include "sim/MetricCatalog.h"

namespace spacearm::report {

namespace {
nlohmann::json orNull(const std::optional<double>& x) {
  return x ? nlohmann::json(*x) : nlohmann::json(nullptr);
}
}  // namespace

nlohmann::json metricsJson(const std::string& case_name, const std::string& controller, bool ok,
                           const std::string& failure, const std::optional<sim::RunMetrics>& m,
                           const std::vector<std::string>& joint_names) {
  // ok: the run completed. An open-loop run has no metrics (they measure tracking), and is ok.
  nlohmann::json j = {{"case", case_name}, {"controller", controller}, {"ok", ok}};
  if (!ok) j["failure"] = failure;
  nlohmann::json joints = nlohmann::json::object();
  if (m)
    for (std::size_t k = 0; k < m->joints.size(); ++k) {
      const auto& jm = m->joints[k];
      joints[model::jointLabel(k)] = {
          {"iae", jm.iae},
          {"ise", jm.ise},
          {"itae", jm.itae},
          {"overshoot_pct", orNull(jm.overshoot_pct)},
          {"settling_time_s", orNull(jm.settling_time_s)},
          {"steady_state_error_tail", orNull(jm.steady_state_error_tail)},
          {"peak_torque", jm.peak_torque}};
      if (m->has_motions)
        for (const auto& [key, value] : {std::pair{"tracking_error_max", jm.tracking_error_max},
                                         {"tracking_error_rms", jm.tracking_error_rms}})
          joints[model::jointLabel(k)][key] = orNull(value);
      if (m->has_limits)
        for (const auto& [key, value] : {std::pair{"saturated_share", jm.saturated_share},
                                         {"lower_excess", jm.lower_excess},
                                         {"upper_excess", jm.upper_excess},
                                         {"velocity_excess", jm.velocity_excess}})
          joints[model::jointLabel(k)][key] = orNull(value);
      if (k < joint_names.size() && !joint_names[k].empty())
        joints[model::jointLabel(k)]["name"] = joint_names[k];
    }
  j["joints"] = joints;
  auto value = [&](auto field) { return m ? nlohmann::json(field(*m)) : nlohmann::json(nullptr); };
  j["effort"] = value([](const sim::RunMetrics& r) { return r.effort; });
  j["chattering"] = value([](const sim::RunMetrics& r) { return r.chattering; });
  j["base_rotation_max"] = value([](const sim::RunMetrics& r) { return r.base_rotation_max; });
  j["base_rotation_final"] = value([](const sim::RunMetrics& r) { return r.base_rotation_final; });
  j["disturbance_peak"] = m ? orNull(m->disturbance_peak) : nullptr;
  j["recovery_time_s"] = m ? orNull(m->recovery_time_s) : nullptr;
  j["time_outside_boundary_s"] =
      value([](const sim::RunMetrics& r) { return r.time_outside_boundary_s; });
  j["dV_rising_share"] = m ? orNull(m->dV_rising_share) : nullptr;
  j["dVM_rising_share"] = m ? orNull(m->dVM_rising_share) : nullptr;
  if (m && m->task)
    for (const sim::MetricEntry& e : sim::taskMetricCatalog())
      j[e.key] = orNull(sim::runMetricValue(*m, e.key));
  return j;
}

nlohmann::json verdictJson(const sim::RunVerdict& v) {
  auto flag = [](const std::optional<bool>& b) {
    return b ? nlohmann::json(*b) : nlohmann::json(nullptr);
  };
  nlohmann::json j = {{"verdict", sim::verdictKey(v.verdict)},
                      {"settling_time_s", orNull(v.settling_time_s)},
                      {"reasons", v.reasons},
                      {"torque_saturated", flag(v.torque_saturated)},
                      {"limit_exceeded", flag(v.limit_exceeded)}};
  // Only a singular task run has these keys: every other run's file stays as it was.
  if (v.singular_time_s) {
    j["singular_time_s"] = *v.singular_time_s;
    j["singular_sigma_min"] = orNull(v.singular_sigma_min);
  }
  return j;
}

nlohmann::json metricsFile(nlohmann::json metrics) {
  const nlohmann::json program = base::provenance();
  metrics["format_version"] = base::kFormatVersion;
  metrics["program"] = {{"version", program["version"]}, {"commit", program["commit"]}};
  return metrics;
}

}  // namespace spacearm::report
