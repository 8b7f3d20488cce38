// Sampling the reference shapes and listing their jumps.
#include "control/Reference.h"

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
             },
             shape_);
  return out;
}

}  // namespace spacearm::control
