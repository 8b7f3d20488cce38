// A second, independent evaluation of the rule base with fuzzylite 6.0 (Takagi-Sugeno engine:
// Gaussian input terms, AlgebraicProduct conjunction, constant consequents, weighted average).
#include <gtest/gtest.h>

#include <fl/Headers.h>

#include <algorithm>
#include <cmath>
#include <memory>
#include <string>
#include <vector>

#include "control/FuzzyGainScheduler.h"

namespace spacearm::control {
namespace {

const char* const kTerms[7] = {"NB", "NM", "NS", "ZO", "PS", "PM", "PB"};

// The rule base written out from the printed tables as text, independent of the scheduler's
// RuleTable values (rows e, columns de).
const char* const kTable1[7] = {"SBBBBBS", "SBBBBBS", "SSBBBSS", "SSSBSSS",
                                "SSBBBSS", "SBBBBBS", "SBBBBBS"};
const char* const kTable2[7] = {"BSSSSSB", "BBSSSBB", "BBBSBBB", "BBBBBBB",
                                "BBBSBBB", "BBSSSBB", "BSSSSSB"};
const char* const kTable3[7] = {"1111111", "2211122", "3221223", "3322233",
                                "3221223", "2211122", "1111111"};

class FuzzyliteEngine {
 public:
  explicit FuzzyliteEngine(bool lock_inputs_in_range) {
    fl::fuzzylite::setMachEps(0.0);  // keep rules however weakly they fire
    engine_ = std::make_unique<fl::Engine>("kharabian");
    for (const char* name : {"e", "de"}) {
      auto* input = new fl::InputVariable(name, -1.0, 1.0);
      input->setLockValueInRange(lock_inputs_in_range);
      for (int k = 0; k < 7; ++k) input->addTerm(new fl::Gaussian(kTerms[k], -1.0 + k / 3.0, 0.3));
      engine_->addInputVariable(input);
    }
    KPN_ = addOutput("KPN", {{"S", 0.0}, {"B", 1.0}});
    KDN_ = addOutput("KDN", {{"S", 0.0}, {"B", 1.0}});
    alpha_ = addOutput("alpha", {{"A1", 1.0}, {"A2", 2.0}, {"A3", 3.0}});

    auto* rules = new fl::RuleBlock("rules");
    rules->setConjunction(new fl::AlgebraicProduct);
    rules->setImplication(new fl::AlgebraicProduct);
    rules->setActivation(new fl::General);
    for (int i = 0; i < 7; ++i)
      for (int j = 0; j < 7; ++j) {
        const std::string antecedent =
            std::string("if e is ") + kTerms[i] + " and de is " + kTerms[j] + " then ";
        rules->addRule(fl::Rule::parse(antecedent + "KPN is " + kTable1[i][j], engine_.get()));
        rules->addRule(fl::Rule::parse(antecedent + "KDN is " + kTable2[i][j], engine_.get()));
        rules->addRule(fl::Rule::parse(antecedent + "alpha is A" + kTable3[i][j], engine_.get()));
      }
    engine_->addRuleBlock(rules);
    std::string status;
    ready_ = engine_->isReady(&status);
    status_ = status;
  }

  bool ready() const { return ready_; }
  const std::string& status() const { return status_; }

  void evaluate(double e, double de, double& KPN, double& KDN, double& alpha) {
    engine_->setInputValue("e", e);
    engine_->setInputValue("de", de);
    engine_->process();
    KPN = KPN_->getValue();
    KDN = KDN_->getValue();
    alpha = alpha_->getValue();
  }

 private:
  fl::OutputVariable* addOutput(const std::string& name,
                                std::initializer_list<std::pair<const char*, double>> terms) {
    auto* output = new fl::OutputVariable(name, 0.0, 3.0);
    output->setDefuzzifier(new fl::WeightedAverage("TakagiSugeno"));
    output->setAggregation(nullptr);
    output->setDefaultValue(fl::nan);
    for (const auto& [term, value] : terms) output->addTerm(new fl::Constant(term, value));
    engine_->addOutputVariable(output);
    return output;
  }

  std::unique_ptr<fl::Engine> engine_;
  fl::OutputVariable *KPN_ = nullptr, *KDN_ = nullptr, *alpha_ = nullptr;
  bool ready_ = false;
  std::string status_;
};

// The grid compared: every (e, de) on a square of `steps` + 1 points a side over
// [-half_width, half_width], de shifted off the term centres by 0.0123.
struct GridPoint {
  double e, de;
};
std::vector<GridPoint> squareGrid(double half_width, int steps) {
  std::vector<GridPoint> grid;
  for (int a = 0; a <= steps; ++a)
    for (int b = 0; b <= steps; ++b)
      grid.push_back({-half_width + 2 * half_width * a / steps,
                      -half_width + 2 * half_width * b / steps + 0.0123});
  return grid;
}

struct GridComparison {
  std::size_t compared = 0;         // points where fuzzylite gave finite outputs to compare with
  double max_difference = 0;        // over the three outputs
  double min_KPN = 1, max_KPN = 0;  // the range of K'_p over the grid (fuzzylite's values)
  double min_alpha = 3, max_alpha = 1;
  GridPoint worst{0, 0};
};

GridComparison compareOnGrid(bool clamp, const std::vector<GridPoint>& grid) {
  FuzzyliteEngine reference(clamp);
  EXPECT_TRUE(reference.ready()) << reference.status();
  FuzzySchedulerParameters p;
  p.clamp_to_universe = clamp;
  const FuzzyGainScheduler scheduler(p);
  GridComparison c;
  for (const GridPoint& x : grid) {
    double KPN, KDN, alpha;
    reference.evaluate(x.e, x.de, KPN, KDN, alpha);
    if (!(std::isfinite(KPN) && std::isfinite(KDN) && std::isfinite(alpha))) continue;
    const ScheduledGains g = scheduler.evaluate(x.e, x.de);
    ++c.compared;
    for (double d : {g.KPN - KPN, g.KDN - KDN, g.alpha - alpha})
      if (!(std::abs(d) <= c.max_difference)) {  // a NaN difference is the worst too
        c.max_difference = std::isnan(d) ? INFINITY : std::abs(d);
        c.worst = x;
      }
    c.min_KPN = std::min(c.min_KPN, KPN);
    c.max_KPN = std::max(c.max_KPN, KPN);
    c.min_alpha = std::min(c.min_alpha, alpha);
    c.max_alpha = std::max(c.max_alpha, alpha);
  }
  return c;
}

// Both evaluations on every point of the grid (fuzzylite finite everywhere: no point skipped),
// within 1e-12 of each other, and the grid reaches beyond the universe and spans the map.
void expectAgreementOnGrid(bool clamp, double half_width) {
  const std::vector<GridPoint> grid = squareGrid(half_width, 40);
  const GridComparison c = compareOnGrid(clamp, grid);
  EXPECT_EQ(c.compared, grid.size());
  EXPECT_LT(c.max_difference, 1e-12) << "worst at (" << c.worst.e << ", " << c.worst.de << ")";
  // The grid exercises the clamp (or its absence): a quarter of it or more lies outside [-1, 1].
  const auto outside =
      static_cast<std::size_t>(std::count_if(grid.begin(), grid.end(), [](const GridPoint& x) {
        return std::abs(x.e) > 1 || std::abs(x.de) > 1;
      }));
  EXPECT_GT(outside, grid.size() / 4);
  // Not a flat map: K'_p and alpha run over most of [0, 1] and [1, 3].
  EXPECT_GT(c.max_KPN - c.min_KPN, 0.9);
  EXPECT_GT(c.max_alpha - c.min_alpha, 1.5);
}

TEST(FuzzyliteComparison, UnclampedMapAgreesOnAGrid) {
  expectAgreementOnGrid(false, 1.6);
}

TEST(FuzzyliteComparison, ClampedMapAgreesWithLockedInputRange) {
  expectAgreementOnGrid(true, 2.0);
}

// The comparison can fail: a scheduler with one rule consequent changed (Table 1, (ZO, ZO) made
// Small) differs from fuzzylite's printed table by far more than the bound.
TEST(FuzzyliteComparison, DetectsAChangedRule) {
  FuzzyliteEngine reference(true);
  ASSERT_TRUE(reference.ready()) << reference.status();
  FuzzySchedulerParameters p;
  p.KPN_rules[3][3] = GainTerm::Small;
  const FuzzyGainScheduler changed(p);
  double KPN, KDN, alpha;
  reference.evaluate(0.0, 0.0, KPN, KDN, alpha);
  EXPECT_GT(std::abs(changed.evaluate(0.0, 0.0).KPN - KPN), 0.1);
  EXPECT_NEAR(changed.evaluate(0.0, 0.0).KDN, KDN, 1e-12);  // the other tables are unchanged
}

TEST(FuzzyliteComparison, AgreesWithTheReferenceValue) {
  FuzzyliteEngine reference(false);
  double KPN, KDN, alpha;
  reference.evaluate(0.5, -0.3, KPN, KDN, alpha);
  EXPECT_NEAR(KPN, 0.808879048992199, 1e-12);
  EXPECT_NEAR(KDN, 0.494940221653758, 1e-12);
  EXPECT_NEAR(alpha, 1.530162065573942, 1e-12);
}

}  // namespace
}  // namespace spacearm::control
