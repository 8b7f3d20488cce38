// The sweep's draws: known values of the generator, draws independent of sharding, physical plants.
#include <gtest/gtest.h>

#include <cmath>
#include <set>
#include <stdexcept>

#include "sweep/PlantDraws.h"
#include "sweep/SweepRun.h"

namespace spacearm::sweep {
namespace {

// The expected values were computed independently with these lines of Python (integers are
// unbounded there, hence the masks), which follow the published SplitMix64:
//
//   M = (1 << 64) - 1; G = 0x9E3779B97F4A7C15
//   def mix(z):
//       z = ((z ^ (z >> 30)) * 0xBF58476D1CE4E5B9) & M
//       z = ((z ^ (z >> 27)) * 0x94D049BB133111EB) & M
//       return z ^ (z >> 31)
//   def run_seed(seed, k): return mix((seed + (k + 1) * G) & M)
//   def draws(s, n):
//       out = []
//       for _ in range(n): s = (s + G) & M; out.append(mix(s))
//       return out
//   u = lambda x: (x >> 11) * 2**-53
//   factor = lambda x, spread: 1 + spread * (2 * u(x) - 1)
TEST(PlantDraws, SplitMix64GivesItsPublishedFirstOutput) {
  // The first output from state 0, as in the reference implementation's test vectors.
  SplitMix64 g(0);
  EXPECT_EQ(g.next(), 0xe220a8397b1dcdafull);
}

TEST(PlantDraws, RunSeedsAndDrawsAreTheKnownValues) {
  EXPECT_EQ(runSeed(1, 0), 0x910a2dec89025cc1ull);
  EXPECT_EQ(runSeed(1, 5), 0xc34d0bff90150280ull);
  EXPECT_EQ(runSeed(42, 0), 0xbdd732262feb6e95ull);
  EXPECT_EQ(runSeed(42, 99), 0x39feecac1eb4a198ull);
  SplitMix64 g(runSeed(1, 0));
  EXPECT_EQ(g.next(), 0x5e41ab087439611eull);
  EXPECT_EQ(g.next(), 0xf18d6ce93d6cf1eeull);
  EXPECT_EQ(g.next(), 0x0b95f66d327e8d78ull);
  EXPECT_EQ(unitInterval(0x5e41ab087439611eull), 0.36818951565166946);
  EXPECT_EQ(unitInterval(0x0b95f66d327e8d78ull), 0.04525699773739167);
  // The extremes: 0 and the largest double below 1.
  EXPECT_EQ(unitInterval(0), 0.0);
  EXPECT_EQ(unitInterval(~0ull), 1.0 - 0x1.0p-53);
  // Three bodies: mass factors are the run's first three outputs.
  const PlantFactors f = drawFactors(runSeed(1, 5), 3, 0.2);
  EXPECT_EQ(f.mass[0], 1.1975627006118625);
  EXPECT_EQ(f.mass[1], 0.8584646654328921);
  EXPECT_EQ(f.mass[2], 1.1431503474195008);
  const PlantFactors h = drawFactors(runSeed(42, 99), 1, 0.2);
  EXPECT_EQ(h.mass[0], 1.0598653173730426);
  EXPECT_EQ(h.inertia[0], 1.0023968489133863);
  EXPECT_EQ(h.length[0], 1.049418385651186);
}

// The normal draws, against the same arithmetic in another language (Python's floats are IEEE
// doubles, its sum in the same order): the Irwin-Hall sum of twelve outputs less 6, times
// spread / 3; run 170 of seed 7 redraws once (a sum beyond +-3).
TEST(PlantDraws, NormalDrawsAreTheKnownValues) {
  const PlantFactors f = drawFactors(runSeed(1, 5), 3, 0.2, "normal");
  EXPECT_EQ(f.mass[0], 1.1054583292848992);
  EXPECT_EQ(f.mass[1], 1.0910364782128454);
  EXPECT_EQ(f.mass[2], 1.1047091585515363);
  const PlantFactors h = drawFactors(runSeed(42, 99), 1, 0.2, "normal");
  EXPECT_EQ(h.mass[0], 1.0393578339588532);
  EXPECT_EQ(h.inertia[0], 0.9419965996266826);
  EXPECT_EQ(h.length[0], 0.9651052464863786);
  const PlantFactors r = drawFactors(runSeed(7, 170), 3, 0.3, "normal");
  EXPECT_EQ(r.mass[0], 0.9156012851489905);
  EXPECT_EQ(r.mass[1], 0.8110015542660562);
  EXPECT_EQ(r.mass[2], 1.005713584708541);
  EXPECT_THROW(drawFactors(1, 1, 0.2, "gaussian"), std::invalid_argument);
}

// Within +-spread always; over many runs the mean is 1 and the standard deviation that of a
// normal of sigma spread / 3 truncated at 3 sigma (0.9866 sigma), to sampling error.
TEST(PlantDraws, NormalDrawsHaveTheirMomentsAndStayWithinTheSpread) {
  const double spread = 0.3, sigma = spread / 3;
  double sum = 0, sum2 = 0;
  long n = 0;
  for (long k = 0; k < 4000; ++k) {
    const PlantFactors f = drawFactors(runSeed(3, k), 3, spread, "normal");
    for (const auto* v : {&f.mass, &f.inertia, &f.length})
      for (double x : *v) {
        EXPECT_GE(x, 1 - spread);
        EXPECT_LE(x, 1 + spread);
        sum += x - 1;
        sum2 += (x - 1) * (x - 1);
        ++n;
      }
  }
  const double mean = sum / n, sd = std::sqrt(sum2 / n - mean * mean);
  EXPECT_NEAR(mean, 0, 4 * sigma / std::sqrt(n));  // 4 standard errors
  EXPECT_NEAR(sd / sigma, 0.9866, 0.02);
}

TEST(PlantDraws, ARunsDrawsDependOnlyOnTheSeedAndItsIndex) {
  scenario::Scenario sc;
  sc.controllers = {control::ControllerKind::Pid};
  scenario::SweepSettings s;
  s.runs = 23;
  const auto direct = [&](long k) { return drawnScenario(sc, s, k).system; };
  for (long shards : {1L, 2L, 4L, 7L}) {
    std::set<long> seen;
    for (long part = 1; part <= shards; ++part)
      for (long k : shardRuns(s.runs, part, shards)) {
        EXPECT_TRUE(seen.insert(k).second) << "run " << k << " in two shards of " << shards;
        // Drawn in a shard's order (after other runs) or alone: the same plant.
        EXPECT_TRUE(model::sameSystem(drawnScenario(sc, s, k).system, direct(k)));
      }
    EXPECT_EQ(seen.size(), 23u) << shards << " shards";
  }
  // Another run, another plant; another seed, another plant.
  EXPECT_FALSE(model::sameSystem(direct(3), direct(4)));
  scenario::SweepSettings other = s;
  other.seed = 2;
  EXPECT_FALSE(model::sameSystem(drawnScenario(sc, other, 3).system, direct(3)));
}

TEST(PlantDraws, PlantsStayPhysicalAndOnlyTheChosenParametersMove) {
  const model::ManipulatorParameters m = model::table4();
  for (long k = 0; k < 200; ++k) {
    const PlantFactors f = drawFactors(runSeed(7, k), m.bodies.size(), 0.95);
    for (const auto* v : {&f.mass, &f.inertia, &f.length})
      for (double x : *v) {
        EXPECT_GE(x, 0.05);
        EXPECT_LT(x, 1.95);
      }
    const model::ManipulatorParameters p = drawnPlant(m, f, {"mass", "inertia", "length"});
    EXPECT_TRUE(model::validate(p).empty()) << "run " << k;
    const model::ManipulatorParameters only = drawnPlant(m, f, {"inertia"});
    for (std::size_t i = 0; i < m.bodies.size(); ++i) {
      EXPECT_EQ(only.bodies[i].mass, m.bodies[i].mass);
      EXPECT_EQ(only.bodies[i].L, m.bodies[i].L);
      EXPECT_EQ(only.bodies[i].R, m.bodies[i].R);
      EXPECT_EQ(only.bodies[i].inertia, m.bodies[i].inertia * f.inertia[i]);
      // Leaving mass out does not shift the inertia draws: the stream has fixed places.
      EXPECT_EQ(only.bodies[i].inertia, p.bodies[i].inertia);
    }
  }
}

TEST(PlantDraws, ColumnsNameEachBodysDrawnParameters) {
  EXPECT_EQ(drawColumns(3, {"mass", "length"}),
            (std::vector<std::string>{"m0", "m1", "m2", "len0", "len1", "len2"}));
  const model::ManipulatorParameters m = model::table4();
  const std::vector<double> v = drawValues(m, {"mass", "inertia", "length"});
  ASSERT_EQ(v.size(), 9u);
  EXPECT_EQ(v[0], m.bodies[0].mass);
  EXPECT_EQ(v[4], m.bodies[1].inertia(2, 2));
  EXPECT_EQ(v[8], m.bodies[2].L.norm() + m.bodies[2].R.norm());
}

}  // namespace
}  // namespace spacearm::sweep
