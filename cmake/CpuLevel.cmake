# The x86-64 microarchitecture level every Mien target is compiled for (-march=LEVEL).
# The fit's small dense products (Eigen) run about 1.4× faster with AVX2 and FMA than with
# the SSE2 of plain x86-64, and Eigen cannot choose at run time, so the level is a build
# choice. Unset, it is x86-64-v3 (AVX2, FMA: Intel Haswell 2013, AMD Excavator 2015 and
# later) when the building machine runs that, else x86-64. A farm with older nodes builds
# with -DMIEN_X86_LEVEL=x86-64. The whole build must share one level: Eigen's alignment
# and object layout follow it. Binaries check the CPU before any of their code runs
# (core/src/base/cpu_level.cpp) and refuse with a message instead of dying on an illegal
# instruction.
set(MIEN_X86_LEVEL "" CACHE STRING
    "x86-64 level to compile for: x86-64, x86-64-v2, x86-64-v3 or x86-64-v4 (empty: v3 if this machine runs it)")

if(NOT CMAKE_SYSTEM_PROCESSOR MATCHES "^(x86_64|AMD64|amd64)$")
  set(MIEN_X86_LEVEL_IN_USE "")
  return()
endif()

set(MIEN_X86_LEVEL_IN_USE "${MIEN_X86_LEVEL}")
if(MIEN_X86_LEVEL_IN_USE STREQUAL "")
  # Asked with the binaries' own check (core/src/base/cpu_level.cpp), so the two cannot disagree.
  set(probe "${CMAKE_BINARY_DIR}/cpu_level_probe.cpp")
  file(WRITE "${probe}"
       "#include \"mien/base/cpu_level.hpp\"\n"
       "int main() { return mien::cpu_runs_level(\"x86-64-v3\") == 1 ? 0 : 1; }\n")
  try_run(probe_exit probe_compiled "${CMAKE_BINARY_DIR}/cpu_level_probe"
          SOURCES "${probe}" "${CMAKE_CURRENT_LIST_DIR}/../core/src/base/cpu_level.cpp"
          CMAKE_FLAGS "-DINCLUDE_DIRECTORIES=${CMAKE_CURRENT_LIST_DIR}/../core/include")
  if(probe_compiled AND probe_exit EQUAL 0)
    set(MIEN_X86_LEVEL_IN_USE "x86-64-v3")
  else()
    set(MIEN_X86_LEVEL_IN_USE "x86-64")
  endif()
endif()
if(NOT MIEN_X86_LEVEL_IN_USE MATCHES "^x86-64(-v[234])?$")
  message(FATAL_ERROR "MIEN_X86_LEVEL='${MIEN_X86_LEVEL}': use x86-64, x86-64-v2, x86-64-v3 or x86-64-v4")
endif()
message(STATUS "Mien: compiling for ${MIEN_X86_LEVEL_IN_USE}")
add_compile_options(-march=${MIEN_X86_LEVEL_IN_USE})
if(MIEN_X86_LEVEL_IN_USE MATCHES "v[34]" AND CMAKE_CXX_COMPILER_ID STREQUAL "GNU"
   AND CMAKE_CXX_COMPILER_VERSION VERSION_LESS 13)
  # GCC 12 reports Eigen's 32-byte packet loads from small fixed-size matrices (2 × 3,
  # 3 × 1) as reads past the object, on code paths Eigen's size checks never take.
  add_compile_options(-Wno-array-bounds)
endif()
