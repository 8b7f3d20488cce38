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
