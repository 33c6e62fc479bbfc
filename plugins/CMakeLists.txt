# OpenFX plug-ins: the bundle layout function (used by tests/ofx too), the support layer,
# and (next) one folder per node.
include(cmake/MienOfxBundle.cmake)
add_subdirectory(support)

# The nodes (one bundle each), thin over core's stage functions.
mien_add_ofx_bundle(MienExpressionFlow IDENTIFIER org.mien.ExpressionFlow
                    SOURCES expression_flow/expression_flow_node.cpp LIBRARIES mien_ofx_plugin)
mien_add_ofx_bundle(MienBoundaryBlend IDENTIFIER org.mien.BoundaryBlend
                    SOURCES boundary_blend/boundary_blend_node.cpp LIBRARIES mien_ofx_plugin)
