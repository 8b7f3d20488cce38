# report/: the report's assembly. It reads finished runs as data and writes figures (figures/),
# frames (frames/), sections (sections/) and pages (pages/); audit/ turns the runs into the
# claims audit's input and holds the readings of the paper; here the order of the work.
add_library(spacearm_report
  figures/RunFigureTable.cpp
  figures/RunFigureColumns.cpp
  figures/RunFigureCaptions.cpp
  figures/FigureParts.cpp
  figures/JointFigures.cpp
  figures/ScalarFigures.cpp figures/WrenchFigure.cpp
  figures/PathFigures.cpp
  figures/TaskFigures.cpp
  figures/ComparisonFigures.cpp
  figures/FigureFiles.cpp
  figures/RunFigureChoice.cpp
  figures/RunFigureRegistry.cpp
  figures/Attitude.cpp
  figures/ModelFigures.cpp
  figures/FuzzyFigures.cpp
  frames/ArmFrames.cpp
  frames/ArmScene.cpp
  frames/ArmTask.cpp
  frames/SystemPicture.cpp
  frames/ArmDrawing.cpp
  frames/BaseBox.cpp
  frames/ArmFrame.cpp
  frames/ArmFilmstrip.cpp
  frames/ArmAnimation.cpp
  frames/ArmReplay.cpp
  RunPlotData.cpp
  ReportScripts.cpp
  frames/ArmFrameFiles.cpp
  frames/FilmstripInstants.cpp
  frames/FrameView.cpp
  frames/CaseFrames.cpp
  cache/RunRecord.cpp
  cache/RunCache.cpp
  cache/DrawnFiles.cpp
  cache/PartFigures.cpp
  pages/Pages.cpp
  pages/FigureContext.cpp
  pages/SweepPage.cpp
  pages/PageViews.cpp
  pages/FigureView.cpp
  pages/SectionViews.cpp
  sections/ModelSection.cpp
  sections/SectionParts.cpp
  sections/ScenarioSection.cpp
  sections/RobustnessSection.cpp
  sections/ComparisonSection.cpp
  sections/StudySystems.cpp
  sections/StudySystemPicture.cpp
  audit/AuditedRuns.cpp
  audit/Readings.cpp
  MetricsJson.cpp
  TraceColumns.cpp
  CaseFolder.cpp
  ReportWriter.cpp
  ReportRun.cpp
  StageClock.cpp)
spacearm_layer(spacearm_report)
target_link_libraries(spacearm_report
  PUBLIC spacearm_graphics spacearm_study spacearm_base nlohmann_json::nlohmann_json
  PRIVATE PkgConfig::Cairo PkgConfig::WebP tomlplusplus::tomlplusplus spacearm_warnings)
