// Before anything else of mien-render runs (static initialisers included), refuse a CPU
// that lacks the build's x86-64 level with a message rather than an illegal instruction.
// Compiled for plain x86-64 (tools/mien-render/CMakeLists.txt).
#include <unistd.h>

#include <cstdio>

#include "mien/base/cpu_level.hpp"

namespace {

__attribute__((constructor(101))) void refuse_an_unsupported_cpu() {
  if (const char* problem = mien::cpu_level_problem()) {
    std::fprintf(stderr, "mien-render: error: %s\n", problem);
    _exit(2);
  }
}

}  // namespace
