// `spacearm tune` through the real executable: the answer of a case worked by hand, the tuned
// file run back to the printed objective, the same bytes twice, bad input refused.
#include <gtest/gtest.h>

#include <cmath>
#include <fstream>
#include <nlohmann/json.hpp>
#include <regex>

#include "cli/Spacearm.h"

namespace spacearm::testing {
namespace {

namespace fs = std::filesystem;

const std::string kCase = std::string(SPACEARM_SOURCE_DIR) + "/tests/cli/tune-pid-step.toml";

// The hand case's command: K'_p the one free gain, peak_torque <= X.
std::string handCase(const std::string& bound, const fs::path& out) {
  return "tune '" + kCase + "' --controller pid --alpha-range 3,3 --limit 'peak_torque<=" + bound +
         "' --evaluations 30 --out '" + out.string() + "'";
}

struct Printed {
  double KPN, KDN, alpha, iae, peak_torque;
};

Printed tunedLine(const Result& r) {
  const std::regex line(
      "tuned:  KPN = (\\S+), KDN = (\\S+), alpha = (\\S+): iae = (\\S+) rad s, peak_torque = "
      "(\\S+) N m \\(holds\\)");
  std::smatch m;
  if (!std::regex_search(r.out, m, line)) throw std::runtime_error("no tuned line in\n" + r.out);
  return {std::stod(m[1]), std::stod(m[2]), std::stod(m[3]), std::stod(m[4]), std::stod(m[5])};
}

// At t = 0 pid's torque is K_P e(0) = 0.5 K_P (de(0) = 0 from rest, z(0) = 0), the run's peak;
// IAE falls with K_P (measured: 0.439 at K_P = 4 down to 0.278 at 12), so the best K_P under
// peak_torque <= X is X / 0.5, K'_p = (2 X - K_Pmin) / (K_Pmax - K_Pmin). COBYLA lands on the
// constraint within rounding: 1e-9 asked. Both sides of the centre (K'_p = 0.5).
TEST(TuneCommand, FindsTheGainWorkedByHandOnTheTorqueLimit) {
  const fs::path dir = freshDir("tune", "hand");
  for (const auto& [bound, expected] : std::vector<std::pair<std::string, double>>{
           {"3.3", (6.6 - 4) / 8}, {"5.1", (10.2 - 4) / 8}}) {
    const Result r = spacearm(handCase(bound, dir / "t.toml"));
    ASSERT_EQ(r.status, 0) << r.out;
    // The hand relation itself, at the centre (K_P = 8): a peak of 0.5 K_P = 4 N m.
    EXPECT_TRUE(has(r, "centre: KPN = 0.5, KDN = 0.5, alpha = 3: iae = ")) << r.out;
    EXPECT_TRUE(has(r, ", peak_torque = 4 N m (")) << r.out;
    EXPECT_TRUE(has(r, "objective iae (summed over joints 2, 3), limits peak_torque<=" + bound +
                           " (the worst of joints 2, 3)"))
        << r.out;
    const Printed p = tunedLine(r);
    EXPECT_NEAR(p.KPN, expected, 1e-9) << r.out;
    EXPECT_EQ(p.KDN, 0.5);  // held: K_D's range is one value
    EXPECT_EQ(p.alpha, 3.0);
    EXPECT_LE(p.peak_torque, std::stod(bound));
    EXPECT_NEAR(p.peak_torque, std::stod(bound), 1e-8);
  }
}

// ctc's torque at t = 0 is M*(q0) 3 w^2 e(0) (dq = 0, z = 0), the run's peak, so the peak grows
// as w^2 and peak_torque <= X binds at w = w_c sqrt(X / P_c), P_c the centre's peak; IAE falls as
// w grows. The centre of w's logarithmic range is the scenario's w (4.5 rad/s).
TEST(TuneCommand, FindsCtcsOmegaByTheSquareLawOfItsFirstTorque) {
  const fs::path dir = freshDir("tune", "ctc");
  const Result r = spacearm("tune '" + kCase +
                            "' --controller ctc --limit 'peak_torque<=3' --evaluations 40 "
                            "--polish-share 0.5 --out '" +
                            (dir / "t.toml").string() + "'");
  ASSERT_EQ(r.status, 0) << r.out;
  std::smatch c, t;
  ASSERT_TRUE(std::regex_search(
      r.out, c, std::regex("centre: omega = 4.5: iae = \\S+ rad s, peak_torque = (\\S+) N m")))
      << r.out;
  ASSERT_TRUE(std::regex_search(
      r.out, t,
      std::regex("tuned:  omega = (\\S+): iae = \\S+ rad s, peak_torque = (\\S+) N m \\(holds\\)")))
      << r.out;
  EXPECT_NEAR(std::stod(t[1]), 4.5 * std::sqrt(3.0 / std::stod(c[1])), 1e-8) << r.out;
  EXPECT_NEAR(std::stod(t[2]), 3.0, 1e-8);
  EXPECT_NE(readFile(dir / "t.toml").find("[control.ctc]\nomega = " + std::string(t[1])),
            std::string::npos);
}

// Per joint, the hand relation holds for joint 2 alone (pid's torque at t = 0 is K_P,2 e(0) on
// joint 2 and 0 on joint 3, whose reference is its start): K'_p[2] = (2 X - K_Pmin) / (K_Pmax -
// K_Pmin), while joint 3's K'_p goes where its own error is least.
TEST(TuneCommand, PerJointGainsAreNamedAndTheHandRelationHoldsForTheBoundJoint) {
  const fs::path dir = freshDir("tune", "per-joint");
  const Result r = spacearm("tune '" + kCase +
                            "' --controller pid --per-joint --alpha-range 3,3 --limit "
                            "'peak_torque<=3.3' --evaluations 60 --polish-share 0.5 --out '" +
                            (dir / "t.toml").string() + "'");
  ASSERT_EQ(r.status, 0) << r.out;
  std::smatch m;
  ASSERT_TRUE(std::regex_search(
      r.out, m,
      std::regex(
          "tuned:  KPN\\[2\\] = (\\S+), KDN\\[2\\] = 0.5, alpha\\[2\\] = 3, KPN\\[3\\] = (\\S+), "
          "KDN\\[3\\] = 0.5, alpha\\[3\\] = 3: ")))
      << r.out;
  EXPECT_NEAR(std::stod(m[1]), (6.6 - 4) / 8, 1e-9) << r.out;
  const std::string file = readFile(dir / "t.toml");
  std::smatch f;
  ASSERT_TRUE(
      std::regex_search(file, f, std::regex("\\[control.pid\\]\nKPN = \\[(\\S+), (\\S+)\\]")))
      << file;
  EXPECT_EQ(std::stod(f[1]), std::stod(m[1]));
  EXPECT_EQ(std::stod(f[2]), std::stod(m[2]));
}

// fsmpid's variables are factors on its gain ranges: the file holds the ranges times the printed
// factors (4-12 and 4-4 here), and runs back to the printed objective.
TEST(TuneCommand, FsmpidsScalesMultiplyItsRangesAndRunBack) {
  const fs::path dir = freshDir("tune", "fsmpid");
  const Result r = spacearm("tune '" + kCase +
                            "' --controller fsmpid --scale-range 0.5,2 --limit 'peak_torque<=6' "
                            "--evaluations 30 --out '" +
                            (dir / "t.toml").string() + "'");
  ASSERT_EQ(r.status, 0) << r.out;
  std::smatch m;
  ASSERT_TRUE(std::regex_search(
      r.out, m,
      std::regex("tuned:  KP_scale = (\\S+), KD_scale = (\\S+): iae = (\\S+) rad s, peak_torque = "
                 "(\\S+) N m \\(holds\\)")))
      << r.out;
  const double sp = std::stod(m[1]), sd = std::stod(m[2]);
  EXPECT_GE(sp, 0.5);
  EXPECT_LE(sd, 2.0);
  const auto value = [&](const std::string& file, const std::string& key) {
    std::smatch v;
    EXPECT_TRUE(std::regex_search(file, v, std::regex("\n" + key + " = (\\S+)\n"))) << key;
    return std::stod(v[1]);
  };
  const std::string file = readFile(dir / "t.toml");
  EXPECT_DOUBLE_EQ(value(file, "KP_min"), 4 * sp);
  EXPECT_DOUBLE_EQ(value(file, "KP_max"), 12 * sp);
  EXPECT_DOUBLE_EQ(value(file, "KD_min"), 4 * sd);
  const Result run =
      spacearm("run '" + (dir / "t.toml").string() + "' --out '" + (dir / "run").string() + "' -q");
  ASSERT_EQ(run.status, 0) << run.out;
  const auto j = nlohmann::json::parse(readFile(dir / "run/fsmpid/metrics.json"))["joints"];
  EXPECT_EQ(0.0 + j["2"]["iae"].get<double>() + j["3"]["iae"].get<double>(), std::stod(m[3]));
}

// The 3 s hand case's pid does not bring joint 2 inside its 2 % band in 3 s at any of the
// three points: each line says so, and a warning says the tuned gains do not settle.
TEST(TuneCommand, SaysWhenTheTunedGainsDoNotSettle) {
  const fs::path dir = freshDir("tune", "verdict");
  const Result r = spacearm(handCase("3.3", dir / "t.toml"));
  ASSERT_EQ(r.status, 0) << r.out;
  EXPECT_TRUE(has(r, "peak_torque = 3.3 N m (holds); not settled\n")) << r.out;
  EXPECT_TRUE(has(r, "peak_torque = 4 N m (violated); not settled\n")) << r.out;
  EXPECT_TRUE(has(r,
                  "warning: the tuned gains' run is not settled (joint 2: outside its 2 % "
                  "band at the end of its window)"))
      << r.out;
}

// `>=` bounds the smallest joint's value: the least effort with every joint's peak torque at
// least 1.2 N m lifts joint 3's (the smaller: 1.07 N m at the centre) to the bound.
TEST(TuneCommand, BoundsTheWeakestJointFromBelow) {
  const fs::path dir = freshDir("tune", "at-least");
  const Result r = spacearm("tune '" + kCase +
                            "' --controller pid --alpha-range 3,3 --objective effort --limit "
                            "'peak_torque>=1.2' --evaluations 30 --out '" +
                            (dir / "t.toml").string() + "'");
  ASSERT_EQ(r.status, 0) << r.out;
  EXPECT_TRUE(has(r, "limits peak_torque>=1.2 (the worst of joints 2, 3)")) << r.out;
  EXPECT_TRUE(has(r, "centre: KPN = 0.5, KDN = 0.5, alpha = 3: effort = ")) << r.out;
  // Joint 3's reaction torque, violated: 1.0714 to where the steps and rows sample its peak
  // (1.071389 on the free base's steps, 1.071455 on the planar base's).
  std::smatch m;
  ASSERT_TRUE(
      std::regex_search(r.out, m, std::regex("centre: .*peak_torque = (\\S+) N m \\(violated\\)")))
      << r.out;
  EXPECT_NEAR(std::stod(m[1]), 1.0714, 1e-4) << r.out;
  ASSERT_TRUE(
      std::regex_search(r.out, m, std::regex("tuned:  .*peak_torque = (\\S+) N m \\(holds\\)")))
      << r.out;
  EXPECT_GE(std::stod(m[1]), 1.2);
  EXPECT_LE(std::stod(m[1]), 1.201) << r.out;
}

// The file is a complete scenario: `run` reads it and gives the printed objective, to the bit.
TEST(TuneCommand, WritesAScenarioThatRunsToThePrintedObjective) {
  const fs::path dir = freshDir("tune", "rerun");
  const Result r = spacearm(handCase("5.1", dir / "t.toml"));
  ASSERT_EQ(r.status, 0) << r.out;
  const Printed p = tunedLine(r);
  const Result run =
      spacearm("run '" + (dir / "t.toml").string() + "' --out '" + (dir / "run").string() + "' -q");
  ASSERT_EQ(run.status, 0) << run.out;
  const auto m = nlohmann::json::parse(readFile(dir / "run/pid/metrics.json"));
  const auto& j = m["joints"];
  EXPECT_EQ(0.0 + j["2"]["iae"].get<double>() + j["3"]["iae"].get<double>(), p.iae);
  EXPECT_EQ(std::max(j["2"]["peak_torque"].get<double>(), j["3"]["peak_torque"].get<double>()),
            p.peak_torque);
}

// Same inputs, same output and the same file, byte for byte; another seed is another search.
TEST(TuneCommand, IsDeterministic) {
  const fs::path dir = freshDir("tune", "twice");
  const std::string args =
      "tune '" + kCase + "' --controller pid --limit 'overshoot_pct<=19' --evaluations 40 --out ";
  const Result a = spacearm(args + "'" + (dir / "a.toml").string() + "'");
  const Result b = spacearm(args + "'" + (dir / "b.toml").string() + "'");
  ASSERT_EQ(a.status, 0) << a.out;
  ASSERT_EQ(b.status, 0) << b.out;
  EXPECT_EQ(a.out.substr(0, a.out.find("->")), b.out.substr(0, b.out.find("->")));
  EXPECT_EQ(readFile(dir / "a.toml"), readFile(dir / "b.toml"));
  // The tuned line alone (the seed is printed too).
  const auto tuned = [](const Result& r) {
    const std::size_t at = r.out.find("tuned:");
    return r.out.substr(at, r.out.find('\n', at) - at);
  };
  const Result c = spacearm(args + "'" + (dir / "c.toml").string() + "' --seed 2");
  ASSERT_EQ(c.status, 0) << c.out;
  EXPECT_NE(tuned(a), tuned(c)) << a.out << c.out;
}

// --duration, --accuracy and --output-interval judge each point on a shorter, coarser run: the
// same search as on a file with that duration, accuracy and output interval, while the tuned
// file keeps the case's own.
TEST(TuneCommand, JudgesOnTheHorizonAndAccuracyAsked) {
  const fs::path dir = freshDir("tune", "horizon");
  std::string text = readFile(kCase);
  const auto replace = [&](const std::string& from, const std::string& to) {
    text.replace(text.find(from), from.size(), to);
  };
  replace("duration = 3.0", "duration = 1.5");
  replace("accuracy = 1e-9", "accuracy = 1e-7");
  replace("output_interval = 0.02", "output_interval = 0.1");
  const fs::path shorter = dir / "tune-pid-step.toml";  // the same name: the same labels
  std::ofstream(shorter) << text;
  const std::string args = " --controller pid --limit 'overshoot_pct<=19' --evaluations 20 --out ";
  const Result a =
      spacearm("tune '" + kCase + "' --duration 1.5 --accuracy 1e-7 --output-interval 0.1" + args +
               "'" + (dir / "a.toml").string() + "'");
  const Result b =
      spacearm("tune '" + shorter.string() + "'" + args + "'" + (dir / "b.toml").string() + "'");
  ASSERT_EQ(a.status, 0) << a.out;
  ASSERT_EQ(b.status, 0) << b.out;
  const auto from = [](const Result& r, const std::string& key) {
    const std::size_t at = r.out.find(key);
    return r.out.substr(at, r.out.find('\n', at) - at);
  };
  EXPECT_EQ(from(a, "tuned:"), from(b, "tuned:"));
  EXPECT_EQ(from(a, "centre:"), from(b, "centre:"));
  EXPECT_NE(a.out.find("judged on the first 1.5 s at accuracy 1e-07 (rk-merson), rows every 0.1 s"),
            std::string::npos)
      << a.out;
  // Judged on other rows, the search's points are not quite the same.
  const Result c = spacearm("tune '" + kCase + "' --duration 1.5 --accuracy 1e-7" + args + "'" +
                            (dir / "c.toml").string() + "'");
  ASSERT_EQ(c.status, 0) << c.out;
  EXPECT_NE(from(a, "centre:"), from(c, "centre:"));
  const std::string tuned = readFile(dir / "a.toml");
  EXPECT_NE(tuned.find("duration = 3.0"), std::string::npos) << tuned;
  EXPECT_NE(tuned.find("output_interval = 0.02"), std::string::npos) << tuned;
  EXPECT_NE(tuned.find("--duration 1.5 --accuracy 1e-07 --output-interval 0.1"), std::string::npos)
      << tuned;
}

// The default file: tuned-<case>-<controller>.toml in the working folder.
TEST(TuneCommand, WritesItsDefaultFileInTheWorkingFolder) {
  const fs::path dir = freshDir("tune", "default");
  const Result r = spacearm("tune '" + kCase + "' --controller pid --evaluations 4 -q", dir);
  ASSERT_EQ(r.status, 0) << r.out;
  EXPECT_TRUE(fs::exists(dir / "tuned-tune-pid-step-pid.toml"));
  EXPECT_EQ(std::distance(fs::directory_iterator(dir), fs::directory_iterator()), 1);
}

// `help` lists the command; `help tune` its options.
TEST(TuneCommand, IsInTheHelp) {
  const Result h = spacearm("help");
  EXPECT_TRUE(has(h, "\n  tune ")) << h.out;
  const Result ht = spacearm("help tune");
  EXPECT_EQ(ht.status, 0);
  for (const char* o :
       {"--controller", "--objective", "--limit", "--evaluations", "--seed", "--alpha-range",
        "--omega-range", "--scale-range", "--per-joint", "--out", "--max-wall", "--quiet"})
    EXPECT_TRUE(has(ht, o)) << o << "\n" << ht.out;
}

// Bad input: exit 2, a message naming the option (or the file), nothing written.
TEST(TuneCommand, RefusesBadInputNamingTheOption) {
  const fs::path dir = freshDir("tune", "bad");
  const std::string out = " --out '" + (dir / "t.toml").string() + "'";
  const std::vector<std::pair<std::string, std::string>> cases = {
      {"--controller open-loop",
       "--controller: 'open-loop' has nothing tune searches (tune takes fsmpid, smpid, pid, ctc "
       "or fsmpid-literal)"},
      {"--controller ctc --alpha-range 1,2",
       "--alpha-range: ctc has no such variable (it is smpid and pid's)"},
      {"--omega-range 1,2", "--omega-range: smpid has no such variable (it is ctc's)"},
      {"--controller ctc --omega-range 0,2", "--omega-range '0,2': out of range or MIN > MAX"},
      {"--controller fsmpid --scale-range 2,1", "--scale-range '2,1': out of range or MIN > MAX"},
      {"--controller nope", "--controller: 'nope'"},
      {"--objective nope", "--objective: 'nope' is not a metric"},
      {"--objective dV_rising_share",
       "--objective: 'dV_rising_share' is a metric tune does not take"},
      {"--limit 'peak_torque<4'", "--limit 'peak_torque<4': no <= or >="},
      {"--limit 'peak_torque<=four'", "--limit 'peak_torque<=four': 'four' is not a finite number"},
      {"--limit 'nope<=1'", "--limit 'nope<=1': 'nope' is not a metric"},
      {"--limit '<=1'", "--limit '<=1': no metric before the comparison"},
      {"--alpha-range 3", "--alpha-range '3': no comma"},
      {"--alpha-range 3,2", "--alpha-range '3,2': out of range or MIN > MAX"},
      {"--evaluations 1", "--evaluations"},
      {"--objective recovery_time_s", "--objective: recovery_time_s needs a disturbance"},
      {"--method euler",
       "--method: must be one of rk-merson, rk-feldberg, rk3, cpodes, verlet, dop853 "
       "(got 'euler')"},
      {"--polish-share 0.99", "--polish-share"},
      {"--duration 0", "--duration"},
      {"--output-interval 0", "--output-interval"},
      {"--output-interval 1e-6", "--output-interval 1e-06 s: more than a million rows"},
  };
  for (const auto& [args, message] : cases) {
    const Result r = spacearm("tune '" + kCase + "' " + args + out);
    EXPECT_EQ(r.status, 2) << args << "\n" << r.out;
    EXPECT_TRUE(has(r, message)) << args << "\n" << r.out;
    EXPECT_FALSE(fs::exists(dir / "t.toml")) << args;
  }
  const Result open_loop = spacearm("tune open-loop-step-free-floating" + out);
  EXPECT_EQ(open_loop.status, 2) << open_loop.out;
  EXPECT_TRUE(has(open_loop, "is open loop")) << open_loop.out;
  const Result missing = spacearm("tune '" + (dir / "none.toml").string() + "'" + out);
  EXPECT_EQ(missing.status, 2) << missing.out;
  EXPECT_TRUE(has(missing, "none.toml: no such file")) << missing.out;
  const Result no_folder =
      spacearm("tune '" + kCase + "' --out '" + (dir / "no/t.toml").string() + "'");
  EXPECT_EQ(no_folder.status, 2) << no_folder.out;
  EXPECT_TRUE(has(no_folder, "--out")) << no_folder.out;
  EXPECT_FALSE(fs::exists(dir / "t.toml"));
}

}  // namespace
}  // namespace spacearm::testing
