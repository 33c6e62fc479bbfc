# OpenFX plug-ins: the bundle layout function (used by tests/ofx too), the support layer,
# and one folder per node.
include(cmake/MienOfxBundle.cmake)
add_subdirectory(support)

# The nodes (one bundle each), thin over core's stage functions.
mien_add_ofx_bundle(MienExpressionFlow IDENTIFIER org.mien.ExpressionFlow
                    SOURCES expression_flow/expression_flow_node.cpp LIBRARIES mien_ofx_plugin)
mien_add_ofx_bundle(MienBoundaryBlend IDENTIFIER org.mien.BoundaryBlend
                    SOURCES boundary_blend/boundary_blend_node.cpp LIBRARIES mien_ofx_plugin)
mien_add_ofx_bundle(MienTrackLandmarks IDENTIFIER org.mien.TrackLandmarks
                    SOURCES track_landmarks/track_landmarks_node.cpp LIBRARIES mien_ofx_plugin)
mien_add_ofx_bundle(MienFitFace IDENTIFIER org.mien.FitFace
                    SOURCES fit_face/fit_face_node.cpp LIBRARIES mien_ofx_plugin)
mien_add_ofx_bundle(MienRetimeDTW IDENTIFIER org.mien.RetimeDTW
                    SOURCES retime_dtw/retime_dtw_node.cpp LIBRARIES mien_ofx_plugin)
