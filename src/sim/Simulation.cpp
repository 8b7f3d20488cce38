// The integration loop, with stops at output instants and drive breakpoints.
#include "sim/Simulation.h"

#include <algorithm>
#include <cmath>
#include <memory>

namespace spacearm::sim {

using namespace SimTK;

namespace {

std::unique_ptr<Integrator> makeIntegrator(IntegratorMethod m, const MultibodySystem& system) {
  switch (m) {
    case IntegratorMethod::RungeKuttaMerson:
      return std::make_unique<RungeKuttaMersonIntegrator>(system);
    case IntegratorMethod::RungeKuttaFeldberg:
      return std::make_unique<RungeKuttaFeldbergIntegrator>(system);
    case IntegratorMethod::RungeKutta3:
      return std::make_unique<RungeKutta3Integrator>(system);
    case IntegratorMethod::CPodes:
      return std::make_unique<CPodesIntegrator>(system, CPodes::BDF, CPodes::Newton);
    case IntegratorMethod::Verlet:
      return std::make_unique<VerletIntegrator>(system);
  }
  return nullptr;
}

// Yaw of the base about G's z axis, from its attitude quaternion.
double yawOf(const Eigen::Quaterniond& q) {
  return std::atan2(2 * (q.w() * q.z() + q.x() * q.y()), 1 - 2 * (q.y() * q.y() + q.z() * q.z()));
}

double unwrap(double previous, double angle) {
  const double two_pi = 2 * M_PI;
  return angle + two_pi * std::round((previous - angle) / two_pi);
}

struct Recorder {
  const plant::Plant& plant;
  const TraceExtension* extension;
  Trace trace;
  double yaw = 0;
  bool first = true;

  Recorder(const plant::Plant& p, const TraceExtension* ext) : plant(p), extension(ext) {
    std::vector<std::string> columns = traceColumns(plant.activeJointCount());
    if (extension)
      for (const auto& c : extension->columns()) columns.push_back(c);
    trace = Trace(columns);
  }

  std::vector<double> row(const State& s) {
    const plant::PlantReadout r = plant.readout(s);
    const Eigen::VectorXd tau = plant.jointTorques(s);
    const double raw_yaw = yawOf(r.base_attitude);
    yaw = first ? raw_yaw : unwrap(yaw, raw_yaw);
    first = false;
    std::vector<double> v;
    v.reserve(trace.columns().size());
    v.push_back(s.getTime());
    for (auto* x : {&r.q, &r.dq, &tau}) v.insert(v.end(), x->data(), x->data() + x->size());
    v.push_back(yaw);
    for (double c :
         {r.base_attitude.w(), r.base_attitude.x(), r.base_attitude.y(), r.base_attitude.z()})
      v.push_back(c);
    for (const auto* p : {&r.p_GE, &r.p_GC0, &r.L}) v.insert(v.end(), p->data(), p->data() + 3);
    v.push_back(r.kinetic_energy);
    if (extension) {
      plant.system().realize(s, Stage::Acceleration);
      extension->append(s, v);
    }
    return v;
  }

  bool record(const State& s) {
    const std::vector<double> v = row(s);
    trace.appendRow(v);
    return std::all_of(v.begin(), v.end(), [](double x) { return std::isfinite(x); });
  }
};

}  // namespace

std::vector<std::string> traceColumns(int n) {
  std::vector<std::string> c{"t"};
  for (const char* prefix : {"q", "dq", "tau"})
    for (int k = 0; k < n; ++k) c.push_back(prefix + std::to_string(k + 2));
  for (const char* name : {"base_yaw", "base_qw", "base_qx", "base_qy", "base_qz"})
    c.push_back(name);
  for (const char* v : {"ee", "com", "L"})
    for (const char* axis : {"_x", "_y", "_z"}) c.push_back(std::string(v) + axis);
  c.push_back("ke");
  return c;
}

RunResult simulate(const plant::Plant& plant, const plant::InitialConditions& ic,
                   const RunSettings& settings, const TraceExtension* extension, bool full_rate) {
  RunResult result;
  Recorder recorder(plant, extension);
  Recorder dense(plant, extension);

  State s0 = plant.makeInitialState(ic);
  std::unique_ptr<Integrator> integ = makeIntegrator(settings.integrator.method, plant.system());
  integ->setAccuracy(settings.integrator.accuracy);
  integ->setConstraintTolerance(settings.integrator.constraint_tolerance);
  if (settings.integrator.max_step > 0) integ->setMaximumStepSize(settings.integrator.max_step);
  integ->setAllowInterpolation(false);  // land exactly on every output instant
  integ->setInternalStepLimit(1000000);
  integ->setReturnEveryInternalStep(full_rate);

  const double T = settings.duration;
  std::vector<double> breaks;
  for (double b : plant.drive().breakpoints())
    if (b > 0 && b < T) breaks.push_back(b);
  auto next_break = breaks.begin();

  try {
    integ->initialize(s0);
    plant.system().realize(integ->getState(), Stage::Velocity);
    recorder.record(integ->getState());
    if (full_rate) dense.record(integ->getState());
    long k = 1;  // output instants are k * interval, computed so that they do not drift
    for (;;) {
      const double t_out = std::min(T, static_cast<double>(k) * settings.output_interval);
      const bool at_break = next_break != breaks.end() && *next_break <= t_out;
      const double t_stop = at_break ? *next_break : t_out;
      if (t_stop > integ->getTime()) {
        const auto status = integ->stepTo(t_stop);
        if (status == Integrator::StartOfContinuousInterval) continue;
        if (full_rate && integ->getTime() > dense.trace.column("t").back()) {
          plant.system().realize(integ->getState(), Stage::Velocity);
          if (!dense.record(integ->getState()))
            throw std::runtime_error("the state turned non-finite at t = " +
                                     formatNumber(integ->getTime()));
        }
        if (integ->getTime() < t_stop) continue;  // an internal step, returned for full_rate
        if (std::abs(integ->getTime() - t_stop) > 1e-12 * std::max(1.0, T))
          throw std::runtime_error("integrator stopped at t = " + formatNumber(integ->getTime()) +
                                   " before " + formatNumber(t_stop));
      }
      if (at_break) {
        // The drive's piecewise inputs switch here, between two steps.
        plant.setEpoch(integ->updAdvancedState(), t_stop);
        integ->reinitialize(Stage::Dynamics, false);
        ++next_break;
        if (t_stop < t_out) continue;
      }
      plant.system().realize(integ->getState(), Stage::Velocity);
      if (!recorder.record(integ->getState())) {
        result.ok = false;
        result.failure = "the state turned non-finite at t = " + formatNumber(t_out);
        break;
      }
      if (t_out >= T) break;
      ++k;
    }
  } catch (const std::exception& e) {
    result.ok = false;
    result.failure = e.what();
  }
  result.steps = integ->getNumStepsTaken();
  result.trace = std::move(recorder.trace);
  if (full_rate) result.full_rate = std::move(dense.trace);
  return result;
}

std::string toString(IntegratorMethod m) {
  switch (m) {
    case IntegratorMethod::RungeKuttaMerson:
      return "rk-merson";
    case IntegratorMethod::RungeKuttaFeldberg:
      return "rk-feldberg";
    case IntegratorMethod::RungeKutta3:
      return "rk3";
    case IntegratorMethod::CPodes:
      return "cpodes";
    case IntegratorMethod::Verlet:
      return "verlet";
  }
  return "?";
}

bool parseIntegratorMethod(const std::string& name, IntegratorMethod& out) {
  for (IntegratorMethod m :
       {IntegratorMethod::RungeKuttaMerson, IntegratorMethod::RungeKuttaFeldberg,
        IntegratorMethod::RungeKutta3, IntegratorMethod::CPodes, IntegratorMethod::Verlet})
    if (toString(m) == name) {
      out = m;
      return true;
    }
  return false;
}

}  // namespace spacearm::sim
