# mien_add_ofx_bundle(Name SOURCES a.cpp ... [LIBRARIES lib ...] [IDENTIFIER org.mien.x])
#
# Builds an OpenFX plug-in binary laid out as hosts look for it:
#   ${MIEN_OFX_PLUGIN_DIR}/Name.ofx.bundle/Contents/Info.plist
#                                         /Contents/Linux-x86-64/Name.ofx
#                                         /Contents/Resources/
# Only the OFX entry points (OfxGetNumberOfPlugins, OfxGetPlugin, and OfxSetHost when
# defined) leave the binary: symbols are hidden by default and a linker version script
# makes everything else local, static libraries linked in included. Two bundles in one
# host can then never bind to each other's copy of libmien or of the C++ support layer.
set(MIEN_OFX_PLUGIN_DIR "${PROJECT_BINARY_DIR}/ofx-plugins" CACHE INTERNAL
    "Where mien_add_ofx_bundle() lays out the bundles (one folder for OFX_PLUGIN_PATH)")
set(MIEN_OFX_BUNDLE_TEMPLATES "${CMAKE_CURRENT_LIST_DIR}" CACHE INTERNAL "")
# `cmake --install` puts the bundles here: the folder the OpenFX specification names as every
# host's default on Linux. Point a host elsewhere with OFX_PLUGIN_PATH (README).
set(MIEN_OFX_INSTALL_DIR "/usr/OFX/Plugins" CACHE PATH "Where cmake --install puts the OFX bundles")

function(mien_add_ofx_bundle name)
  cmake_parse_arguments(ARG "" "IDENTIFIER" "SOURCES;LIBRARIES" ${ARGN})
  if(NOT ARG_SOURCES)
    message(FATAL_ERROR "mien_add_ofx_bundle(${name}): no SOURCES")
  endif()
  if(NOT ARG_IDENTIFIER)
    set(ARG_IDENTIFIER "org.mien.${name}")
  endif()
  set(bundle "${MIEN_OFX_PLUGIN_DIR}/${name}.ofx.bundle")
  add_library(${name} MODULE ${ARG_SOURCES})
  target_link_libraries(${name} PRIVATE mien_ofx_sdk mien_warnings ${ARG_LIBRARIES})
  set_target_properties(${name} PROPERTIES
    PREFIX ""
    SUFFIX ".ofx"
    LIBRARY_OUTPUT_DIRECTORY "${bundle}/Contents/Linux-x86-64"
    CXX_VISIBILITY_PRESET hidden
    VISIBILITY_INLINES_HIDDEN ON
    POSITION_INDEPENDENT_CODE ON
    LINK_DEPENDS "${MIEN_OFX_BUNDLE_TEMPLATES}/ofx_exports.map")
  target_link_options(${name} PRIVATE
    "-Wl,--version-script=${MIEN_OFX_BUNDLE_TEMPLATES}/ofx_exports.map"
    "-Wl,--exclude-libs,ALL"
    "-Wl,--as-needed")
  # Every symbol resolved at link time, except in sanitizer builds, whose runtime the host
  # executable provides.
  if(NOT MIEN_SANITIZE)
    target_link_options(${name} PRIVATE "-Wl,--no-undefined")
  endif()
  set(MIEN_BUNDLE_NAME "${name}")
  set(MIEN_BUNDLE_IDENTIFIER "${ARG_IDENTIFIER}")
  configure_file("${MIEN_OFX_BUNDLE_TEMPLATES}/Info.plist.in" "${bundle}/Contents/Info.plist" @ONLY)
  file(MAKE_DIRECTORY "${bundle}/Contents/Resources")
  set(installed "${MIEN_OFX_INSTALL_DIR}/${name}.ofx.bundle/Contents")
  install(TARGETS ${name} LIBRARY DESTINATION "${installed}/Linux-x86-64" COMPONENT ofx)
  install(FILES "${bundle}/Contents/Info.plist" DESTINATION "${installed}" COMPONENT ofx)
  install(DIRECTORY "${bundle}/Contents/Resources" DESTINATION "${installed}" COMPONENT ofx)
  # Every bundle is listed, so that tests/ofx checks the exports of all of them.
  set_property(GLOBAL APPEND PROPERTY MIEN_OFX_BUNDLES ${name})
endfunction()
