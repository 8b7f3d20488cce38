// The integrator methods by name, as scenario files give them.
#include "sim/Run.h"

namespace spacearm::sim {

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
    case IntegratorMethod::Dop853:
      return "dop853";
  }
  return "?";
}

namespace {

constexpr IntegratorMethod kMethods[] = {
    IntegratorMethod::RungeKuttaMerson, IntegratorMethod::RungeKuttaFeldberg,
    IntegratorMethod::RungeKutta3,      IntegratorMethod::CPodes,
    IntegratorMethod::Verlet,           IntegratorMethod::Dop853};

}  // namespace

std::string integratorMethodNames() {
  std::string names;
  for (IntegratorMethod m : kMethods) names += (names.empty() ? "" : ", ") + toString(m);
  return names;
}

bool parseIntegratorMethod(const std::string& name, IntegratorMethod& out) {
  for (IntegratorMethod m : kMethods)
    if (toString(m) == name) {
      out = m;
      return true;
    }
  return false;
}

}  // namespace spacearm::sim
