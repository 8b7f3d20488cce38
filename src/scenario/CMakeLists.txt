# scenario/: the TOML scenario files, their located errors, and the embedded cases.
file(GLOB scenario_files CONFIGURE_DEPENDS ${SPACEARM_SOURCE_DIR}/assets/scenarios/*.toml
     ${SPACEARM_SOURCE_DIR}/assets/robots/*.urdf)
set(embedded ${CMAKE_CURRENT_BINARY_DIR}/EmbeddedScenarioText.cpp)
add_custom_command(
  OUTPUT ${embedded}
  COMMAND ${CMAKE_COMMAND} -DSCENARIO_DIR=${SPACEARM_SOURCE_DIR}/assets/scenarios
          -DROBOT_DIR=${SPACEARM_SOURCE_DIR}/assets/robots
          -DOUTPUT=${embedded} -P ${CMAKE_CURRENT_SOURCE_DIR}/EmbedScenarios.cmake
  DEPENDS ${scenario_files} ${CMAKE_CURRENT_SOURCE_DIR}/EmbedScenarios.cmake
  COMMENT "Embedding assets/scenarios/*.toml and assets/robots/*.urdf")

add_library(spacearm_scenario CaseName.cpp ScenarioLoader.cpp LocatedToml.cpp SystemReaders.cpp
            ControlReaders.cpp DisturbanceReaders.cpp GainScale.cpp JointValues.cpp LimitReaders.cpp JointInputReaders.cpp SettingsReaders.cpp TaskReaders.cpp ScenarioWriter.cpp
            UrdfArm.cpp UrdfTree.cpp UrdfVisuals.cpp UrdfXml.cpp EmbeddedScenarios.cpp ScenarioRun.cpp VerificationCases.cpp
            ${embedded})
spacearm_layer(spacearm_scenario)
# urdfdom_model brings its TinyXML (urdf_parser.h includes it) and console_bridge. libxml2 checks
# a URDF is well-formed XML before TinyXML reads it (TinyXML is lenient); spacearm_base reads it.
find_package(LibXml2 REQUIRED)
target_link_libraries(spacearm_scenario PUBLIC spacearm_sim tomlplusplus::tomlplusplus
                      PRIVATE urdfdom::urdfdom_model LibXml2::LibXml2 spacearm_base
                              spacearm_warnings)
