// The gain tuner: the best point of a box under inequality constraints, by a seeded global search
// (NLopt's ISRES) and a local polish (COBYLA) from its best point, on a fixed evaluation budget.
#pragma once

#include <cstdint>
#include <functional>
#include <string>
#include <vector>

namespace spacearm::tune {

// What one evaluation of a point gives: the objective and the constraint values (feasible when
// every one is <= 0), or a failure (the point is infeasible, the search goes on).
struct Evaluation {
  bool ok = false;
  double objective = 0;
  std::vector<double> constraints;
};

struct TuneProblem {
  std::vector<double> lower, upper;  // the box; a variable with lower == upper is held there
  // The first point evaluated (clamped into the box), so that the result is never worse than it;
  // empty: the box's centre.
  std::vector<double> start;
  std::size_t constraint_count = 0;
  std::function<Evaluation(const std::vector<double>&)> evaluate;
  int evaluations = 300;       // the whole budget, both stages
  double polish_share = 0.25;  // of the budget, left for the local polish
  std::uint64_t seed = 1;
};

struct TuneResult {
  bool feasible = false;  // a feasible point was found (else: the least violating one)
  std::vector<double> x;  // the best point (every variable, the held ones too)
  Evaluation best;        // its evaluation
  int evaluations = 0;    // made in all
  int global_evaluations = 0, polish_evaluations = 0;
  int failed_evaluations = 0;  // of them, runs that failed
  std::string global_algorithm, polish_algorithm;
};

// The sum of the constraints' violations (0 when feasible; infinite for a failed evaluation).
double violation(const Evaluation& e);

// Whether a is better than b: feasible before infeasible, then the lower objective among the
// feasible and the lower violation among the infeasible; ties keep b (the earlier point).
bool better(const Evaluation& a, const Evaluation& b);

// Same problem and seed, same result, bit for bit. Throws std::invalid_argument for an empty
// or inverted box, a start of another size, a budget under 2, or a polish share outside [0, 1).
TuneResult tune(const TuneProblem& problem);

}  // namespace spacearm::tune
