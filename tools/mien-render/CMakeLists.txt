# mien-render: the headless OpenFX host (batch renders of node graphs, and the way the
# plug-ins are tested through the real ABI).
add_executable(mien-render
  action_context.cpp
  cpu_guard.cpp
  bundle_probe.cpp
  graph.cpp
  host.cpp
  host_image.cpp
  host_objects.cpp
  image_effect_suite.cpp
  listing.cpp
  main.cpp
  memory_suite.cpp
  message_suite.cpp
  multithread_suite.cpp
  node_setup.cpp
  param_values.cpp
  parameter_suite.cpp
  plugin_cache.cpp
  progress_suite.cpp
  property_set.cpp
  render_thread.cpp
  renderer.cpp
  sequence_io.cpp
  thread_pool.cpp
  timeline_suite.cpp
)
find_package(Threads REQUIRED)
target_link_libraries(mien-render PRIVATE mien_core mien_ofx_sdk mien_warnings
                      nlohmann_json::nlohmann_json Threads::Threads ${CMAKE_DL_LIBS})
set_source_files_properties(cpu_guard.cpp PROPERTIES
  COMPILE_OPTIONS "$<$<BOOL:${MIEN_X86_LEVEL_IN_USE}>:-march=x86-64>")

install(TARGETS mien-render RUNTIME DESTINATION bin COMPONENT tools)
