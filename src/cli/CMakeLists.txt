# cli/: the spacearm executable and its subcommands.
add_executable(spacearm main.cpp DemCommand.cpp RunCommand.cpp ScenarioSource.cpp OutputStaging.cpp
  FuzzyCommand.cpp ReportCommand.cpp)
target_link_libraries(spacearm PRIVATE spacearm_scenario spacearm_report CLI11::CLI11 nlohmann_json::nlohmann_json
                      spacearm_warnings)
set_target_properties(spacearm PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR})
