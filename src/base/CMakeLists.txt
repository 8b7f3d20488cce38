# base/: what every layer may use and that knows nothing of space manipulators: reading an input
# file within bounds, writing a file whole (checked, atomic), quoting for the shell, the terminal
# and spreadsheets, SHA-256, joined lists, the program's provenance, the job graph, the embedded
# resources and the pages rendered from them.
find_package(OpenSSL REQUIRED COMPONENTS Crypto)

# templates/, assets/style.css and assets/fonts/ built into the program.
file(GLOB_RECURSE resource_files CONFIGURE_DEPENDS RELATIVE ${SPACEARM_SOURCE_DIR}
     ${SPACEARM_SOURCE_DIR}/templates/*.mustache ${SPACEARM_SOURCE_DIR}/assets/style.css
     ${SPACEARM_SOURCE_DIR}/assets/fonts/*.ttf)
list(SORT resource_files)
list(TRANSFORM resource_files PREPEND ${SPACEARM_SOURCE_DIR}/ OUTPUT_VARIABLE resource_paths)
string(REPLACE ";" "," resource_list "${resource_files}")
set(table ${CMAKE_CURRENT_BINARY_DIR}/EmbeddedResourceTable.cpp)
add_custom_command(
  OUTPUT ${table}
  COMMAND ${CMAKE_COMMAND} -DROOT=${SPACEARM_SOURCE_DIR} "-DFILES=${resource_list}"
          -DOUTPUT=${table} -P ${CMAKE_CURRENT_SOURCE_DIR}/EmbedResources.cmake
  DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/EmbedResources.cmake
  COMMENT "Embedding templates/ and assets/")
# .incbin reads the files when the table is compiled: it is rebuilt when one of them changes.
set_source_files_properties(${table} PROPERTIES OBJECT_DEPENDS "${resource_paths}")

# The version, commit and build type in a generated file of their own (rewritten only when they
# change): a new commit compiles it alone again.
configure_file(BuildInfo.cpp.in ${CMAKE_CURRENT_BINARY_DIR}/generated/BuildInfo.cpp @ONLY)

add_library(spacearm_base CheckedWrite.cpp AtomicFile.cpp InputFile.cpp QuotedText.cpp Sha256.cpp
            Provenance.cpp EmbeddedResources.cpp ${table}
            ${CMAKE_CURRENT_BINARY_DIR}/generated/BuildInfo.cpp)
spacearm_layer(spacearm_base)
# The provenance asks the libraries the program is built with for their versions.
target_link_libraries(spacearm_base PUBLIC nlohmann_json::nlohmann_json
                      PRIVATE OpenSSL::Crypto SimTKcommon Eigen3::Eigen PkgConfig::Cairo
                              PkgConfig::WebP tomlplusplus::tomlplusplus spacearm_warnings)
if(NOT SPACEARM_FUZZ)  # the fuzz build has no pages (and no mustache)
  target_sources(spacearm_base PRIVATE PageTemplate.cpp)
  target_link_libraries(spacearm_base PRIVATE kainjow::mustache)
endif()
