// A drawn part's files and a case's tuning through the cache's bytes and back, and the payloads
// that are not theirs.
#include <gtest/gtest.h>

#include <cstring>
#include <limits>

#include "report/cache/DrawnFiles.h"
#include "report/cache/RunRecord.h"

namespace spacearm::report {
namespace {

bool sameBits(double a, double b) {
  return std::memcmp(&a, &b, sizeof a) == 0;
}

TEST(DrawnFiles, RoundTripKeepsEveryByteAndName) {
  std::string binary(300, '\0');
  for (std::size_t i = 0; i < binary.size(); ++i) binary[i] = static_cast<char>(i * 7);
  const std::vector<DrawnFile> files = {
      {"fsmpid-frame.png", binary}, {"empty.svg", ""}, {"x.pdf", "file 3 y\nabc"}};
  const std::string payload = encodeDrawnFiles(files);
  // The layout by hand: the count, then each file's header line and bytes.
  EXPECT_EQ(payload.substr(0, 34), "files 3\nfile 300 fsmpid-frame.png\n");
  const auto back = decodeDrawnFiles(payload);
  ASSERT_TRUE(back);
  ASSERT_EQ(back->size(), 3u);
  for (std::size_t k = 0; k < files.size(); ++k) {
    EXPECT_EQ((*back)[k].name, files[k].name);
    EXPECT_EQ((*back)[k].bytes, files[k].bytes);
  }
  EXPECT_TRUE(decodeDrawnFiles(encodeDrawnFiles({})) && decodeDrawnFiles("files 0\n")->empty());
}

TEST(DrawnFiles, PayloadsNotOfDrawnFilesAreRefused) {
  const std::string good = encodeDrawnFiles({{"a.png", "1234"}});
  EXPECT_TRUE(decodeDrawnFiles(good));
  EXPECT_FALSE(decodeDrawnFiles(good + "x"));                       // bytes past the last file
  EXPECT_FALSE(decodeDrawnFiles(good.substr(0, good.size() - 1)));  // a file cut short
  EXPECT_FALSE(decodeDrawnFiles("files 2\nfile 1 a\nb"));           // a file missing
  EXPECT_FALSE(decodeDrawnFiles("files 1\nfile 1 ../a\nb"));        // not a plain file name
  EXPECT_FALSE(decodeDrawnFiles("files 1\nfile 1 ..\nb"));
  EXPECT_FALSE(decodeDrawnFiles("files 1\nfile 1 a b\nb"));  // a space in the name
  EXPECT_FALSE(decodeDrawnFiles("files 1\nfile -1 a\nb"));
  EXPECT_FALSE(decodeDrawnFiles("files 99999999999999999999\n"));
  EXPECT_FALSE(decodeDrawnFiles("spacearm run cache 1\n"));
}

study::CaseTuning aTuning() {
  study::CaseTuning t;
  t.case_name = "paper-step";
  t.judged_duration = 10.000000000000002;
  tune::TuneResult s;
  s.feasible = true;
  s.x = {0.1, std::numeric_limits<double>::denorm_min(), -0.0, 3e300};
  s.best = {true, 0.5691234567890123, {-1e-9, 0.0}};
  s.evaluations = 16;
  s.global_evaluations = 8;
  s.polish_evaluations = 8;
  s.failed_evaluations = 1;
  s.global_algorithm = "GN_ISRES";
  s.polish_algorithm = "LN_COBYLA";
  t.search = s;
  t.centre = {1.0 / 3, 2.0 / 3};
  sim::RunMetrics m;
  m.joints.resize(2);
  m.joints[1].iae = 0.25;
  m.effort = 12.5;
  m.recovery_time_s = 1.75;
  t.tuned_metrics = m;
  return t;
}

TEST(TuningRecord, RoundTripKeepsEveryFieldByItsBits) {
  const study::CaseTuning t = aTuning();
  study::CaseTuning back;
  ASSERT_TRUE(decodeTuning(encodeTuning(t), back));
  EXPECT_EQ(back.case_name, t.case_name);
  EXPECT_TRUE(sameBits(back.judged_duration, t.judged_duration));
  ASSERT_TRUE(back.search);
  EXPECT_EQ(back.search->feasible, true);
  ASSERT_EQ(back.search->x.size(), t.search->x.size());
  for (std::size_t k = 0; k < t.search->x.size(); ++k)
    EXPECT_TRUE(sameBits(back.search->x[k], t.search->x[k])) << k;
  EXPECT_TRUE(back.search->best.ok);
  EXPECT_TRUE(sameBits(back.search->best.objective, t.search->best.objective));
  ASSERT_EQ(back.search->best.constraints.size(), 2u);
  EXPECT_TRUE(sameBits(back.search->best.constraints[0], -1e-9));
  EXPECT_EQ(back.search->evaluations, 16);
  EXPECT_EQ(back.search->global_evaluations, 8);
  EXPECT_EQ(back.search->polish_evaluations, 8);
  EXPECT_EQ(back.search->failed_evaluations, 1);
  EXPECT_EQ(back.search->global_algorithm, "GN_ISRES");
  EXPECT_EQ(back.search->polish_algorithm, "LN_COBYLA");
  ASSERT_EQ(back.centre.size(), 2u);
  EXPECT_TRUE(sameBits(back.centre[0], 1.0 / 3) && sameBits(back.centre[1], 2.0 / 3));
  ASSERT_TRUE(back.tuned_metrics);
  ASSERT_EQ(back.tuned_metrics->joints.size(), 2u);
  EXPECT_EQ(back.tuned_metrics->joints[1].iae, 0.25);
  EXPECT_EQ(back.tuned_metrics->effort, 12.5);
  EXPECT_EQ(back.tuned_metrics->recovery_time_s, 1.75);
  EXPECT_EQ(back.failure, "");
}

TEST(TuningRecord, NoSearchAndBadBytes) {
  study::CaseTuning t;
  t.case_name = "c";
  t.failure = "fsmpid's run of the case failed";
  study::CaseTuning back;
  ASSERT_TRUE(decodeTuning(encodeTuning(t), back));
  EXPECT_FALSE(back.search);
  EXPECT_FALSE(back.tuned_metrics);
  EXPECT_EQ(back.failure, t.failure);
  const std::string bytes = encodeTuning(aTuning());
  study::CaseTuning untouched;
  untouched.case_name = "kept";
  EXPECT_FALSE(decodeTuning(bytes.substr(0, bytes.size() - 1), untouched));
  EXPECT_FALSE(decodeTuning(bytes + "x", untouched));
  EXPECT_EQ(untouched.case_name, "kept");  // a refused record changes nothing
}

}  // namespace
}  // namespace spacearm::report
