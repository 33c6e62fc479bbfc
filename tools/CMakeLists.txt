add_executable(mien
  mien/arguments.cpp
  mien/blend_command.cpp
  mien/canvas.cpp
  mien/clip_import.cpp
  mien/commands.cpp
  mien/cpu_guard.cpp
  mien/edit_command.cpp
  mien/edit_pass.cpp
  mien/stage_times.cpp
  mien/expressions_command.cpp
  mien/farm_command.cpp
  mien/fit_command.cpp
  mien/fit_plot.cpp
  mien/flow_command.cpp
  mien/frame_pool.cpp
  mien/landmarks_command.cpp
  mien/main.cpp
  mien/model_command.cpp
  mien/model_path.cpp
  mien/opencue_spec.cpp
  mien/preview.cpp
  mien/edit_review.cpp
  mien/preview_command.cpp
  mien/options_command.cpp
  mien/overlay_command.cpp
  mien/progress.cpp
  mien/retime_command.cpp
  mien/retime_flags.cpp
  mien/retime_plot.cpp
  mien/seq_command.cpp
  mien/shape_command.cpp
  mien/track_command.cpp
)
target_compile_definitions(mien PRIVATE MIEN_VERSION="${PROJECT_VERSION}")
target_link_libraries(mien PRIVATE mien_core mien_warnings nlohmann_json::nlohmann_json opencv_core opencv_imgproc
                                   OpenImageIO::OpenImageIO)
mien_precompile_common_headers(mien)
set_source_files_properties(mien/cpu_guard.cpp PROPERTIES SKIP_PRECOMPILE_HEADERS ON
  COMPILE_OPTIONS "$<$<BOOL:${MIEN_X86_LEVEL_IN_USE}>:-march=x86-64>")
add_subdirectory(mien-render)

# `cmake --install BUILD [--prefix P]`: the command line into P/bin (the bundles go to
# MIEN_OFX_INSTALL_DIR, plugins/cmake/MienOfxBundle.cmake).
install(TARGETS mien RUNTIME DESTINATION bin COMPONENT tools)
