# Tests of the OpenFX layer: the SDK headers, the batch host and the support library.
find_package(GTest 1.12 REQUIRED CONFIG)
include(GoogleTest)

# mien_ofx_test(name sources... [LIBRARIES libs...])
function(mien_ofx_test name)
  cmake_parse_arguments(ARG "" "" "LIBRARIES" ${ARGN})
  add_executable(${name} ${ARG_UNPARSED_ARGUMENTS})
  target_link_libraries(${name} PRIVATE mien_ofx_sdk mien_warnings GTest::gtest GTest::gtest_main
                        ${ARG_LIBRARIES})
  gtest_discover_tests(${name} DISCOVERY_TIMEOUT 60)
endfunction()

mien_ofx_test(ofx_sdk_strings_test ofx_sdk_strings_test.cpp)
mien_ofx_test(ofx_sdk_layout_test ofx_sdk_layout_test.cpp)
