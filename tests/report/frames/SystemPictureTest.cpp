// A system's picture: its body frames where the masses put them, each label on the arm's own
// pixels' side of a column beside the view (none over it), its leader ending on the body, and
// the same bytes twice.
#include "report/frames/SystemPicture.h"

#include <gtest/gtest.h>

#include "graphics/raster/Png.h"
#include "graphics/raster/Text.h"
#include "model/ManipulatorParameters.h"
#include "report/frames/ArmFrames.h"
#include "scenario/ScenarioLoader.h"
#include "sim/Trace.h"

using namespace spacearm;
using graphics::raster::Rgba8;

namespace {

model::ManipulatorParameters namedTable4() {
  model::ManipulatorParameters p = model::table4();
  p.bodies[0].name = "bus";
  p.bodies[1].name = "upper_arm";
  p.bodies[2].name = "forearm";
  return p;
}

// Centres of mass at zero joint angles from C0, by hand from DemParameters.h's convention:
// C_1 at the origin, C_{k+1} = C_k + R_k + L_{k+1}, then less the mass-weighted mean.
std::vector<Eigen::Vector3d> handCentres(const model::ManipulatorParameters& p) {
  std::vector<Eigen::Vector3d> c(p.bodies.size(), Eigen::Vector3d::Zero());
  for (std::size_t k = 1; k < p.bodies.size(); ++k)
    c[k] = c[k - 1] + p.bodies[k - 1].R + p.bodies[k].L;
  Eigen::Vector3d com = Eigen::Vector3d::Zero();
  for (std::size_t k = 0; k < c.size(); ++k) com += p.bodies[k].mass * c[k];
  com /= p.totalMass();
  for (Eigen::Vector3d& x : c) x -= com;
  return c;
}

TEST(ArmFrames, BodyOriginsAreTheCentresOfMassAboutC0) {
  const model::ManipulatorParameters p = namedTable4();
  sim::Trace t({"t", "q2", "q3", "base_qw", "base_qx", "base_qy", "base_qz"});
  t.appendRow({0, 0, 0, 1, 0, 0, 0});
  report::ArmFrameOptions o;
  o.caption = false;
  const report::ArmFrames frames(p, t, o);
  const std::vector<Eigen::Vector3d> got = frames.bodyOrigins(0);
  const std::vector<Eigen::Vector3d> want = handCentres(p);
  ASSERT_EQ(got.size(), want.size());
  for (std::size_t k = 0; k < got.size(); ++k)
    EXPECT_LT((got[k] - want[k]).norm(), 1e-9) << "body " << k;
  EXPECT_THROW(frames.bodyOrigins(1), std::out_of_range);
}

bool nearWhite(Rgba8 c) {
  return c.r > 240 && c.g > 240 && c.b > 240;
}

TEST(SystemPicture, LabelsBesideTheViewAndLeadersOnTheBodies) {
  const model::ManipulatorParameters p = namedTable4();
  Eigen::VectorXd q(2);
  q << 0.4, -0.9;
  report::SystemPictureOptions o;
  o.width = 400;
  o.height = 250;
  const report::SystemPicture pic =
      report::drawSystemPicture(p, q, Eigen::Quaterniond::Identity(), o);
  ASSERT_EQ(pic.labels.size(), 3u);
  EXPECT_EQ(pic.labels[0].text, "base (bus)");
  EXPECT_EQ(pic.labels[1].text, "link 2 (upper_arm)");
  EXPECT_EQ(pic.labels[2].text, "link 3 (forearm)");
  EXPECT_EQ(pic.view_width, 400);
  EXPECT_EQ(pic.view_height, 250);
  EXPECT_EQ(pic.image.height(), 250);
  const int view_right = pic.view_x + pic.view_width;
  for (const report::PictureLabel& l : pic.labels) {
    // The text lies in a column beside the view, on the side of its body.
    if (l.on_left) {
      EXPECT_LE(l.x + l.width, pic.view_x) << l.text;
      EXPECT_LT(l.x + l.width, l.anchor.x()) << l.text;
    } else {
      EXPECT_GE(l.x, view_right) << l.text;
      EXPECT_GT(l.x, l.anchor.x()) << l.text;
    }
    EXPECT_GE(l.baseline - 12, 0) << l.text;
    EXPECT_LE(l.baseline + 4, pic.image.height()) << l.text;
    // The leader's dot sits on the body: the pixel under it is not the white page.
    const Rgba8 c = pic.image.at(static_cast<int>(std::round(l.anchor.x())),
                                 static_cast<int>(std::round(l.anchor.y())));
    EXPECT_FALSE(nearWhite(c)) << l.text;
  }
  // Labels of one column do not overlap (a line apart at least).
  for (std::size_t i = 0; i < pic.labels.size(); ++i) {
    for (std::size_t j = i + 1; j < pic.labels.size(); ++j) {
      if (pic.labels[i].on_left != pic.labels[j].on_left) continue;
      EXPECT_GE(std::abs(pic.labels[i].baseline - pic.labels[j].baseline), 14.0);
    }
  }
  // Text was drawn in the columns: dark pixels left of the view or right of it.
  int dark = 0;
  for (int y = 0; y < pic.image.height(); ++y)
    for (int x = 0; x < pic.image.width(); ++x)
      if ((x < pic.view_x || x >= view_right) && pic.image.at(x, y).r < 120) ++dark;
  EXPECT_GT(dark, 100);
  // Same input, same bytes.
  const report::SystemPicture again =
      report::drawSystemPicture(p, q, Eigen::Quaterniond::Identity(), o);
  EXPECT_EQ(graphics::raster::encodePng(pic.image), graphics::raster::encodePng(again.image));
}

TEST(SystemPicture, RefusesAPoseOfTheWrongSize) {
  EXPECT_THROW(report::drawSystemPicture(model::table4(), Eigen::VectorXd::Zero(3),
                                         Eigen::Quaterniond::Identity(), {}),
               std::invalid_argument);
}

// Whether segments ab and cd cross inside both.
bool cross(const Eigen::Vector2d& a, const Eigen::Vector2d& b, const Eigen::Vector2d& c,
           const Eigen::Vector2d& d) {
  const auto side = [](const Eigen::Vector2d& p, const Eigen::Vector2d& q,
                       const Eigen::Vector2d& r) {
    const double z = (q - p).x() * (r - p).y() - (q - p).y() * (r - p).x();
    return (z > 0) - (z < 0);
  };
  return side(a, b, c) * side(a, b, d) < 0 && side(c, d, a) * side(c, d, b) < 0;
}

// The trial arms from their starting poses: the leader lines of one column never cross (the
// UR5-like wrist's bodies sit close together, where the lines converge).
class LeaderLines : public ::testing::TestWithParam<const char*> {};

TEST_P(LeaderLines, OfAColumnDoNotCross) {
  const scenario::Scenario sc =
      scenario::loadScenarioFile(std::string(SPACEARM_SOURCE_DIR) + "/tests/arms/" + GetParam());
  report::SystemPictureOptions o;
  const Eigen::VectorXd q = sc.initial.q.size() > 0
                                ? sc.initial.q
                                : Eigen::VectorXd::Zero(sc.system.armLinkCount()).eval();
  const report::SystemPicture pic =
      report::drawSystemPicture(sc.system, q, Eigen::Quaterniond::Identity(), o);
  ASSERT_EQ(pic.labels.size(), sc.system.bodies.size());
  const graphics::raster::Font font(graphics::raster::Hinting::Slight);
  const graphics::raster::TextMetrics m = graphics::raster::measureText(font, "Hg", o.label_size);
  const auto end = [&](const report::PictureLabel& l) {
    return Eigen::Vector2d(
        l.on_left ? l.x + l.width + 0.3 * o.label_size : l.x - 0.3 * o.label_size,
        l.baseline - 0.5 * (m.ascent - m.descent));
  };
  int crossings = 0;
  for (std::size_t i = 0; i < pic.labels.size(); ++i)
    for (std::size_t j = i + 1; j < pic.labels.size(); ++j) {
      const report::PictureLabel &a = pic.labels[i], &b = pic.labels[j];
      if (a.on_left == b.on_left && cross(a.anchor, end(a), b.anchor, end(b))) {
        ++crossings;
        ADD_FAILURE() << a.text << " / " << b.text;
      }
    }
  EXPECT_EQ(crossings, 0);
}

INSTANTIATE_TEST_SUITE_P(TrialArms, LeaderLines,
                         ::testing::Values("ur5-step.toml", "ssrms-step.toml",
                                           "snake-12-step.toml"));

}  // namespace
