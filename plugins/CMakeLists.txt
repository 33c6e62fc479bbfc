# OpenFX plug-ins: the bundle layout function (used by tests/ofx too), the support layer,
# and (next) one folder per node.
include(cmake/MienOfxBundle.cmake)
add_subdirectory(support)
