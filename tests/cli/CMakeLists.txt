spacearm_add_test(cli_test SOURCES CliTest.cpp ReportCommandTest.cpp
  LIBS nlohmann_json::nlohmann_json PkgConfig::Cairo)
add_dependencies(cli_test spacearm)
