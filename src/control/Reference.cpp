// Sampling the reference shapes and listing their jumps and motions.
#include "control/Reference.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <utility>

namespace spacearm::control {

namespace {

template <class... F>
struct Overloaded : F... {
  using F::operator()...;
};
template <class... F>
Overloaded(F...) -> Overloaded<F...>;

}  // namespace

Reference::Reference(StepReference step) : shape_(step) {}
Reference::Reference(PulseReference pulse) : shape_(pulse) {
  if (!(pulse.start <= pulse.end))
    throw std::invalid_argument("pulse reference: start must not be after end");
}
Reference::Reference(SinusoidReference sinusoid) : shape_(sinusoid) {}
Reference::Reference(PiecewiseConstantReference holds) : shape_(std::move(holds)) {
  const auto& h = std::get<PiecewiseConstantReference>(shape_).holds;
  for (std::size_t k = 0; k < h.size(); ++k) {
    if (std::isnan(h[k].time))
      throw std::invalid_argument("piecewise-constant reference: a hold time is NaN");
    if (k > 0 && h[k].time < h[k - 1].time)
      throw std::invalid_argument("piecewise-constant reference: hold times must not decrease");
  }
}

Reference::Reference(QuinticReference quintic) : shape_(quintic) {
  if (!(quintic.end > quintic.start))
    throw std::invalid_argument("quintic reference: end must be after start");
}
Reference::Reference(TrapezoidReference trapezoid) : shape_(trapezoid) {
  if (!(trapezoid.max_rate > 0) || !(trapezoid.max_acceleration > 0))
    throw std::invalid_argument("trapezoid reference: max_rate and max_acceleration must be > 0");
}
Reference::Reference(SplineReference spline) : spline_(ClampedCubicSpline(spline)) {
  shape_ = std::move(spline);
}

ReferenceSample Reference::at(double t) const {
  return std::visit(
      Overloaded{
          [t](const StepReference& s) {
            return ReferenceSample{t >= s.time ? s.value : s.initial, 0, 0};
          },
          [t](const PulseReference& p) {
            return ReferenceSample{t >= p.start && t < p.end ? p.amplitude : 0.0, 0, 0};
          },
          [t](const SinusoidReference& s) {
            const double arg = s.omega * t + s.phase;
            return ReferenceSample{s.offset + s.amplitude * std::sin(arg),
                                   s.amplitude * s.omega * std::cos(arg),
                                   -s.amplitude * s.omega * s.omega * std::sin(arg)};
          },
          [t](const PiecewiseConstantReference& p) {
            double v = p.initial;
            for (const auto& h : p.holds) {
              if (h.time > t) break;
              v = h.value;
            }
            return ReferenceSample{v, 0, 0};
          },
          [t](const QuinticReference& q) { return quinticAt(q, t); },
          [t](const TrapezoidReference& r) { return trapezoidAt(r, t); },
          [this, t](const SplineReference&) { return spline_->at(t); },
      },
      shape_);
}

std::vector<ReferenceEdge> Reference::edges() const {
  std::vector<ReferenceEdge> out;
  std::visit(Overloaded{
                 [&out](const StepReference& s) {
                   if (s.value != s.initial) out.push_back({s.time, s.initial, s.value});
                 },
                 [&out](const PulseReference& p) {
                   if (p.amplitude != 0 && p.end > p.start) {
                     out.push_back({p.start, 0.0, p.amplitude});
                     out.push_back({p.end, p.amplitude, 0.0});
                   }
                 },
                 [](const SinusoidReference&) {},
                 [&out](const PiecewiseConstantReference& p) {
                   double v = p.initial;
                   for (std::size_t k = 0; k < p.holds.size(); ++k) {
                     // Holds at the same instant: only the last one takes effect.
                     if (k + 1 < p.holds.size() && p.holds[k + 1].time == p.holds[k].time) continue;
                     if (p.holds[k].value != v)
                       out.push_back({p.holds[k].time, v, p.holds[k].value});
                     v = p.holds[k].value;
                   }
                 },
                 [](const auto&) {},  // the rest-to-rest kinds are continuous
             },
             shape_);
  return out;
}

std::vector<ReferenceEdge> Reference::motions() const {
  std::vector<ReferenceEdge> out = edges();
  std::visit(Overloaded{
                 [&out](const QuinticReference& q) {
                   if (q.value != q.initial)
                     out.push_back({q.start, q.initial, q.value, q.end - q.start});
                 },
                 [&out](const TrapezoidReference& r) {
                   const double duration = trapezoidTiming(r).duration();
                   if (duration > 0) out.push_back({r.start, r.initial, r.value, duration});
                 },
                 [&out](const SplineReference& s) {
                   const auto& p = s.points;
                   bool moves = false;
                   for (const auto& point : p) moves = moves || point.value != p.front().value;
                   if (moves)
                     out.push_back({p.front().time, p.front().value, p.back().value,
                                    p.back().time - p.front().time});
                 },
                 [](const auto&) {},  // the jumps are already in
             },
             shape_);
  return out;
}

std::vector<double> Reference::breakpoints() const {
  std::vector<double> out;
  for (const auto& edge : edges()) out.push_back(edge.time);
  if (const auto* r = std::get_if<TrapezoidReference>(&shape_)) {
    const TrapezoidTiming p = trapezoidTiming(*r);
    if (p.duration() > 0)
      for (double t :
           {r->start, r->start + p.ramp, r->start + p.ramp + p.cruise, r->start + p.duration()})
        out.push_back(t);
  }
  if (const auto* s = std::get_if<SplineReference>(&shape_)) {
    out.push_back(s->points.front().time);
    out.push_back(s->points.back().time);
  }
  std::sort(out.begin(), out.end());
  out.erase(std::unique(out.begin(), out.end()), out.end());
  return out;
}

}  // namespace spacearm::control
