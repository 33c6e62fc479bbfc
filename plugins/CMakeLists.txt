# OpenFX plug-ins: the bundle layout function (used by tests/ofx too), the support layer,
# and one folder per node.
include(cmake/MienOfxBundle.cmake)
add_subdirectory(support)

# The five nodes (one folder each) in one bundle, Mien.ofx.bundle: one copy of core per host
# process, so one model cache for all of them (mien_bundle.cpp). Thin over core's stages.
mien_add_ofx_bundle(Mien IDENTIFIER org.mien
                    SOURCES mien_bundle.cpp
                            track_landmarks/track_landmarks_node.cpp
                            fit_face/fit_face_node.cpp
                            retime_dtw/retime_dtw_node.cpp
                            expression_flow/expression_flow_node.cpp
                            boundary_blend/boundary_blend_node.cpp
                    LIBRARIES mien_ofx_plugin)
target_include_directories(Mien PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})

# Earlier builds made the nodes five bundles (MienFitFace.ofx.bundle, ...); a host that found those beside Mien.ofx.bundle would
# see each node twice. They are removed from the build tree now and from the install folder
# by `cmake --install`.
foreach(old MienTrackLandmarks MienFitFace MienRetimeDTW MienExpressionFlow MienBoundaryBlend)
  file(REMOVE_RECURSE "${MIEN_OFX_PLUGIN_DIR}/${old}.ofx.bundle")
  install(CODE "file(REMOVE_RECURSE \"\$ENV{DESTDIR}${MIEN_OFX_INSTALL_DIR}/${old}.ofx.bundle\")"
          COMPONENT ofx)
endforeach()
