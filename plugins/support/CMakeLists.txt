# The project's C++ layer over the OpenFX C API: the only product code that includes
# ofx-sdk/. Linked into every bundle (static, position independent, hidden by the bundle's
# version script).
add_library(mien_ofx_support STATIC
  src/analyse.cpp
  src/clip.cpp
  src/core_view.cpp
  src/dispatcher.cpp
  src/error_boundary.cpp
  src/flow_stage_cache.cpp
  src/image.cpp
  src/load_action.cpp
  src/messages.cpp
  src/output_file.cpp
  src/params.cpp
  src/progress.cpp
  src/sidecar_cache.cpp
  src/sequence_snapshot.cpp
  src/source_copy.cpp
  src/host_frame.cpp
  src/sidecar_frames.cpp
  src/property_set.cpp
  src/suites.cpp
  src/threading.cpp
)
target_include_directories(mien_ofx_support PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(mien_ofx_support PUBLIC mien_ofx_sdk mien_core PRIVATE mien_warnings)
set_target_properties(mien_ofx_support PROPERTIES
  POSITION_INDEPENDENT_CODE ON CXX_VISIBILITY_PRESET hidden VISIBILITY_INLINES_HIDDEN ON)
# The load action's CPU check runs on CPUs the build's level refuses (cmake/CpuLevel.cmake).
set_source_files_properties(src/load_action.cpp PROPERTIES
  COMPILE_OPTIONS "$<$<BOOL:${MIEN_X86_LEVEL_IN_USE}>:-march=x86-64>")

# What a bundle links: the layer and its exported entry points. The entry points are
# compiled into each bundle (a static library's object nobody references would be left out).
add_library(mien_ofx_plugin INTERFACE)
target_sources(mien_ofx_plugin INTERFACE ${CMAKE_CURRENT_SOURCE_DIR}/src/entry_points.cpp)
target_link_libraries(mien_ofx_plugin INTERFACE mien_ofx_support)
