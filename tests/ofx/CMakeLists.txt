# Tests of the OpenFX layer: the SDK headers, the batch host and the support library.
find_package(GTest 1.12 REQUIRED CONFIG)
include(GoogleTest)
include_directories(${PROJECT_SOURCE_DIR}/tests/support)  # test_support.hpp

# mien_ofx_test(name sources... [LIBRARIES libs...] [CONCURRENT])
# CONCURRENT: the suite runs code on several threads; it gets the label `concurrency`, the
# set the ThreadSanitizer build runs (scripts/test.sh).
function(mien_ofx_test name)
  cmake_parse_arguments(ARG "CONCURRENT" "" "LIBRARIES" ${ARGN})
  add_executable(${name} ${ARG_UNPARSED_ARGUMENTS})
  target_link_libraries(${name} PRIVATE mien_ofx_sdk mien_warnings GTest::gtest GTest::gtest_main
                        ${ARG_LIBRARIES})
  if(ARG_CONCURRENT)
    gtest_discover_tests(${name} DISCOVERY_TIMEOUT 60 PROPERTIES LABELS concurrency)
  else()
    gtest_discover_tests(${name} DISCOVERY_TIMEOUT 60)
  endif()
endfunction()

mien_ofx_test(ofx_sdk_strings_test ofx_sdk_strings_test.cpp)
mien_ofx_test(ofx_sdk_layout_test ofx_sdk_layout_test.cpp)

# The C-API test plug-ins (no plugins/support code), as a bundle of their own.
mien_add_ofx_bundle(MienTestEffects IDENTIFIER org.mien.test SOURCES c_api_test_plugins.cpp)
# The tests compare the plug-ins' float arithmetic with their own bit for bit: neither side
# may fuse a multiply and an add the other does not (GCC contracts by default in C++).
set_source_files_properties(c_api_test_plugins.cpp mien_render_test.cpp PROPERTIES
                            COMPILE_OPTIONS -ffp-contract=off)

# Tests that run the host as a separate process on fixture frames written in code.
set(MIEN_RENDER_TEST_DEFINES
    MIEN_RENDER_PATH="$<TARGET_FILE:mien-render>" MIEN_OFX_PLUGIN_DIR="${MIEN_OFX_PLUGIN_DIR}")
add_library(mien_render_fixture STATIC render_fixture.cpp ${PROJECT_SOURCE_DIR}/tests/support/test_support.cpp)
target_compile_definitions(mien_render_fixture PUBLIC ${MIEN_RENDER_TEST_DEFINES})
target_link_libraries(mien_render_fixture PUBLIC mien_core GTest::gtest nlohmann_json::nlohmann_json
                      PRIVATE mien_warnings)
mien_ofx_test(mien_render_test mien_render_test.cpp LIBRARIES mien_render_fixture CONCURRENT)
# The test runs these: build them first.
add_dependencies(mien_render_test mien-render MienTestEffects MienTestGain)

# Test plug-ins that declare what openfx-misc's do (an optional Alpha-only Mask clip, a
# temporal offset as an identity, a moved region of definition, RGB and Alpha clips), and
# the host rendering them exactly, with its read nodes' before/after rules.
mien_add_ofx_bundle(MienTestHostMapping IDENTIFIER org.mien.test.mapping SOURCES host_mapping_test_plugins.cpp)
set_source_files_properties(host_mapping_test_plugins.cpp host_mapping_test.cpp PROPERTIES
                            COMPILE_OPTIONS -ffp-contract=off)
mien_ofx_test(host_mapping_test host_mapping_test.cpp LIBRARIES mien_render_fixture)
add_dependencies(host_mapping_test mien-render MienTestHostMapping)

# The support layer's test plug-in.
mien_add_ofx_bundle(MienTestGain IDENTIFIER org.mien.test.gain SOURCES support_gain_plugin.cpp
                    LIBRARIES mien_ofx_plugin)

# Every bundle mien_add_ofx_bundle() made (plugins/ and these) exports only the OFX entry
# points (nm -D).
get_property(mien_ofx_bundles GLOBAL PROPERTY MIEN_OFX_BUNDLES)
add_test(NAME ofx_bundle_exports_test
         COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/bundle_exports_test.sh ${MIEN_OFX_PLUGIN_DIR}
                 ${mien_ofx_bundles})

mien_ofx_test(support_gain_test support_gain_test.cpp LIBRARIES mien_render_fixture CONCURRENT)
add_dependencies(support_gain_test mien-render MienTestEffects MienTestGain)

mien_ofx_test(sidecar_cache_test sidecar_cache_test.cpp ${PROJECT_SOURCE_DIR}/tests/support/test_support.cpp
              LIBRARIES mien_ofx_support mien_core CONCURRENT)

# The support layer in a host that offers NULL suites (its property sets are the host's).
mien_ofx_test(partial_host_test partial_host_test.cpp ${PROJECT_SOURCE_DIR}/tools/mien-render/property_set.cpp
              LIBRARIES ${CMAKE_DL_LIBS})
target_include_directories(partial_host_test PRIVATE ${PROJECT_SOURCE_DIR}/tools/mien-render)
target_compile_definitions(partial_host_test PRIVATE MIEN_OFX_PLUGIN_DIR="${MIEN_OFX_PLUGIN_DIR}")
add_dependencies(partial_host_test MienTestGain)

mien_ofx_test(support_params_test support_params_test.cpp LIBRARIES mien_ofx_support mien_core)
mien_ofx_test(output_param_test output_param_test.cpp LIBRARIES mien_ofx_support mien_core)

# The nodes through mien-render on non-square pixels: Track Landmarks equals mien track on the
# same frames (the aspect and the host's rate stated, the plate passed through), the demo graph
# equals mien edit.
add_test(NAME anamorphic_nodes_test
         COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/anamorphic_nodes_test.sh $<TARGET_FILE:mien>
                 $<TARGET_FILE:mien-render> ${MIEN_OFX_PLUGIN_DIR})
set_tests_properties(anamorphic_nodes_test PROPERTIES ENVIRONMENT "MIEN_CACHE_DEFAULT=${MIEN_DATA_DIR}"
                     LABELS long)

# The Expression Flow and Boundary Blend nodes through mien-render equal mien flow and mien
# blend on franck frames 1-12; proxy 0.5; a missing sidecar names the node and the file.
add_test(NAME pixel_nodes_test
         COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/pixel_nodes_test.sh $<TARGET_FILE:mien>
                 $<TARGET_FILE:mien-render> ${MIEN_OFX_PLUGIN_DIR})
set_tests_properties(pixel_nodes_test PROPERTIES ENVIRONMENT "MIEN_CACHE_DEFAULT=${MIEN_DATA_DIR}"
                     LABELS "concurrency;long")

# Everything the tests labelled `concurrency` run (they render on several threads: mien flow
# and blend --threads, mien-render --threads, the multithread suite, the sidecar cache), so
# that the ThreadSanitizer build of scripts/test.sh builds these and nothing else.
add_custom_target(concurrency_tests)
add_dependencies(concurrency_tests mien mien-render Mien MienTestEffects MienTestGain mien_render_test support_gain_test sidecar_cache_test)

# The five nodes as the demo graph against `mien edit`, threads, the Retime DTW map, overlays
# at render scale 0.5, stale and foreign sidecars, the listing.
add_test(NAME edit_graph_test
         COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/edit_graph_test.sh $<TARGET_FILE:mien>
                 $<TARGET_FILE:mien-render> ${MIEN_OFX_PLUGIN_DIR})
set_tests_properties(edit_graph_test PROPERTIES ENVIRONMENT "MIEN_CACHE_DEFAULT=${MIEN_DATA_DIR}"
                     LABELS long)

# The overlay nodes as other hosts drive them: regions in pixels at render scale, a clip numbered
# from 0 (the frame offset), a larger frame than the sidecars', no temporal access (issue 26).
add_test(NAME host_profiles_test
         COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/host_profiles_test.sh $<TARGET_FILE:mien>
                 $<TARGET_FILE:mien-render> ${MIEN_OFX_PLUGIN_DIR})
set_tests_properties(host_profiles_test PROPERTIES ENVIRONMENT "MIEN_CACHE_DEFAULT=${MIEN_DATA_DIR}"
                     LABELS long)

# The host's bad-input catalogue (issue 27): bad graphs, frames, flags and plug-in binaries,
# each refused or bounded with a clear message and no file changed. Needs no data.
add_test(NAME host_catalogue
         COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/host_catalogue.sh $<TARGET_FILE:mien-render>
                 ${MIEN_OFX_PLUGIN_DIR})

# The nodes' and the tracker's cases of that catalogue, on franck frames (data).
add_test(NAME node_catalogue
         COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/node_catalogue.sh $<TARGET_FILE:mien>
                 $<TARGET_FILE:mien-render> ${MIEN_OFX_PLUGIN_DIR})
set_tests_properties(node_catalogue PROPERTIES ENVIRONMENT "MIEN_CACHE_DEFAULT=${MIEN_DATA_DIR}"
                     LABELS long)

# cmake --install (into a scratch DESTDIR) and the host finding the installed bundles.
add_test(NAME install_test COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/install_test.sh ${PROJECT_BINARY_DIR}
                                   $<TARGET_FILE:mien-render>)

# One description per option: the command line, the nodes and validate() agree on every option
# the stages describe (issue 25, item 3).
mien_ofx_test(option_agreement_test option_agreement_test.cpp ${PROJECT_SOURCE_DIR}/tools/mien/arguments.cpp
              LIBRARIES mien_render_fixture)
target_include_directories(option_agreement_test PRIVATE ${PROJECT_SOURCE_DIR}/tools/mien)
target_compile_definitions(option_agreement_test PRIVATE MIEN_PATH="$<TARGET_FILE:mien>")
add_dependencies(option_agreement_test mien mien-render Mien)
