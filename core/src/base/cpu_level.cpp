// Compiled for plain x86-64 whatever level the rest of the build uses (core/CMakeLists.txt):
// this code must run on the CPUs the build refuses.
#include "mien/base/cpu_level.hpp"

#include <cstdio>
#include <cstring>

#ifndef MIEN_X86_LEVEL_NAME
#define MIEN_X86_LEVEL_NAME ""
#endif

namespace mien {

const char* build_cpu_level() { return MIEN_X86_LEVEL_NAME; }

int cpu_runs_level(const char* level) {
  if (std::strcmp(level, "") == 0) return 1;
#if defined(__x86_64__)
  __builtin_cpu_init();
  // Each level's defining features (the x86-64 psABI); the ones a compiler uses in practice.
  const bool v2 = __builtin_cpu_supports("sse4.2") && __builtin_cpu_supports("popcnt") &&
                  __builtin_cpu_supports("ssse3");
  const bool v3 = v2 && __builtin_cpu_supports("avx2") && __builtin_cpu_supports("fma") &&
                  __builtin_cpu_supports("bmi2");
  const bool v4 = v3 && __builtin_cpu_supports("avx512f") && __builtin_cpu_supports("avx512bw") &&
                  __builtin_cpu_supports("avx512dq") && __builtin_cpu_supports("avx512vl");
  if (std::strcmp(level, "x86-64") == 0) return 1;
  if (std::strcmp(level, "x86-64-v2") == 0) return v2;
  if (std::strcmp(level, "x86-64-v3") == 0) return v3;
  if (std::strcmp(level, "x86-64-v4") == 0) return v4;
#endif
  return -1;
}

const char* cpu_level_problem() {
  if (cpu_runs_level(build_cpu_level()) == 1) return nullptr;
  static char message[256];
  std::snprintf(message, sizeof message,
                "this build of Mien needs an %s CPU and this one is not; rebuild with "
                "-DMIEN_X86_LEVEL=x86-64 for older machines",
                build_cpu_level());
  return message;
}

}  // namespace mien
