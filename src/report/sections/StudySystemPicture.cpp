// A study's system pictured at the initial pose of its first case, as a figure of its section.
#include <stdexcept>

#include "base/AtomicFile.h"
#include "base/JoinedText.h"
#include "graphics/raster/Png.h"
#include "report/figures/FigureSlots.h"
#include "report/frames/SystemPicture.h"
#include "report/pages/Pages.h"
#include "report/sections/StudySystems.h"

namespace spacearm::report {

StudyPicture studySystemPicture(const SystemEvidence& s, const std::vector<ReportCase>& cases,
                                const std::filesystem::path& dir,
                                graphics::render::RendererCache& renderers, bool with_view) {
  const ReportCase* first = nullptr;
  for (const ReportCase& c : cases)
    if (c.scenario.name == s.cases.front()) first = &c;
  if (!first) throw std::logic_error("studySystemPicture: no case " + s.cases.front());
  const scenario::Scenario& sc = first->scenario;
  const int n = s.system.armLinkCount();
  const Eigen::VectorXd q =
      sc.initial.q.size() == n ? sc.initial.q : Eigen::VectorXd(Eigen::VectorXd::Zero(n));
  SystemPictureOptions o;
  // The view and its two label columns within a full slot, 1:1.
  o.width = static_cast<int>(kFullSlot) * 5 / 8;
  o.height = o.width * 5 / 8;
  o.view = {sc.report.view, sc.report.view_azimuth_deg, sc.report.view_elevation_deg};
  o.with_view = with_view;
  SystemPicture picture = drawSystemPicture(s.system, q, sc.initial.base_attitude, o, &renderers);
  const std::string name = "systems/" + s.cases.front() + "-picture.png";
  std::filesystem::create_directories(dir / "systems");
  base::writeFileAtomic(dir / name, graphics::raster::encodePng(picture.image));
  StudyPicture out;
  if (with_view) {
    picture.view["still_view_x"] = picture.view_x;
    out.view = scriptText(picture.view);
  }
  FigureView& f = out.still;
  f.src = name;
  f.alt = "The system of " + s.cases.front() + " at its initial pose, its bodies labelled: " +
          base::joined(picture.labels, ", ", [](const PictureLabel& l) { return l.text; });
  f.caption = "At the initial pose of " + s.cases.front() + " (" + sc.report.view +
              " view): each body's name, with a line to its centre of mass.";
  f.width = picture.image.width();
  f.height = picture.image.height();
  return out;
}

}  // namespace spacearm::report
