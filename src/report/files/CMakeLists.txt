# files/: writing report files safely (a temporary beside the target, then a rename).
add_library(spacearm_files AtomicFile.cpp)
target_include_directories(spacearm_files PUBLIC ${SPACEARM_SOURCE_DIR}/src)
target_link_libraries(spacearm_files PRIVATE spacearm_base spacearm_warnings)
