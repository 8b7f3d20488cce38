// A second, independent evaluation of the rule base with fuzzylite 6.0 (Takagi-Sugeno engine:
// Gaussian input terms, AlgebraicProduct conjunction, constant consequents, weighted average).
#include <gtest/gtest.h>

#include <fl/Headers.h>

#include <memory>
#include <string>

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

void compareOnGrid(bool clamp, double half_width) {
  FuzzyliteEngine reference(clamp);
  ASSERT_TRUE(reference.ready()) << reference.status();
  FuzzySchedulerParameters p;
  p.clamp_to_universe = clamp;
  const FuzzyGainScheduler scheduler(p);
  int points = 0;
  for (int a = 0; a <= 40; ++a)
    for (int b = 0; b <= 40; ++b) {
      const double e = -half_width + 2 * half_width * a / 40.0;
      const double de = -half_width + 2 * half_width * b / 40.0 + 0.0123;
      double KPN, KDN, alpha;
      reference.evaluate(e, de, KPN, KDN, alpha);
      const ScheduledGains g = scheduler.evaluate(e, de);
      EXPECT_NEAR(g.KPN, KPN, 1e-12) << e << ", " << de;
      EXPECT_NEAR(g.KDN, KDN, 1e-12) << e << ", " << de;
      EXPECT_NEAR(g.alpha, alpha, 1e-12) << e << ", " << de;
      ++points;
    }
  EXPECT_EQ(points, 41 * 41);
}

TEST(FuzzyliteComparison, UnclampedMapAgreesOnAGrid) {
  compareOnGrid(false, 1.6);
}

TEST(FuzzyliteComparison, ClampedMapAgreesWithLockedInputRange) {
  compareOnGrid(true, 2.0);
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
