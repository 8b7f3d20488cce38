// The integration loop, with stops at output instants and drive breakpoints.
#include "sim/Simulation.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <memory>

#include "model/JointNumbering.h"
#include "sim/Stepper.h"

namespace spacearm::sim {

using namespace SimTK;

namespace {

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
    for (int k = 0; k < n; ++k) c.push_back(prefix + model::jointLabel(k));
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

// Simbody asserts (aborts) on these, rather than throwing: checked before it sees them.
void checkSettings(const RunSettings& settings) {
  const IntegratorSettings& is = settings.integrator;
  if (!(is.accuracy > 0 && is.accuracy < 1) ||
      !(is.constraint_tolerance > 0 && is.constraint_tolerance < 1))
    throw std::invalid_argument("integrator accuracy and constraint tolerance must be in (0, 1)");
  if (!(is.max_step >= 0) || !(settings.duration > 0) || !std::isfinite(settings.duration) ||
      !(settings.output_interval > 0))
    throw std::invalid_argument("duration, output interval and max_step must be positive");
}

// Work limits, checked after each step: a run that would go on without end fails instead. Also
// reports progress now and then.
class WorkLimits {
 public:
  explicit WorkLimits(const RunSettings& settings)
      : settings_(settings), started_(Clock::now()), last_progress_(started_) {}

  void check(const Stepper& stepper, double t) {
    if (stepper.steps() > settings_.integrator.max_steps)
      throw std::runtime_error("stopped at t = " + formatNumber(t) + " s after " +
                               std::to_string(settings_.integrator.max_steps) +
                               " integrator steps (max_steps; the solution may be stiff or "
                               "diverging)");
    const auto now = Clock::now();
    // Progress first: a run stopped by its wall-time limit has said how far it got.
    if (settings_.progress && now - last_progress_ > std::chrono::milliseconds(200)) {
      last_progress_ = now;
      settings_.progress(t);
    }
    if (settings_.max_wall_seconds > 0 &&
        std::chrono::duration<double>(now - started_).count() > settings_.max_wall_seconds)
      throw std::runtime_error("stopped at t = " + formatNumber(t) + " s of " +
                               formatNumber(settings_.duration) +
                               " s: over the wall-time limit of " +
                               formatNumber(settings_.max_wall_seconds) + " s (--max-wall)");
  }

 private:
  using Clock = std::chrono::steady_clock;
  const RunSettings& settings_;
  Clock::time_point started_, last_progress_;
};

// The integration from the initial state to the end: steps, output rows (landed on or
// interpolated), the drive's breakpoints, and the full-rate record.
class IntegrationLoop {
 public:
  IntegrationLoop(const plant::Plant& plant, const RunSettings& settings, Stepper& stepper,
                  Recorder& recorder, Recorder* dense)
      : plant_(plant),
        system_(plant.system()),
        settings_(settings),
        stepper_(stepper),
        recorder_(recorder),
        dense_(dense),
        interpolating_(settings.integrator.interpolate_output),
        T_(settings.duration),
        next_break_(plant.drive().nextBreakpoint(0)),
        limits_(settings),
        between_(stepper.state()) {}

  void run() {
    recorder_.record(stepper_.state());
    if (dense_) dense_->record(stepper_.state());
    for (;;) {
      // No step goes past the next breakpoint or the end.
      const double limit = std::min(next_break_, T_);
      if (interpolating_ && !stepper_.interpolates()) before_.take(system_, stepper_.state());
      if (!stepper_.stepTo(interpolating_ ? limit : std::min(outputTime(), limit), limit)) continue;
      const State& advanced = stepper_.state();
      const double t = advanced.getTime();
      if (t > limit) throw std::logic_error("the integrator went past t = " + formatNumber(limit));
      limits_.check(stepper_, t);
      recordOutputInstantsInside(advanced, t);
      system_.realize(advanced, Stage::Velocity);
      if (dense_ && t > dense_->trace.column("t").back()) record(*dense_, advanced);
      const bool switched = t == limit && next_break_ < T_ && switchDriveInputs(t);
      if (outputTime() == t) {
        record(recorder_, stepper_.state(), dense_ && switched ? dense_ : nullptr);
        if (t >= T_) break;
        ++k_;
      }
    }
  }

 private:
  // Output instants are k * interval as decimals, computed so that they do not drift.
  double outputTime() const { return std::min(T_, gridPoint(0.0, settings_.output_interval, k_)); }

  void record(Recorder& r, const State& s, Recorder* also = nullptr) {
    if (!r.record(s, also))
      throw std::runtime_error("the state turned non-finite at t = " + formatNumber(s.getTime()));
  }

  // Output instants inside the step just taken (only when interpolating: otherwise steps end on
  // them). Full-rate records take them too, so that metrics see a grid as fine as without.
  void recordOutputInstantsInside(const State& advanced, double t) {
    for (; outputTime() < t; ++k_) {
      if (!interpolating_)
        throw std::runtime_error("integrator stepped past the output instant t = " +
                                 formatNumber(outputTime()));
      plant_.setEpoch(between_, plant_.epoch(advanced));
      if (stepper_.interpolates())
        stepper_.interpolate(outputTime(), between_);
      else
        interpolate(plant_, before_, advanced, outputTime(), between_);
      record(recorder_, between_, dense_);
    }
  }

  // The drive's piecewise inputs switch here, between two steps; a row at this instant shows the
  // new inputs. Full-rate records hold both sides of the jump (two rows at one t), so that peaks
  // see it and integrals over the next step start from it.
  bool switchDriveInputs(double t) {
    plant_.setEpoch(stepper_.updState(), t);
    stepper_.restart();
    next_break_ = plant_.drive().nextBreakpoint(t);
    system_.realize(stepper_.state(), Stage::Velocity);
    if (dense_ && outputTime() != t) record(*dense_, stepper_.state());
    return true;
  }

  const plant::Plant& plant_;
  const MultibodySystem& system_;
  const RunSettings& settings_;
  Stepper& stepper_;
  Recorder& recorder_;
  Recorder* dense_;  // the full-rate record, or null
  const bool interpolating_;
  const double T_;
  double next_break_;
  WorkLimits limits_;
  long k_ = 1;
  State between_;  // interpolated rows are made in this one
  StepEnd before_;
};

}  // namespace

RunResult simulate(const plant::Plant& plant, const plant::InitialConditions& ic,
                   const RunSettings& settings, const TraceExtension* extension, bool full_rate) {
  RunResult result;
  Recorder recorder(plant, extension);
  Recorder dense(plant, extension);
  std::unique_ptr<Stepper> stepper;
  try {
    checkSettings(settings);
    // Inside the try: Simbody throws for what it cannot build or start from.
    stepper = makeStepper(
        plant.system(), settings.integrator, full_rate || settings.integrator.interpolate_output,
        [&plant](State& s) { plant.normalizeBaseAttitude(s); }, plant.makeInitialState(ic));
    IntegrationLoop(plant, settings, *stepper, recorder, full_rate ? &dense : nullptr).run();
  } catch (const std::exception& e) {
    result.ok = false;
    result.failure = e.what();
  }
  result.steps = stepper ? static_cast<int>(stepper->steps()) : 0;
  result.trace = std::move(recorder.trace);
  result.trace.shrinkToFit();
  if (full_rate) {
    result.full_rate = std::move(dense.trace);
    result.full_rate.shrinkToFit();
  }
  return result;
}

}  // namespace spacearm::sim
