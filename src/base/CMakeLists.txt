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

# The build's identity (docs/run-cache.md, "The key"): a SHA-256 over everything built into the
# program that can change a run's results or a drawing, which the run cache keys its entries on.
# The embedded resources that only shape pages are named here, and only these are left out: a
# resource not listed (a new one) counts as affecting results. The pages are always written anew.
set(SPACEARM_PAGE_ONLY_RESOURCES "^templates/.*[.]mustache$" "^assets/style[.]css$"
    "^assets/js/[^/]*[.]js$" "^vendor/three/(three[.]min[.]js|copyright)$")
file(GLOB_RECURSE identity_candidates CONFIGURE_DEPENDS RELATIVE ${SPACEARM_SOURCE_DIR}
     ${SPACEARM_SOURCE_DIR}/src/* ${SPACEARM_SOURCE_DIR}/cmake/* ${SPACEARM_SOURCE_DIR}/assets/*)
list(APPEND identity_candidates CMakeLists.txt ${resource_files})
set(identity_files "")
foreach(entry ${identity_candidates})
  string(REGEX REPLACE "=.*$" "" name "${entry}")
  set(page_only FALSE)
  foreach(pattern ${SPACEARM_PAGE_ONLY_RESOURCES})
    if(name MATCHES "${pattern}")
      set(page_only TRUE)
    endif()
  endforeach()
  if(NOT page_only)
    if(entry MATCHES "^[^=]+=(.+)$")
      list(APPEND identity_files "${CMAKE_MATCH_1}")
    else()
      list(APPEND identity_files "${SPACEARM_SOURCE_DIR}/${entry}")
    endif()
  endif()
endforeach()
# The header-only libraries and the headers whose inline code is compiled into the program.
foreach(header nlohmann/json.hpp toml++/toml.h CLI/CLI.hpp kainjow/mustache.hpp)
  string(MAKE_C_IDENTIFIER "SPACEARM_IDENTITY_${header}" var)
  find_path(${var} ${header})
  if(${var})
    get_filename_component(sub "${header}" DIRECTORY)
    list(APPEND identity_header_dirs "${${var}}/${sub}")
  endif()
endforeach()
list(APPEND identity_header_dirs ${EIGEN3_INCLUDE_DIR} ${Simbody_INCLUDE_DIR})
foreach(dir ${identity_header_dirs})
  file(GLOB_RECURSE headers CONFIGURE_DEPENDS ${dir}/*)
  list(APPEND identity_files ${headers})
endforeach()
# The compiler: its driver and its compiler proper (a rebuilt compiler of the same version too).
execute_process(COMMAND ${CMAKE_CXX_COMPILER} -print-prog-name=cc1plus
                OUTPUT_VARIABLE cc1plus OUTPUT_STRIP_TRAILING_WHITESPACE)
foreach(tool ${CMAKE_CXX_COMPILER} ${cc1plus} ${CMAKE_LINKER})
  if(IS_ABSOLUTE "${tool}" AND EXISTS "${tool}")
    file(REAL_PATH "${tool}" tool)
    list(APPEND identity_files "${tool}")
  endif()
endforeach()
list(REMOVE_DUPLICATES identity_files)
list(SORT identity_files)
string(TOUPPER "${CMAKE_BUILD_TYPE}" build_type_upper)
set(identity_text "compiler ${CMAKE_CXX_COMPILER_ID} ${CMAKE_CXX_COMPILER_VERSION} ${CMAKE_CXX_COMPILER}
build type ${CMAKE_BUILD_TYPE}
flags ${CMAKE_CXX_FLAGS} | ${CMAKE_CXX_FLAGS_${build_type_upper}}
link flags ${CMAKE_EXE_LINKER_FLAGS} | ${CMAKE_EXE_LINKER_FLAGS_${build_type_upper}}
")
get_cmake_property(cache_variables CACHE_VARIABLES)
foreach(var ${cache_variables})
  if(var MATCHES "^SPACEARM_" AND NOT var MATCHES "^SPACEARM_(COMMIT|IDENTITY_)")
    string(APPEND identity_text "option ${var}=${${var}}\n")
  endif()
endforeach()
string(REPLACE ";" "\n" identity_list "${identity_files}")
set(identity_list_file ${CMAKE_CURRENT_BINARY_DIR}/generated/BuildIdentityFiles.txt)
set(identity_text_file ${CMAKE_CURRENT_BINARY_DIR}/generated/BuildIdentityText.txt)
# Rewritten only when they change, so that a configure run alone hashes nothing again.
file(WRITE ${identity_list_file}.tmp "${identity_list}\n")
file(WRITE ${identity_text_file}.tmp "${identity_text}")
file(COPY_FILE ${identity_list_file}.tmp ${identity_list_file} ONLY_IF_DIFFERENT)
file(COPY_FILE ${identity_text_file}.tmp ${identity_text_file} ONLY_IF_DIFFERENT)
# tests/base checks the list and the hashing.
set_property(GLOBAL PROPERTY SPACEARM_IDENTITY_LIST_FILE ${identity_list_file})
set_property(GLOBAL PROPERTY SPACEARM_IDENTITY_TEXT_FILE ${identity_text_file})
set(identity ${CMAKE_CURRENT_BINARY_DIR}/generated/BuildIdentity.cpp)
add_custom_command(
  OUTPUT ${identity}
  COMMAND ${CMAKE_COMMAND} -DLIST=${identity_list_file} -DTEXT=${identity_text_file}
          -DOUTPUT=${identity} -P ${SPACEARM_SOURCE_DIR}/cmake/BuildIdentity.cmake
  DEPENDS ${identity_files} ${identity_list_file} ${identity_text_file}
          ${SPACEARM_SOURCE_DIR}/cmake/BuildIdentity.cmake
  COMMENT "Hashing the build's identity")

add_library(spacearm_base CheckedWrite.cpp AtomicFile.cpp InputFile.cpp QuotedText.cpp Sha256.cpp Base64.cpp
            Provenance.cpp EmbeddedResources.cpp ${table}
            ${CMAKE_CURRENT_BINARY_DIR}/generated/BuildInfo.cpp ${identity} LoadedLibraries.cpp)
spacearm_layer(spacearm_base)
# The provenance asks the libraries the program is built with for their versions.
target_link_libraries(spacearm_base PUBLIC nlohmann_json::nlohmann_json
                      PRIVATE OpenSSL::Crypto ${CMAKE_DL_LIBS} SimTKcommon Eigen3::Eigen PkgConfig::Cairo
                              PkgConfig::WebP tomlplusplus::tomlplusplus spacearm_warnings)
if(NOT SPACEARM_FUZZ)  # the fuzz build has no pages (and no mustache)
  target_sources(spacearm_base PRIVATE PageTemplate.cpp)
  target_link_libraries(spacearm_base PRIVATE kainjow::mustache)
endif()
