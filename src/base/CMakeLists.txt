# base/: what every layer may use and that knows nothing of space manipulators: reading an input
# file within bounds, writing a file whole (checked, atomic), quoting for the shell, the terminal
# and spreadsheets, SHA-256, joined lists, the program's provenance, the job graph, the embedded
# resources and the pages rendered from them.
find_package(OpenSSL REQUIRED COMPONENTS Crypto)

# templates/, assets/style.css, assets/fonts/ and assets/js/ built into the program.
file(GLOB_RECURSE resource_files CONFIGURE_DEPENDS RELATIVE ${SPACEARM_SOURCE_DIR}
     ${SPACEARM_SOURCE_DIR}/templates/*.mustache ${SPACEARM_SOURCE_DIR}/assets/style.css
     ${SPACEARM_SOURCE_DIR}/assets/fonts/*.ttf ${SPACEARM_SOURCE_DIR}/assets/js/*.js)
list(SORT resource_files)
list(TRANSFORM resource_files PREPEND ${SPACEARM_SOURCE_DIR}/ OUTPUT_VARIABLE resource_paths)
# three.js r111 from Debian's libjs-three (its non-module build and its licence), built in too:
# the report's replay (docs/replay.md) copies it into js/ and the program needs nothing of the
# machine it runs on.
set(SPACEARM_THREE_JS /usr/share/javascript/three/three.min.js CACHE FILEPATH
    "three.js r111 (three.min.js) of Debian's libjs-three")
set(SPACEARM_THREE_COPYRIGHT /usr/share/doc/libjs-three/copyright CACHE FILEPATH
    "The copyright and licence file of Debian's libjs-three")
set(SPACEARM_THREE_VERSION "r111")
if(NOT SPACEARM_FUZZ)
  foreach(f SPACEARM_THREE_JS SPACEARM_THREE_COPYRIGHT)
    if(NOT EXISTS "${${f}}")
      message(FATAL_ERROR "spacearm: ${${f}} is missing: install Debian's libjs-three "
                          "(apt-get install -y libjs-three; .ci/setup does it) or set ${f}")
    endif()
  endforeach()
  file(STRINGS "${SPACEARM_THREE_JS}" three_revision REGEX "REVISION=\"111\"" LIMIT_COUNT 1)
  if(NOT three_revision)
    message(FATAL_ERROR "spacearm: ${SPACEARM_THREE_JS} is not three.js r111 (libjs-three 111)")
  endif()
  # The package's version for the report's provenance (a three.min.js not from dpkg: its revision).
  execute_process(COMMAND dpkg-query -S "${SPACEARM_THREE_JS}" OUTPUT_VARIABLE three_owner
                  OUTPUT_STRIP_TRAILING_WHITESPACE ERROR_QUIET RESULT_VARIABLE three_owned)
  if(three_owned EQUAL 0 AND three_owner MATCHES "^libjs-three:")
    execute_process(COMMAND dpkg-query -W "-f=\${Version}" libjs-three
                    OUTPUT_VARIABLE three_deb OUTPUT_STRIP_TRAILING_WHITESPACE ERROR_QUIET)
    if(three_deb)
      set(SPACEARM_THREE_VERSION "r111 (Debian libjs-three ${three_deb})")
    endif()
  endif()
  list(APPEND resource_files "vendor/three/three.min.js=${SPACEARM_THREE_JS}"
       "vendor/three/copyright=${SPACEARM_THREE_COPYRIGHT}")
  list(APPEND resource_paths ${SPACEARM_THREE_JS} ${SPACEARM_THREE_COPYRIGHT})
endif()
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

add_library(spacearm_base CheckedWrite.cpp AtomicFile.cpp InputFile.cpp QuotedText.cpp Sha256.cpp Base64.cpp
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
