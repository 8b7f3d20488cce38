# Writes OUTPUT, a C++ source holding every assets/scenarios/*.toml as a string (cmake -P).
file(GLOB files "${SCENARIO_DIR}/*.toml")
list(SORT files)
set(body "")
foreach(f ${files})
  get_filename_component(stem "${f}" NAME_WE)
  file(READ "${f}" text)
  string(APPEND body "    {\"${stem}\", R\"spacearm_toml(${text})spacearm_toml\"},\n")
endforeach()
file(WRITE "${OUTPUT}.tmp" "// Generated from assets/scenarios/ by EmbedScenarios.cmake; do not edit.
#include \"scenario/EmbeddedScenarios.h\"

namespace spacearm::scenario {
extern const std::vector<EmbeddedScenario> kEmbeddedScenarios;
const std::vector<EmbeddedScenario> kEmbeddedScenarios = {
${body}};
}  // namespace spacearm::scenario
")
file(COPY_FILE "${OUTPUT}.tmp" "${OUTPUT}" ONLY_IF_DIFFERENT)
