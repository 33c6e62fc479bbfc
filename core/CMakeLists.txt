# libmien: all of the mathematics and I/O. Never includes an OFX header.
add_library(mien_core
  src/atomic_file.cpp
  src/error.cpp
  src/image.cpp
)
add_library(mien::core ALIAS mien_core)
target_include_directories(mien_core PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(mien_core
  PUBLIC Eigen3::Eigen
  PRIVATE mien_warnings OpenImageIO::OpenImageIO)
set_target_properties(mien_core PROPERTIES POSITION_INDEPENDENT_CODE ON)
