// A study's front matter: the report's title from the cases, and each system the cases simulate
// as the study's index opens with it (where it was read from, its mass properties, its checks).
#pragma once

#include <filesystem>
#include <optional>
#include <string>
#include <vector>

#include "model/ManipulatorParameters.h"
#include "report/ReportInput.h"
#include "report/pages/SectionViews.h"

namespace spacearm::graphics::render {
class RendererCache;
}

namespace spacearm::report {

// The `name` of a URDF's <robot> element; empty when there is none.
std::string urdfRobotName(const std::string& urdf_text);

// A study report's title: the first case's [report] title, else each system's robot name (when
// read from a URDF) with the cases that simulate it ("ur5_on_bus: ur5-step, ur5-disturbance"),
// the systems separated by "; ".
std::string studyTitle(const std::vector<ReportCase>& cases);

// The system's total mass, centre of mass (from the base's centre of mass, in the base frame)
// and inertia about that centre, all at zero joint angles (every body frame parallel to the
// base's, DemParameters.h's convention).
TableView massPropertiesTable(const model::ManipulatorParameters& p);

// The system of a study's index: `checked` (sections/ModelSection.h's systemSection, its checks
// and figures) named by where the system was read from, with its mass properties. Without
// `checked` (a report without the model section): its tables, and why its checks are missing.
SystemSectionView studySystemSection(const SystemEvidence& s, const std::vector<ReportCase>& cases,
                                     const SystemSectionView* checked);

// A study system's picture, and the data of its interactive 3-D view.
struct StudyPicture {
  FigureView still;
  std::optional<std::string> view;  // none: no view
};

// The system at the initial pose of its first case (frames/SystemPicture.h), written as
// <dir>/systems/<first case>-picture.png and shown 1:1; with_view: also its view's data, the
// picture's one-instant replay (SystemPicture::view) with where its view lies in the still
// (`still_view_x`, px from the left), as scriptText (docs/replay.md).
StudyPicture studySystemPicture(const SystemEvidence& s, const std::vector<ReportCase>& cases,
                                const std::filesystem::path& dir,
                                graphics::render::RendererCache& renderers, bool with_view);

}  // namespace spacearm::report
