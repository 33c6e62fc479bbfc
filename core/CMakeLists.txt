# libmien: all of the mathematics and I/O. Never includes an OFX header.
find_package(ZLIB REQUIRED)
find_package(Threads REQUIRED)

add_library(mien_core
  src/base/atomic_file.cpp
  src/base/cache_paths.cpp
  src/base/checksum.cpp
  src/base/remembered_checksum.cpp
  src/base/cpu_level.cpp
  src/base/error.cpp
  src/base/option_table.cpp
  src/base/provenance.cpp
  src/base/run_lock.cpp
  src/base/text_file.cpp
  src/base/utf8.cpp
  src/image/byte_curve.cpp
  src/image/frame_rate.cpp
  src/image/frame_sequence.cpp
  src/image/image.cpp
  src/image/output_check.cpp
  src/image/sequence_lock.cpp
  src/image/warp.cpp
  src/model/builder.cpp
  src/model/deformation_transfer.cpp
  src/model/face_model.cpp
  src/model/hosvd.cpp
  src/model/ict_facekit.cpp
  src/model/ict_identity_model.cpp
  src/model/model_cache.cpp
  src/model/model_file.cpp
  src/model/obj.cpp
  src/model/pose.cpp
  src/sidecar/fit_sidecar.cpp
  src/sidecar/landmark_pts.cpp
  src/sidecar/landmark_track.cpp
  src/sidecar/model_reference.cpp
  src/sidecar/retime_sidecar.cpp
  src/track/fit_guided_track.cpp
  src/track/landmark_tracker.cpp
  src/track/rotated_view.cpp
  src/track/square_pixels.cpp
  src/fit/banded_solver.cpp
  src/fit/candidate_rows.cpp
  src/fit/energy.cpp
  src/fit/fit.cpp
  src/fit/fit_option_table.cpp
  src/fit/joint.cpp
  src/fit/smoothing.cpp
  src/fit/steps.cpp
  src/edit/dtw.cpp
  src/edit/edit_spec_json.cpp
  src/edit/expression_edit.cpp
  src/edit/flow_reach.cpp
  src/edit/retime.cpp
  src/edit/retime_option_table.cpp
  src/edit/source_path.cpp
  src/pixels/background_flow.cpp
  src/pixels/boundary_blend.cpp
  src/pixels/display_code.cpp
  src/pixels/edit_frames.cpp
  src/pixels/expression_flow.cpp
  src/pixels/flow_image.cpp
  src/pixels/frame_interpolation.cpp
  src/pixels/mls.cpp
  src/pixels/rasterizer.cpp
  src/pixels/triangle_bins.cpp
  src/stage/blend_stage.cpp
  src/stage/fit_stage.cpp
  src/stage/flow_stage.cpp
  src/stage/retime_stage.cpp
  src/stage/track_stage.cpp
  src/stage/track_refinement.cpp
  src/review/jaw_width.cpp
  src/review/mesh_render.cpp
  src/review/overlay.cpp
  src/review/shot_shapes.cpp
  src/review/trajectory_pca.cpp
  src/review/zoomed_region.cpp
)
add_library(mien::core ALIAS mien_core)
target_include_directories(mien_core PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include
                                     PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/src)
target_link_libraries(mien_core
  PUBLIC Eigen3::Eigen nlohmann_json::nlohmann_json
  PRIVATE mien_warnings Ceres::ceres OpenImageIO::OpenImageIO dlib::dlib ZLIB::ZLIB Threads::Threads
          opencv_core opencv_imgproc opencv_video)
set_target_properties(mien_core PROPERTIES POSITION_INDEPENDENT_CODE ON)
mien_precompile_common_headers(mien_core)
# The DTW's row kernels take square roots in vector registers only when sqrt may skip errno
# (the roots are of sums of squares, never negative; nothing reads errno).
set_source_files_properties(src/edit/dtw.cpp PROPERTIES COMPILE_OPTIONS -fno-math-errno
                            SKIP_PRECOMPILE_HEADERS ON)
# The CPU check runs on the machines the build's x86-64 level refuses (cmake/CpuLevel.cmake).
set_source_files_properties(src/base/cpu_level.cpp PROPERTIES SKIP_PRECOMPILE_HEADERS ON
  COMPILE_OPTIONS "$<$<BOOL:${MIEN_X86_LEVEL_IN_USE}>:-march=x86-64>"
  COMPILE_DEFINITIONS "MIEN_X86_LEVEL_NAME=\"${MIEN_X86_LEVEL_IN_USE}\"")
