#include "modeling/available_memory.hpp"

#include <gtest/gtest.h>

#include <sys/resource.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cstdint>
#include <cstdio>
#include <fstream>
#include <sstream>
#include <string>

namespace srps::modeling {
namespace {

TEST(AvailableMemory, LiesBetweenAMegabyteAndThePhysicalMemory) {
  const std::optional<std::uint64_t> available = availableMemoryBytes();
  if (!available) GTEST_SKIP() << "this system reports no available memory (/proc/meminfo)";
  // The physical memory as the C library counts it, independent of /proc/meminfo's parsing.
  const auto physical = static_cast<std::uint64_t>(sysconf(_SC_PHYS_PAGES)) *
                        static_cast<std::uint64_t>(sysconf(_SC_PAGESIZE));
  EXPECT_GT(*available, std::uint64_t{1} << 20);
  EXPECT_LE(*available, physical);
}

// The process's mapped address space (VmSize), read here on its own.
std::uint64_t mappedBytes() {
  std::ifstream in("/proc/self/status");
  std::string line;
  while (std::getline(in, line))
    if (line.rfind("VmSize:", 0) == 0) return std::stoull(line.substr(7)) * 1024;
  return 0;
}

TEST(AvailableMemory, AnAddressSpaceLimitLeavesWhatItLimits) {
  if (mappedBytes() == 0) GTEST_SKIP() << "/proc/self/status reports no VmSize";
  // In a child, so that the limit does not stay on the test process: `ulimit -v` at 256 MiB
  // above what the child has mapped leaves it 256 MiB, less what reading the limit maps.
  const pid_t child = fork();
  ASSERT_GE(child, 0);
  if (child == 0) {
    constexpr std::uint64_t kRoom = std::uint64_t{256} << 20;
    const rlimit limit{mappedBytes() + kRoom, RLIM_INFINITY};
    if (setrlimit(RLIMIT_AS, &limit) != 0) _exit(2);
    const std::optional<std::uint64_t> available = availableMemoryBytes();
    const bool right = available && *available <= kRoom && *available >= kRoom - (16u << 20);
    if (!right)
      std::fprintf(stderr, "available %llu bytes\n",
                   static_cast<unsigned long long>(available.value_or(0)));
    _exit(right ? 0 : 1);
  }
  int status = 0;
  ASSERT_EQ(waitpid(child, &status, 0), child);
  ASSERT_TRUE(WIFEXITED(status));
  EXPECT_EQ(WEXITSTATUS(status), 0) << "1: outside 240-256 MiB, 2: setrlimit failed";
}

TEST(AvailableMemory, BytesReadAsAPersonReadsThem) {
  EXPECT_EQ(formatBytes(512), "512 bytes");
  EXPECT_EQ(formatBytes(3 * 1024), "3 KiB");
  EXPECT_EQ(formatBytes(std::uint64_t{300} << 20), "300 MiB");
  EXPECT_EQ(formatBytes((std::uint64_t{33} << 30) / 10), "3.3 GiB");
}

}  // namespace
}  // namespace srps::modeling
