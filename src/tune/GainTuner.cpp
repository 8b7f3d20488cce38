// The gain tuner: ISRES over the box, then COBYLA from its best point; every evaluation kept.
#include "tune/GainTuner.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <nlopt.hpp>
#include <stdexcept>

namespace spacearm::tune {

namespace {

// What NLopt sees of a failed evaluation, objective and constraints alike: worse than any run,
// finite (ISRES squares violations; COBYLA takes differences).
constexpr double kFailedValue = 1e20;

// The search runs on the free variables mapped onto [0, 1] (one step size fits them all); the
// held ones (lower == upper) are put back before each evaluation.
class Search {
 public:
  explicit Search(const TuneProblem& p) : p_(p) {
    for (std::size_t i = 0; i < p.lower.size(); ++i)
      if (p.upper[i] > p.lower[i]) free_.push_back(i);
  }

  std::size_t freeCount() const { return free_.size(); }

  // The start in the unit box: the given point clamped into the box, else the centre.
  std::vector<double> startUnit() const {
    std::vector<double> u(free_.size(), 0.5);
    if (p_.start.empty()) return u;
    for (std::size_t k = 0; k < free_.size(); ++k) {
      const std::size_t i = free_[k];
      u[k] = std::clamp((p_.start[i] - p_.lower[i]) / (p_.upper[i] - p_.lower[i]), 0.0, 1.0);
    }
    return u;
  }

  std::vector<double> point(const std::vector<double>& u) const {
    std::vector<double> x = p_.lower;
    for (std::size_t k = 0; k < free_.size(); ++k) {
      const std::size_t i = free_[k];
      x[i] = std::clamp(p_.lower[i] + u[k] * (p_.upper[i] - p_.lower[i]), p_.lower[i], p_.upper[i]);
    }
    return x;
  }

  // NLopt asks for the objective, then the constraints, of one point: one evaluation serves both.
  const Evaluation& at(const std::vector<double>& u) {
    if (made_ && u == last_u_) return last_;
    last_u_ = u;
    made_ = true;
    const std::vector<double> x = point(u);
    last_ = p_.evaluate(x);
    if (last_.ok && last_.constraints.size() != p_.constraint_count)
      throw std::logic_error("tune: an evaluation gave the wrong number of constraints");
    last_.constraints.resize(p_.constraint_count);
    ++result_.evaluations;
    if (!last_.ok) ++result_.failed_evaluations;
    if (result_.x.empty() || better(last_, result_.best)) {
      best_u_ = u;
      result_.x = x;
      result_.best = last_;
    }
    return last_;
  }

  double objective(const std::vector<double>& u) {
    const Evaluation& e = at(u);
    return e.ok && std::isfinite(e.objective) ? e.objective : kFailedValue;
  }

  void constraints(unsigned m, double* out, const double* u) {
    const Evaluation& e = at(std::vector<double>(u, u + free_.size()));
    for (unsigned j = 0; j < m; ++j)
      out[j] = e.ok && std::isfinite(e.constraints[j]) ? e.constraints[j] : kFailedValue;
  }

  TuneResult& result() { return result_; }

  // The best point so far, in the unit box, its evaluation the one at hand (no second run).
  std::vector<double> resumeFromBest() {
    last_u_ = best_u_;
    last_ = result_.best;
    made_ = true;
    return best_u_;
  }

 private:
  const TuneProblem& p_;
  std::vector<std::size_t> free_;
  std::vector<double> last_u_, best_u_;
  Evaluation last_;
  bool made_ = false;
  TuneResult result_;
};

double objectiveThunk(const std::vector<double>& u, std::vector<double>&, void* data) {
  return static_cast<Search*>(data)->objective(u);
}

void constraintsThunk(unsigned m, double* out, unsigned, const double* u, double*, void* data) {
  static_cast<Search*>(data)->constraints(m, out, u);
}

// Runs one NLopt stage from u; its end (budget spent, tolerance reached, round-off) is no error:
// the best point is in the search's record whatever NLopt returns.
void runStage(nlopt::opt& opt, Search& search, std::vector<double> u, std::size_t constraints) {
  opt.set_min_objective(objectiveThunk, &search);
  if (constraints > 0)
    opt.add_inequality_mconstraint(constraintsThunk, &search,
                                   std::vector<double>(constraints, 0.0));
  opt.set_lower_bounds(std::vector<double>(u.size(), 0.0));
  opt.set_upper_bounds(std::vector<double>(u.size(), 1.0));
  double f = 0;
  try {
    opt.optimize(u, f);
  } catch (const nlopt::roundoff_limited&) {
  }
}

}  // namespace

double violation(const Evaluation& e) {
  if (!e.ok) return std::numeric_limits<double>::infinity();
  double v = 0;
  for (double c : e.constraints)
    v += std::isnan(c) ? std::numeric_limits<double>::infinity() : std::max(c, 0.0);
  return v;
}

bool better(const Evaluation& a, const Evaluation& b) {
  const double va = violation(a), vb = violation(b);
  const bool fa = va == 0 && std::isfinite(a.objective), fb = vb == 0 && std::isfinite(b.objective);
  if (fa != fb) return fa;
  if (fa) return a.objective < b.objective;
  return va < vb;
}

TuneResult tune(const TuneProblem& p) {
  if (p.lower.empty() || p.lower.size() != p.upper.size())
    throw std::invalid_argument("tune: the box needs a lower and an upper bound per variable");
  for (std::size_t i = 0; i < p.lower.size(); ++i)
    if (!(p.lower[i] <= p.upper[i]) || !std::isfinite(p.lower[i]) || !std::isfinite(p.upper[i]))
      throw std::invalid_argument("tune: variable " + std::to_string(i) +
                                  " has no finite lower <= upper bound");
  if (p.evaluations < 2) throw std::invalid_argument("tune: the budget must be at least 2");
  if (!(p.polish_share >= 0 && p.polish_share < 1))
    throw std::invalid_argument("tune: the polish share must be in [0, 1)");
  if (!p.evaluate) throw std::invalid_argument("tune: no objective");
  if (!p.start.empty() && p.start.size() != p.lower.size())
    throw std::invalid_argument("tune: the start needs a value per variable");

  Search search(p);
  const std::size_t n = search.freeCount();
  if (n == 0) {
    // Nothing to choose: the one point, evaluated once.
    search.at({});
    search.result().feasible = violation(search.result().best) == 0;
    return search.result();
  }
  const int polish_budget = static_cast<int>(std::floor(p.evaluations * p.polish_share));
  const int global_budget = p.evaluations - polish_budget;

  // Global: ISRES (stochastic ranking evolution strategy; the box and inequality constraints
  // natively), from the start (its first individual), its random numbers from the seed alone.
  nlopt::srand(static_cast<unsigned long>(p.seed));
  nlopt::opt global(nlopt::GN_ISRES, static_cast<unsigned>(n));
  // A population small enough for several generations within the budget (NLopt's default,
  // 20 (n + 1), would leave two or three).
  const int population = std::max(4, std::min(10 * static_cast<int>(n + 1), global_budget / 6));
  global.set_population(static_cast<unsigned>(population));
  global.set_maxeval(global_budget);
  runStage(global, search, search.startUnit(), p.constraint_count);
  TuneResult& r = search.result();
  r.global_evaluations = r.evaluations;
  r.global_algorithm = global.get_algorithm_name();

  // Polish: COBYLA (linear models of objective and constraints, so it lands on a binding
  // constraint) from the best point so far, with what is left of the budget.
  const int left = p.evaluations - r.evaluations;
  if (left > 0) {
    nlopt::opt local(nlopt::LN_COBYLA, static_cast<unsigned>(n));
    local.set_maxeval(left);
    local.set_initial_step(std::vector<double>(n, 0.05));
    local.set_xtol_abs(std::vector<double>(n, 1e-9));
    local.set_ftol_rel(1e-12);
    runStage(local, search, search.resumeFromBest(), p.constraint_count);
    r.polish_algorithm = local.get_algorithm_name();
  }
  r.polish_evaluations = r.evaluations - r.global_evaluations;
  r.feasible = violation(r.best) == 0 && std::isfinite(r.best.objective);
  return r;
}

}  // namespace spacearm::tune
