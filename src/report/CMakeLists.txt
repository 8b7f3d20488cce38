# report/: the figures (plot/), the frames (render/) and the pages; raster/ what the first two
# share, files/ the safe writing of every file.
add_subdirectory(resources)
add_subdirectory(files)
add_subdirectory(raster)
add_subdirectory(plot)
add_subdirectory(render)
add_subdirectory(compare)

# The report proper: it reads finished runs as data and writes figures, frames, pages, summary.
# figures/ the per-run, model and fuzzy figures; frames/ the arm frames; pages/ the HTML pages;
# audit/ the claims, readings, provenance and hashes; here the order of the work.
add_library(spacearm_report
  figures/RunFigures.cpp
  figures/RunFigureChoice.cpp
  figures/RunFigureRegistry.cpp
  figures/Attitude.cpp
  figures/ModelFigures.cpp
  figures/FuzzyFigures.cpp
  frames/ArmFrames.cpp
  frames/FilmstripInstants.cpp
  frames/FrameView.cpp
  frames/CaseFrames.cpp
  pages/Pages.cpp
  sweep/SweepStatistics.cpp
  sweep/SweepPage.cpp
  sweep/SweepMeta.cpp
  robustness/RobustnessStudy.cpp
  robustness/GainComparison.cpp
  robustness/RobustnessSection.cpp
  audit/AuditedRuns.cpp
  pages/FigureContext.cpp
  audit/Claims.cpp
  audit/Readings.cpp
  audit/Sha256.cpp
  audit/Provenance.cpp
  MetricsJson.cpp
  ReportBuilder.cpp
  ModelSection.cpp
  SectionParts.cpp
  ScenarioSection.cpp
  ReportRun.cpp
  StageClock.cpp)
target_include_directories(spacearm_report PUBLIC ${SPACEARM_SOURCE_DIR}/src)
target_link_libraries(spacearm_report
  PUBLIC spacearm_plot spacearm_render spacearm_scenario spacearm_sweep spacearm_fixed_gains
         nlohmann_json::nlohmann_json
  PRIVATE spacearm_base spacearm_files spacearm_resources PkgConfig::Cairo PkgConfig::WebP
          tomlplusplus::tomlplusplus kainjow::mustache spacearm_warnings)
# The version, commit and build type in a generated file of their own (rewritten only when they
# change): a new commit compiles it alone again.
configure_file(audit/BuildInfo.cpp.in ${CMAKE_CURRENT_BINARY_DIR}/generated/BuildInfo.cpp @ONLY)
target_sources(spacearm_report PRIVATE ${CMAKE_CURRENT_BINARY_DIR}/generated/BuildInfo.cpp)
