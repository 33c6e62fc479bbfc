// The x86-64 level this build was compiled for (cmake/CpuLevel.cmake) and whether the CPU
// it runs on has it. Compiled without that level's instructions, and using nothing of the
// rest of core, so a binary can ask before any of its other code runs.
#pragma once

namespace mien {

// "x86-64", "x86-64-v2", "x86-64-v3" or "x86-64-v4"; "" when not built for x86-64.
const char* build_cpu_level();

// 1 if this CPU runs code of `level` (one of the names above, or ""), 0 if not, -1 for an
// unknown name.
int cpu_runs_level(const char* level);

// nullptr when this CPU runs this build; otherwise a one-line message naming the level and
// the remedy (static storage).
const char* cpu_level_problem();

}  // namespace mien
