cmake_minimum_required(VERSION 3.25)
project(Mien VERSION 0.1.0 DESCRIPTION "Facial expression editing in video" LANGUAGES CXX)

set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Debug, Release or RelWithDebInfo" FORCE)
endif()

option(MIEN_BUILD_TESTS "Build the GoogleTest suites" ON)
option(MIEN_BUILD_BENCH "Build the benchmarks" ON)
option(MIEN_FUZZ "Build the libFuzzer targets (needs clang)" OFF)
set(MIEN_SANITIZE "" CACHE STRING "Sanitizers to build with, e.g. address,undefined")
set(MIEN_DATA_DIR "$ENV{HOME}/.cache/mien" CACHE PATH
    "Cache folder prepared by scripts/fetch-data.sh (tests and benchmarks read footage there)")

include(cmake/CpuLevel.cmake)
include(cmake/PrecompiledHeaders.cmake)

find_program(CCACHE_PROGRAM ccache)
if(CCACHE_PROGRAM)
  set(CMAKE_CXX_COMPILER_LAUNCHER "${CCACHE_PROGRAM}")
endif()

# Dependencies: Debian packages only (scripts/setup-deps.sh installs them). Imported
# targets put their headers on the system include path, so -Werror applies to our code only.
find_package(Eigen3 3.4 REQUIRED CONFIG)
find_package(Ceres 2.1 REQUIRED CONFIG)
find_package(OpenImageIO 2.4 REQUIRED CONFIG)
find_package(OpenEXR 3.1 REQUIRED CONFIG)
find_package(OpenCV 4.6 REQUIRED COMPONENTS core imgproc video optflow)
find_package(nlohmann_json 3.11 REQUIRED CONFIG)
find_package(dlib 19.24 REQUIRED CONFIG)

# Compile flags every project target gets; third-party code is never held to them.
add_library(mien_warnings INTERFACE)
target_compile_options(mien_warnings INTERFACE -Wall -Wextra -Werror)
if(MIEN_SANITIZE)
  # Sanitizer trees compile at -O1 whatever the build type: the instrumented Eigen code of the
  # fit and the model builder takes 2-4x longer to build at -O3 and finds nothing more
  # (measured on ict_identity_model.cpp, GCC 12: ASan+UBSan 171 s at -O3, 86 s at -O1).
  # UBSan's null and alignment checks instrument every Eigen access and halve the build time
  # again (86 -> 39 s); ASan reports a null dereference itself, and x86 faults only on the
  # aligned vector loads that ASan's report of the access would name.
  set(mien_sanitize_options -fsanitize=${MIEN_SANITIZE} -fno-omit-frame-pointer -fno-sanitize-recover=all -O1)
  if(MIEN_SANITIZE MATCHES "undefined")
    list(APPEND mien_sanitize_options -fno-sanitize=null,alignment)
  endif()
  target_compile_options(mien_warnings INTERFACE ${mien_sanitize_options})
  target_link_options(mien_warnings INTERFACE -fsanitize=${MIEN_SANITIZE})
endif()
if(MIEN_FUZZ)
  if(NOT CMAKE_CXX_COMPILER_ID MATCHES "Clang")
    message(FATAL_ERROR "MIEN_FUZZ needs clang (CXX=clang++)")
  endif()
  # Coverage instrumentation for everything the fuzzers reach; the fuzzer's main links last.
  target_compile_options(mien_warnings INTERFACE -fsanitize=fuzzer-no-link)
endif()

add_subdirectory(core)
add_subdirectory(ofx-sdk)
add_subdirectory(plugins)
add_subdirectory(tools)

# What the README's main job runs, and all that examples/franck_smile.sh builds: the command
# line, the headless host and the bundles, Mien.ofx.bundle of the five nodes (tests and
# benchmarks are the test command's).
add_custom_target(main_job)
get_property(mien_bundles GLOBAL PROPERTY MIEN_OFX_BUNDLES)
add_dependencies(main_job mien mien-render ${mien_bundles})

if(MIEN_BUILD_TESTS)
  enable_testing()
  add_subdirectory(tests)
  add_subdirectory(tests/ofx)
endif()
if(MIEN_BUILD_BENCH)
  add_subdirectory(bench)
endif()
if(MIEN_FUZZ)
  add_subdirectory(fuzz)
endif()
