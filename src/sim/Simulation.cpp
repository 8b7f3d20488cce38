// The integration loop, with stops at output instants and drive breakpoints.
#include "sim/Simulation.h"

#include <algorithm>
#include <chrono>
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
double yawOf(const ::Eigen::Quaterniond& q) {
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
    const ::Eigen::VectorXd tau = plant.jointTorques(s);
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

  // Appends the row of s (to `also`'s trace as well, when given).
  bool record(const State& s, Recorder* also = nullptr) {
    const std::vector<double> v = row(s);
    trace.appendRow(v);
    if (also) also->trace.appendRow(v);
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

namespace {

// The state at the end of a step, enough for a cubic Hermite interpolant over the next one.
struct StepEnd {
  double t = 0;
  Vector y, ydot;
  void take(const MultibodySystem& system, const State& s) {
    system.realize(s, Stage::Acceleration);  // cached: the integrator needs it for the next step
    t = s.getTime();
    y = s.getY();
    ydot = s.getYDot();
  }
};

// y(t) on [a.t, b.t] from the values and slopes at both ends, into `out` (time, y; the rest of
// out, e.g. the drive's epoch, is the caller's), then put back on the unit quaternion: the one
// constraint of these trees (what System::project would do, at a fifth of its cost).
void interpolate(const plant::Plant& plant, const StepEnd& a, const State& b, double t,
                 State& out) {
  const MultibodySystem& system = plant.system();
  const double h = b.getTime() - a.t, u = (t - a.t) / h;
  const double h00 = (1 + 2 * u) * (1 - u) * (1 - u), h10 = u * (1 - u) * (1 - u);
  const double h01 = u * u * (3 - 2 * u), h11 = u * u * (u - 1);
  system.realize(b, Stage::Acceleration);  // the next step needs it too
  const Vector& y1 = b.getY();
  const Vector& ydot1 = b.getYDot();
  out.setTime(t);
  Vector& y = out.updY();
  for (int i = 0; i < y.size(); ++i)
    y[i] = h00 * a.y[i] + h10 * h * a.ydot[i] + h01 * y1[i] + h11 * h * ydot1[i];
  plant.normalizeBaseAttitude(out);
  system.realize(out, Stage::Velocity);
}

}  // namespace

RunResult simulate(const plant::Plant& plant, const plant::InitialConditions& ic,
                   const RunSettings& settings, const TraceExtension* extension, bool full_rate) {
  RunResult result;
  Recorder recorder(plant, extension);
  Recorder dense(plant, extension);
  const MultibodySystem& system = plant.system();
  const bool interpolating = settings.integrator.interpolate_output;

  const double T = settings.duration;
  const plant::JointDrive& drive = plant.drive();
  double next_break = drive.nextBreakpoint(0);

  auto record = [&](Recorder& r, const State& s, Recorder* also = nullptr) {
    if (!r.record(s, also))
      throw std::runtime_error("the state turned non-finite at t = " + formatNumber(s.getTime()));
  };
  using Clock = std::chrono::steady_clock;
  const auto started = Clock::now();
  auto last_progress = started;
  // Work limits, checked after each step: a run that would go on without end fails instead.
  auto checkLimits = [&](const Integrator& integ, double t) {
    if (integ.getNumStepsTaken() > settings.integrator.max_steps)
      throw std::runtime_error("stopped at t = " + formatNumber(t) + " s after " +
                               std::to_string(settings.integrator.max_steps) +
                               " integrator steps (max_steps; the solution may be stiff or "
                               "diverging)");
    const auto now = Clock::now();
    if (settings.max_wall_seconds > 0 &&
        std::chrono::duration<double>(now - started).count() > settings.max_wall_seconds)
      throw std::runtime_error("stopped at t = " + formatNumber(t) + " s of " + formatNumber(T) +
                               " s: over the wall-time limit of " +
                               formatNumber(settings.max_wall_seconds) + " s (--max-wall)");
    if (settings.progress && now - last_progress > std::chrono::milliseconds(200)) {
      last_progress = now;
      settings.progress(t);
    }
  };
  std::unique_ptr<Integrator> integ;
  try {
    // Simbody asserts (aborts) on these, rather than throwing: checked before it sees them.
    const IntegratorSettings& is = settings.integrator;
    if (!(is.accuracy > 0 && is.accuracy < 1) ||
        !(is.constraint_tolerance > 0 && is.constraint_tolerance < 1))
      throw std::invalid_argument("integrator accuracy and constraint tolerance must be in (0, 1)");
    if (!(is.max_step >= 0) || !(T > 0) || !std::isfinite(T) || !(settings.output_interval > 0))
      throw std::invalid_argument("duration, output interval and max_step must be positive");
    // Inside the try: Simbody throws for what it cannot build or start from.
    State s0 = plant.makeInitialState(ic);
    integ = makeIntegrator(settings.integrator.method, system);
    integ->setAccuracy(settings.integrator.accuracy);
    integ->setConstraintTolerance(settings.integrator.constraint_tolerance);
    if (settings.integrator.max_step > 0) integ->setMaximumStepSize(settings.integrator.max_step);
    // Every stop is landed on exactly; interpolated output rows are made here, between steps,
    // from y and dy/dt at both ends (Simbody's own interpolation copies a whole State per row).
    integ->setAllowInterpolation(false);
    // Control comes back every 1000 steps at most, so that the work limits are checked.
    integ->setInternalStepLimit(1000);
    integ->setReturnEveryInternalStep(full_rate || interpolating);
    integ->initialize(s0);
    system.realize(integ->getState(), Stage::Velocity);
    recorder.record(integ->getState());
    if (full_rate) dense.record(integ->getState());
    State between = integ->getState();  // interpolated rows are made in this one
    StepEnd before;
    long k = 1;  // output instants are k * interval, computed so that they do not drift
    auto t_out = [&] { return std::min(T, static_cast<double>(k) * settings.output_interval); };
    for (;;) {
      // No step goes past the next breakpoint or the end.
      const double limit = std::min(next_break, T);
      if (interpolating) before.take(system, integ->getAdvancedState());
      const auto status = integ->stepTo(interpolating ? limit : std::min(t_out(), limit), limit);
      if (status == Integrator::StartOfContinuousInterval) continue;
      const State& advanced = integ->getAdvancedState();
      const double t = advanced.getTime();
      if (t > limit) throw std::logic_error("the integrator went past t = " + formatNumber(limit));
      checkLimits(*integ, t);
      // Output instants inside the step (only when interpolating: otherwise steps end on them).
      // Full-rate records take them too, so that metrics see a grid as fine as without.
      for (; t_out() < t; ++k) {
        if (!interpolating)
          throw std::runtime_error("integrator stepped past the output instant t = " +
                                   formatNumber(t_out()));
        plant.setEpoch(between, plant.epoch(advanced));
        interpolate(plant, before, advanced, t_out(), between);
        record(recorder, between, full_rate ? &dense : nullptr);
      }
      system.realize(advanced, Stage::Velocity);
      if (full_rate && t > dense.trace.column("t").back()) record(dense, advanced);
      bool switched = false;
      if (t == limit && next_break < T) {
        // The drive's piecewise inputs switch here, between two steps; a row at this instant
        // shows the new inputs. Full-rate records hold both sides of the jump (two rows at one
        // t), so that peaks see it and integrals over the next step start from it.
        plant.setEpoch(integ->updAdvancedState(), t);
        integ->reinitialize(Stage::Dynamics, false);
        next_break = drive.nextBreakpoint(t);
        system.realize(integ->getState(), Stage::Velocity);
        switched = true;
        if (full_rate && t_out() != t) record(dense, integ->getState());
      }
      if (t_out() == t) {
        record(recorder, integ->getState(), full_rate && switched ? &dense : nullptr);
        if (t >= T) break;
        ++k;
      }
    }
  } catch (const std::exception& e) {
    result.ok = false;
    result.failure = e.what();
  }
  result.steps = integ ? integ->getNumStepsTaken() : 0;
  result.trace = std::move(recorder.trace);
  if (full_rate) result.full_rate = std::move(dense.trace);
  return result;
}

}  // namespace spacearm::sim
