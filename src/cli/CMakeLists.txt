# cli/: the spacearm executable and its subcommands.
# The output folder's staging, on its own so that its tests can drive it directly.
add_library(spacearm_output OutputManifest.cpp OutputStaging.cpp StagingStamp.cpp)
target_include_directories(spacearm_output PUBLIC ${SPACEARM_SOURCE_DIR}/src)
target_link_libraries(spacearm_output PRIVATE spacearm_base spacearm_warnings)

add_executable(spacearm main.cpp CommonOptions.cpp DemCommand.cpp RunCommand.cpp ScenarioSource.cpp
  FuzzyCommand.cpp ReportCommand.cpp ShowCommand.cpp CompareCommand.cpp
  FigureCommand.cpp FrameCommand.cpp RunSource.cpp FileOutput.cpp ListCommand.cpp
  SweepCommand.cpp MergeCommand.cpp SweepOutput.cpp TuneCommand.cpp)
target_link_libraries(spacearm PRIVATE spacearm_output spacearm_base spacearm_scenario spacearm_sweep spacearm_fixed_gains spacearm_report spacearm_compare
                      CLI11::CLI11 nlohmann_json::nlohmann_json spacearm_warnings)
set_target_properties(spacearm PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR})
# The program needs nothing of the source tree at run time (scenarios, templates, style sheet and
# fonts are built in): `cmake --install` puts it in <prefix>/bin.
install(TARGETS spacearm RUNTIME DESTINATION bin)
