// Cost of one evaluation of the controller-side model: M*(q) and C*(q, dq) of Table 4's DEM.
#include <benchmark/benchmark.h>

#include "model/ReducedDynamics.h"

namespace {

using namespace spacearm::model;

void reducedDynamics(benchmark::State& state) {
  const DemParameters dem = mapToDem(table4());
  ReducedDynamics r(dem);
  Eigen::Vector2d q(0.3, -0.7), dq(0.2, 0.1);
  for (auto _ : state) {
    computeReducedDynamics(dem, q, dq, r);
    benchmark::DoNotOptimize(r.C(0, 0));
    q(0) += 1e-9;  // a new pose each time
  }
}
BENCHMARK(reducedDynamics);

}  // namespace
