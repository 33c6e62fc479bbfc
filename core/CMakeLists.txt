# libmien: all of the mathematics and I/O. Never includes an OFX header.
find_package(ZLIB REQUIRED)
find_package(Threads REQUIRED)

add_library(mien_core
  src/atomic_file.cpp
  src/background_flow.cpp
  src/banded_solver.cpp
  src/boundary_blend.cpp
  src/cache_paths.cpp
  src/clip_import.cpp
  src/checksum.cpp
  src/cpu_level.cpp
  src/deformation_transfer.cpp
  src/dtw.cpp
  src/edit_frames.cpp
  src/error.cpp
  src/edit_spec_json.cpp
  src/expression_edit.cpp
  src/expression_flow.cpp
  src/face_model.cpp
  src/fit.cpp
  src/flow_image.cpp
  src/flow_reach.cpp
  src/frame_interpolation.cpp
  src/fit_candidate_rows.cpp
  src/fit_energy.cpp
  src/fit_joint.cpp
  src/fit_sidecar.cpp
  src/fit_smoothing.cpp
  src/fit_stage.cpp
  src/fit_guided_track.cpp
  src/fit_steps.cpp
  src/frame_rate.cpp
  src/frame_sequence.cpp
  src/hosvd.cpp
  src/ict_facekit.cpp
  src/ict_identity_model.cpp
  src/image.cpp
  src/jaw_width.cpp
  src/landmark_pts.cpp
  src/landmark_tracker.cpp
  src/landmark_track.cpp
  src/track_refinement.cpp
  src/model_builder.cpp
  src/mesh_render.cpp
  src/mls.cpp
  src/model_file.cpp
  src/obj.cpp
  src/output_check.cpp
  src/overlay.cpp
  src/pose.cpp
  src/provenance.cpp
  src/rasterizer.cpp
  src/retime.cpp
  src/retime_sidecar.cpp
  src/retime_stage.cpp
  src/rotated_view.cpp
  src/sequence_lock.cpp
  src/shot_shapes.cpp
  src/source_path.cpp
  src/square_pixels.cpp
  src/text_file.cpp
  src/trajectory_pca.cpp
  src/warp.cpp
  src/zoomed_region.cpp
)
add_library(mien::core ALIAS mien_core)
target_include_directories(mien_core PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(mien_core
  PUBLIC Eigen3::Eigen nlohmann_json::nlohmann_json
  PRIVATE mien_warnings Ceres::ceres OpenImageIO::OpenImageIO dlib::dlib ZLIB::ZLIB Threads::Threads
          opencv_core opencv_imgproc opencv_video)
set_target_properties(mien_core PROPERTIES POSITION_INDEPENDENT_CODE ON)
mien_precompile_common_headers(mien_core)
# The DTW's row kernels take square roots in vector registers only when sqrt may skip errno
# (the roots are of sums of squares, never negative; nothing reads errno).
set_source_files_properties(src/dtw.cpp PROPERTIES COMPILE_OPTIONS -fno-math-errno
                            SKIP_PRECOMPILE_HEADERS ON)
# The CPU check runs on the machines the build's x86-64 level refuses (cmake/CpuLevel.cmake).
set_source_files_properties(src/cpu_level.cpp PROPERTIES SKIP_PRECOMPILE_HEADERS ON
  COMPILE_OPTIONS "$<$<BOOL:${MIEN_X86_LEVEL_IN_USE}>:-march=x86-64>"
  COMPILE_DEFINITIONS "MIEN_X86_LEVEL_NAME=\"${MIEN_X86_LEVEL_IN_USE}\"")
