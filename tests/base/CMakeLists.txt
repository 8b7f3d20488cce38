spacearm_add_test(base_test
  SOURCES InputFileTest.cpp Base64Test.cpp QuotedTextTest.cpp Sha256Test.cpp AtomicFileTest.cpp JobGraphTest.cpp JoinedTextTest.cpp SignificantDigitsTest.cpp
  LIBS spacearm_base)
spacearm_add_test(base_loaded_libraries_test SOURCES LoadedLibrariesTest.cpp LIBS spacearm_base)

# The build's identity (cmake/BuildIdentity.cmake): what its list holds and leaves out, and that
# a byte changed in a listed file changes it.
get_property(identity_list GLOBAL PROPERTY SPACEARM_IDENTITY_LIST_FILE)
get_property(identity_text GLOBAL PROPERTY SPACEARM_IDENTITY_TEXT_FILE)
add_test(NAME BuildIdentity.ListAndHash
         COMMAND ${CMAKE_COMMAND} -DLIST=${identity_list} -DTEXT=${identity_text}
                 -DIDENTITY_CPP=${CMAKE_BINARY_DIR}/src/base/generated/BuildIdentity.cpp
                 -DSCRIPT=${SPACEARM_SOURCE_DIR}/cmake/BuildIdentity.cmake
                 -DSOURCE_DIR=${SPACEARM_SOURCE_DIR} -DWORK=${CMAKE_CURRENT_BINARY_DIR}/identity-test
                 -P ${CMAKE_CURRENT_SOURCE_DIR}/BuildIdentityTest.cmake)
spacearm_plain_tests_environment()
