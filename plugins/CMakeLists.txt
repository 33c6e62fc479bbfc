# OpenFX plug-ins: the bundle layout function (used by tests/ofx too) and the support layer.
include(cmake/MienOfxBundle.cmake)
