// The CPU check binaries run before anything else: the build's level as configured, and
// each level's answer against the kernel's own list of this CPU's features.
#include "mien/base/cpu_level.hpp"

#include <gtest/gtest.h>

#include <fstream>
#include <iterator>
#include <set>
#include <sstream>
#include <string>

namespace mien {
namespace {

std::set<std::string> kernel_cpu_flags() {
  std::ifstream cpuinfo("/proc/cpuinfo");
  std::string line;
  while (std::getline(cpuinfo, line))
    if (line.rfind("flags", 0) == 0) {
      std::istringstream words(line.substr(line.find(':') + 1));
      return {std::istream_iterator<std::string>(words), std::istream_iterator<std::string>()};
    }
  return {};
}

TEST(CpuLevelTest, ReportsTheConfiguredLevelAndThisMachineRunsIt) {
  EXPECT_STREQ(build_cpu_level(), MIEN_EXPECTED_X86_LEVEL);
  EXPECT_EQ(cpu_level_problem(), nullptr);
}

TEST(CpuLevelTest, LevelsAgreeWithTheKernelsFeatureFlags) {
  const std::set<std::string> flags = kernel_cpu_flags();
  if (flags.empty()) GTEST_SKIP() << "no /proc/cpuinfo flags on this system";
  const auto has = [&](std::initializer_list<const char*> names) {
    for (const char* name : names)
      if (!flags.count(name)) return 0;
    return 1;
  };
  const int v2 = has({"sse4_2", "popcnt", "ssse3"});
  const int v3 = v2 && has({"avx2", "fma", "bmi2"});
  const int v4 = v3 && has({"avx512f", "avx512bw", "avx512dq", "avx512vl"});
  EXPECT_EQ(cpu_runs_level("x86-64"), 1);
  EXPECT_EQ(cpu_runs_level("x86-64-v2"), v2);
  EXPECT_EQ(cpu_runs_level("x86-64-v3"), v3);
  EXPECT_EQ(cpu_runs_level("x86-64-v4"), v4);
}

TEST(CpuLevelTest, UnknownLevelNamesAreNotGuessed) {
  EXPECT_EQ(cpu_runs_level("x86-64-v5"), -1);
  EXPECT_EQ(cpu_runs_level("haswell"), -1);
}

}  // namespace
}  // namespace mien
