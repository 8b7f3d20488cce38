# Writes OUTPUT, a C++ source holding every assets/scenarios/*.toml and assets/robots/*.urdf as
# strings (cmake -P).
function(embed_texts dir pattern out_var)
  file(GLOB files "${dir}/${pattern}")
  list(SORT files)
  set(body "")
  foreach(f ${files})
    get_filename_component(stem "${f}" NAME_WE)
    file(READ "${f}" text)
    string(APPEND body "    {\"${stem}\", R\"spacearm_text(${text})spacearm_text\"},\n")
  endforeach()
  set(${out_var} "${body}" PARENT_SCOPE)
endfunction()
embed_texts("${SCENARIO_DIR}" "*.toml" body)
embed_texts("${ROBOT_DIR}" "*.urdf" robots)
file(WRITE "${OUTPUT}.tmp" "// Generated from assets/scenarios/ and assets/robots/ by EmbedScenarios.cmake; do not edit.
#include \"scenario/EmbeddedScenarios.h\"

namespace spacearm::scenario {
extern const std::vector<EmbeddedScenario> kEmbeddedScenarios;
const std::vector<EmbeddedScenario> kEmbeddedScenarios = {
${body}};
extern const std::vector<EmbeddedRobot> kEmbeddedRobots;
const std::vector<EmbeddedRobot> kEmbeddedRobots = {
${robots}};
}  // namespace spacearm::scenario
")
file(COPY_FILE "${OUTPUT}.tmp" "${OUTPUT}" ONLY_IF_DIFFERENT)
