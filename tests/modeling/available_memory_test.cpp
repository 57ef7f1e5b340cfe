#include "modeling/available_memory.hpp"

#include <gtest/gtest.h>

#include <unistd.h>

#include <cstdint>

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

TEST(AvailableMemory, BytesReadAsAPersonReadsThem) {
  EXPECT_EQ(formatBytes(512), "512 bytes");
  EXPECT_EQ(formatBytes(3 * 1024), "3 KiB");
  EXPECT_EQ(formatBytes(std::uint64_t{300} << 20), "300 MiB");
  EXPECT_EQ(formatBytes((std::uint64_t{33} << 30) / 10), "3.3 GiB");
}

}  // namespace
}  // namespace srps::modeling
