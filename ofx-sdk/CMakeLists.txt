# The OpenFX C API headers (header only).
add_library(mien_ofx_sdk INTERFACE)
target_include_directories(mien_ofx_sdk INTERFACE ${CMAKE_CURRENT_SOURCE_DIR}/include)
