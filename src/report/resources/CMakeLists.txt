# resources/: templates/, assets/style.css and assets/fonts/ built into the program.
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
add_library(spacearm_resources EmbeddedResources.cpp ${table})
target_include_directories(spacearm_resources PUBLIC ${SPACEARM_SOURCE_DIR}/src)
target_link_libraries(spacearm_resources PRIVATE spacearm_warnings)
