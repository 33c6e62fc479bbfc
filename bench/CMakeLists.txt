find_package(benchmark 1.7 REQUIRED CONFIG)

add_executable(image_io_bench image_io_bench.cpp)
target_link_libraries(image_io_bench PRIVATE mien_core mien_warnings benchmark::benchmark)
target_compile_definitions(image_io_bench PRIVATE MIEN_DATA_DIR="${MIEN_DATA_DIR}")

add_executable(model_bench model_bench.cpp)
target_link_libraries(model_bench PRIVATE mien_core mien_warnings benchmark::benchmark)
target_compile_definitions(model_bench PRIVATE MIEN_DATA_DIR="${MIEN_DATA_DIR}")

add_executable(tracker_bench tracker_bench.cpp)
target_link_libraries(tracker_bench PRIVATE mien_core mien_warnings benchmark::benchmark)
target_compile_definitions(tracker_bench PRIVATE MIEN_DATA_DIR="${MIEN_DATA_DIR}")

# Fit quality on synthetic shots for every method (figures, not timings): fit_quality [model noise outliers missing iterations λγ λβ λ1 λ2]
add_executable(fit_quality fit_quality.cpp ${PROJECT_SOURCE_DIR}/tests/support/synthetic_shot.cpp ${PROJECT_SOURCE_DIR}/tests/support/test_support.cpp)
target_include_directories(fit_quality PRIVATE ${PROJECT_SOURCE_DIR}/tests/support)
target_link_libraries(fit_quality PRIVATE mien_core mien_warnings)

add_executable(fit_bench fit_bench.cpp ${PROJECT_SOURCE_DIR}/tests/support/synthetic_shot.cpp)
target_include_directories(fit_bench PRIVATE ${PROJECT_SOURCE_DIR}/tests/support)
target_link_libraries(fit_bench PRIVATE mien_core mien_warnings benchmark::benchmark)
target_compile_definitions(fit_bench PRIVATE MIEN_DATA_DIR="${MIEN_DATA_DIR}")

add_executable(dtw_bench dtw_bench.cpp)
target_link_libraries(dtw_bench PRIVATE mien_core mien_warnings benchmark::benchmark)

# λ's cross-validated on a real track (mouth points of every k-th frame held out):
# fit_crossval MODEL TRACK.json [k λγ λβ λ1 λ2]
add_executable(fit_crossval fit_crossval.cpp ${PROJECT_SOURCE_DIR}/tests/support/synthetic_shot.cpp ${PROJECT_SOURCE_DIR}/tests/support/test_support.cpp)
target_include_directories(fit_crossval PRIVATE ${PROJECT_SOURCE_DIR}/tests/support)
target_link_libraries(fit_crossval PRIVATE mien_core mien_warnings)

# `--smoothing auto` against the defaults on a real track: λ's chosen, held-out mouth RMS
# (converged), jitter, jawOpen against the inner-lip gap, time ratio (docs/fitting.md):
# fit_smoothing MODEL TRACK.json
add_executable(fit_smoothing fit_smoothing.cpp ${PROJECT_SOURCE_DIR}/tests/support/held_out.cpp ${PROJECT_SOURCE_DIR}/tests/support/synthetic_shot.cpp
                             ${PROJECT_SOURCE_DIR}/tests/support/test_support.cpp)
target_include_directories(fit_smoothing PRIVATE ${PROJECT_SOURCE_DIR}/tests/support)
target_link_libraries(fit_smoothing PRIVATE mien_core mien_warnings)

# The pixel stages per frame against an EXR read + write of the same frame (docs/blend.md).
# It renders its scene with the tests' helpers, so it needs the tests' GoogleTest.
if(MIEN_BUILD_TESTS)
  find_package(GTest 1.12 REQUIRED CONFIG)
  add_executable(pixel_stages_bench pixel_stages_bench.cpp ${PROJECT_SOURCE_DIR}/tests/support/face_render.cpp
                                    ${PROJECT_SOURCE_DIR}/tests/support/test_support.cpp)
  target_include_directories(pixel_stages_bench PRIVATE ${PROJECT_SOURCE_DIR}/tests/support)
  target_link_libraries(pixel_stages_bench PRIVATE mien_core mien_warnings benchmark::benchmark GTest::gtest)
  target_compile_definitions(pixel_stages_bench PRIVATE MIEN_DATA_DIR="${MIEN_DATA_DIR}")
endif()

# The closed loop of an edit: closed_loop MODEL SOURCE.fit.json RETIME.json REFIT.fit.json [NAME+NAME]
add_executable(closed_loop closed_loop.cpp)
target_link_libraries(closed_loop PRIVATE mien_core mien_warnings)

# Flicker of an edit: temporal_stability SOURCE.####.exr EDITED.####.exr FLOW.####.exr FIRST-LAST
add_executable(temporal_stability temporal_stability.cpp)
target_link_libraries(temporal_stability PRIVATE mien_core mien_warnings)

# The retime trade-off per DTW setting (docs/retime.md):
# retime_tradeoff MODEL FIT.json ALPHA NEUTRAL BAND/STEP/HOLD/BIAS...
add_executable(retime_tradeoff retime_tradeoff.cpp)
target_link_libraries(retime_tradeoff PRIVATE mien_core mien_warnings)

# The default model on ICT-generated shots (issue 16, docs/model.md):
# ict_shot_quality MODEL.mienmodel [frames noise baseline-iterations]
add_executable(ict_shot_quality ict_shot_quality.cpp ${PROJECT_SOURCE_DIR}/tests/support/synthetic_shot.cpp ${PROJECT_SOURCE_DIR}/tests/support/test_support.cpp)
target_include_directories(ict_shot_quality PRIVATE ${PROJECT_SOURCE_DIR}/tests/support)
target_link_libraries(ict_shot_quality PRIVATE mien_core mien_warnings)

# The tracker on franck turned in the image by fixed angles and a ramp (docs/tracking.md):
# tracker_roll [FIRST-LAST] [ANGLE...]
add_executable(tracker_roll tracker_roll.cpp ${PROJECT_SOURCE_DIR}/tests/support/rotated_frames.cpp
                            ${PROJECT_SOURCE_DIR}/tests/support/test_support.cpp)
target_include_directories(tracker_roll PRIVATE ${PROJECT_SOURCE_DIR}/tests/support)
target_link_libraries(tracker_roll PRIVATE mien_core mien_warnings opencv_core opencv_imgproc)
