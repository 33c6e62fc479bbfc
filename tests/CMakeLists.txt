find_package(GTest 1.12 REQUIRED CONFIG)
include(GoogleTest)

# Tests are filed by the area of core they test (base/, image/, ... as core/src is); support/
# holds what several share, cli/ the command line's shell tests, ofx/ the host's and the nodes'.
include_directories(${CMAKE_CURRENT_SOURCE_DIR}/support)

# Label `long`: a suite that runs whole shots through the command line or the host (a minute or
# more uninstrumented). scripts/test.sh runs them in the plain tree only, not under ASan.

# Where scripts/fetch-data.sh put the footage and model data; $MIEN_CACHE overrides at run time.
set(MIEN_TEST_ENV "MIEN_CACHE_DEFAULT=${MIEN_DATA_DIR}")

# The tests share one precompiled header (cmake/PrecompiledHeaders.cmake, with gtest and gmock):
# each is one or two sources, too few to pay for a header of its own.
add_library(mien_test_headers STATIC support/test_headers_anchor.cpp)
target_link_libraries(mien_test_headers PRIVATE mien_core mien_warnings GTest::gtest GTest::gmock)
target_precompile_headers(mien_test_headers PRIVATE ${MIEN_COMMON_HEADERS} <gtest/gtest.h> <gmock/gmock.h>)

# mien_test(name [extra sources or libraries...])
function(mien_test path)
  get_filename_component(name ${path} NAME)
  set(sources ${path}.cpp support/test_support.cpp)
  set(libraries)
  foreach(item ${ARGN})
    if(item MATCHES "\\.cpp$")
      list(APPEND sources ${item})
    else()
      list(APPEND libraries ${item})
    endif()
  endforeach()
  add_executable(${name} ${sources})
  target_link_libraries(${name} PRIVATE mien_core mien_warnings GTest::gtest GTest::gmock GTest::gtest_main ${libraries})
  target_precompile_headers(${name} REUSE_FROM mien_test_headers)
  gtest_discover_tests(${name} PROPERTIES ENVIRONMENT "${MIEN_TEST_ENV}" DISCOVERY_TIMEOUT 60)
endfunction()

mien_test(base/atomic_file_test)
mien_test(base/frame_cache_test)
mien_test(base/utf8_test)
mien_test(base/run_lock_test)
mien_test(base/remembered_checksum_test)
mien_test(fit/banded_solver_test)
mien_test(pixels/boundary_blend_test support/face_render.cpp)
# The command line's clip import (it runs ffmpeg: a front end's work, not core's).
mien_test(cli/clip_import_test ${PROJECT_SOURCE_DIR}/tools/mien/clip_import.cpp OpenImageIO::OpenImageIO)
target_include_directories(clip_import_test PRIVATE ${PROJECT_SOURCE_DIR}/tools/mien)
mien_test(base/cpu_level_test)
target_compile_definitions(cpu_level_test PRIVATE MIEN_EXPECTED_X86_LEVEL="${MIEN_X86_LEVEL_IN_USE}")
mien_test(edit/dtw_test)
mien_test(edit/expression_edit_test)
mien_test(pixels/expression_flow_test support/face_render.cpp)
mien_test(pixels/frame_interpolation_test support/face_render.cpp)
mien_test(image/frame_sequence_test)
mien_test(image/frame_rate_test)
mien_test(fit/fit_test support/synthetic_shot.cpp)
mien_test(fit/real_shot_fit_test)
mien_test(track/fit_guided_track_test support/synthetic_shot.cpp)
mien_test(fit/fit_smoothing_test support/synthetic_shot.cpp support/held_out.cpp)
mien_test(fit/fit_candidate_rows_test)
# The fit's private row cache is tested from core/src directly.
target_include_directories(fit_candidate_rows_test PRIVATE ${PROJECT_SOURCE_DIR}/core/src)
mien_test(image/image_test)
mien_test(image/warp_test)
mien_test(image/byte_curve_test)
add_test(NAME byte_curve_exhaustive_test
         COMMAND byte_curve_test --gtest_also_run_disabled_tests --gtest_filter=ByteCurveExhaustive.*)
set_tests_properties(byte_curve_exhaustive_test PROPERTIES LABELS long)
mien_test(review/jaw_width_test)
mien_test(sidecar/landmark_track_test)
mien_test(track/landmark_tracker_test support/rotated_frames.cpp opencv_core opencv_imgproc)
mien_test(pixels/mls_test)
mien_test(pixels/triangle_bins_test)
mien_test(pixels/display_code_test)
mien_test(track/pixel_aspect_test opencv_core opencv_imgproc)
mien_test(review/shot_shapes_test)
mien_test(sidecar/sidecar_test)
mien_test(edit/smooth_retime_test)
mien_test(stage/stage_test support/synthetic_shot.cpp)
mien_test(review/zoomed_region_test)
mien_test(model/model_test nlohmann_json::nlohmann_json)
mien_test(model/model_cache_test)
mien_test(image/output_check_test)

# The data script refuses corrupted inputs (runs the real script against a doctored cache).
add_test(NAME data_checksum_test
         COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/cli/data_checksum_test.sh ${PROJECT_SOURCE_DIR})
set_tests_properties(data_checksum_test PROPERTIES ENVIRONMENT "${MIEN_TEST_ENV}" LABELS long)


# mien flow and mien blend on real footage: threads, the identity edit, refusals of bad input.
add_test(NAME pixel_stages_cli_test
         COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/cli/pixel_stages_cli_test.sh $<TARGET_FILE:mien>)
set_tests_properties(pixel_stages_cli_test PROPERTIES ENVIRONMENT "${MIEN_TEST_ENV}" LABELS "concurrency;long")

# Non-square pixels (issue 15): an anamorphic franck tracked, fitted and edited by identity.
add_test(NAME pixel_aspect_cli_test
         COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/cli/pixel_aspect_cli_test.sh $<TARGET_FILE:mien>)
set_tests_properties(pixel_aspect_cli_test PROPERTIES ENVIRONMENT "${MIEN_TEST_ENV}" LABELS long)
add_test(NAME frame_rate_cli_test
         COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/cli/frame_rate_cli_test.sh $<TARGET_FILE:mien>)
set_tests_properties(frame_rate_cli_test PROPERTIES ENVIRONMENT "${MIEN_TEST_ENV}" LABELS long)

# The bad-input catalogue of issue 17: each case against the real command line.
add_test(NAME bad_input_catalogue
         COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/cli/bad_input_catalogue.sh $<TARGET_FILE:mien>)

# mien farm: the OpenCue job for the franck graph (frames 1-12) is valid against OpenCue's
# DTD, and its tasks run as a farm runs them give the frames of one whole mien-render render.
add_test(NAME farm_test
         COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/cli/farm_test.sh $<TARGET_FILE:mien>
                 $<TARGET_FILE:mien-render> ${MIEN_OFX_PLUGIN_DIR} ${PROJECT_SOURCE_DIR})
set_tests_properties(farm_test PROPERTIES ENVIRONMENT "${MIEN_TEST_ENV}" LABELS long)

# The figure commands (mien shape, mien overlay) on real footage: sizes, the untouched footage
# around an overlay, refusals naming the file and the frame.
add_test(NAME figure_cli_test
         COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/cli/figure_cli_test.sh $<TARGET_FILE:mien>)
set_tests_properties(figure_cli_test PROPERTIES ENVIRONMENT "${MIEN_TEST_ENV}" LABELS long)

# The tree keeps its layers: each area of core includes only those below it (docs/architecture.md).
add_test(NAME layering_test COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/tree/layering_test.sh ${PROJECT_SOURCE_DIR})

# docs/options.md is `mien options`: the user's reference cannot drift from the option tables.
add_test(NAME options_doc_test COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/tree/options_doc_test.sh
         $<TARGET_FILE:mien> ${PROJECT_SOURCE_DIR})
# `mien <command> [<sub-command>] --help` for every command and sub-command (issue 25, item 7).
add_test(NAME help_test COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/cli/help_test.sh $<TARGET_FILE:mien>)
