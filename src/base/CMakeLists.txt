# base/: what every layer may use and that knows nothing of space manipulators: reading an input
# file within bounds, quoting for the shell, the terminal and spreadsheets, SHA-256, joined lists.
find_package(OpenSSL REQUIRED COMPONENTS Crypto)
add_library(spacearm_base CheckedWrite.cpp InputFile.cpp QuotedText.cpp Sha256.cpp)
target_include_directories(spacearm_base PUBLIC ${SPACEARM_SOURCE_DIR}/src)
target_link_libraries(spacearm_base PRIVATE OpenSSL::Crypto spacearm_warnings)
