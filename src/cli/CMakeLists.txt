# cli/: the spacearm executable: its subcommands, their options, and the output folder's staging
# (a library with main.cpp apart, so that the tests can drive the commands' parts directly).
add_library(spacearm_cli OutputManifest.cpp OutputStaging.cpp StagingStamp.cpp CommonOptions.cpp DemCommand.cpp
  GjmCommand.cpp RunCommand.cpp ScenarioSource.cpp FuzzyCommand.cpp ReportCommand.cpp ShowCommand.cpp
  CompareCommand.cpp FigureCommand.cpp FrameCommand.cpp RunSource.cpp FileOutput.cpp
  ListCommand.cpp SweepCommand.cpp MergeCommand.cpp SweepOutput.cpp TuneCommand.cpp RunVerdicts.cpp)
spacearm_layer(spacearm_cli)
target_link_libraries(spacearm_cli PUBLIC spacearm_report spacearm_compare CLI11::CLI11
                      nlohmann_json::nlohmann_json PRIVATE spacearm_warnings)

add_executable(spacearm main.cpp)
target_link_libraries(spacearm PRIVATE spacearm_cli spacearm_warnings)
set_target_properties(spacearm PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR})
# The program needs nothing of the source tree at run time (scenarios, templates, style sheet and
# fonts are built in): `cmake --install` puts it in <prefix>/bin.
install(TARGETS spacearm RUNTIME DESTINATION bin)
