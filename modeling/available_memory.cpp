#include "modeling/available_memory.hpp"

#include <algorithm>
#include <cstdio>
#include <fstream>
#include <sstream>
#include <string>
#include <utility>

#include <sys/resource.h>

namespace srps::modeling {
namespace {

// The first number in a one-line file such as memory.max; nullopt for "max", a missing file or
// no number.
std::optional<std::uint64_t> readNumber(const std::string& path) {
  std::ifstream in(path);
  std::uint64_t value = 0;
  if (!(in >> value)) return std::nullopt;
  return value;
}

// A field in kibibytes of a /proc file such as /proc/meminfo ("MemAvailable:  123 kB"), in
// bytes; nullopt when the file or the field is missing.
std::optional<std::uint64_t> procField(const std::string& path, const std::string& name) {
  std::ifstream in(path);
  std::string line;
  while (std::getline(in, line)) {
    std::istringstream fields(line);
    std::string key;
    std::uint64_t kib = 0;
    if (fields >> key >> kib && key == name) return kib * 1024;
  }
  return std::nullopt;
}

std::optional<std::uint64_t> memAvailable() { return procField("/proc/meminfo", "MemAvailable:"); }

// The process's control group folders, from /proc/self/cgroup: the "0::" line names its cgroup v2
// folder under /sys/fs/cgroup, a "N:memory:" line its v1 memory folder under
// /sys/fs/cgroup/memory (the root inside a container's own cgroup namespace).
struct CgroupFolders {
  std::string v2 = "/sys/fs/cgroup";
  std::string v1_memory = "/sys/fs/cgroup/memory";
};

CgroupFolders cgroupFolders() {
  CgroupFolders folders;
  std::ifstream in("/proc/self/cgroup");
  std::string line;
  while (std::getline(in, line)) {
    if (line.rfind("0::", 0) == 0) folders.v2 += line.substr(3);
    const std::size_t memory = line.find(":memory:");
    if (memory != std::string::npos) folders.v1_memory += line.substr(memory + 8);
  }
  return folders;
}

// What the control group has left, when it is limited (an unlimited v1 group reports a limit near
// 2^63, which is then no bound).
std::optional<std::uint64_t> cgroupHeadroom() {
  const CgroupFolders folders = cgroupFolders();
  for (const auto& [limit_path, usage_path] :
       {std::pair<std::string, std::string>{folders.v2 + "/memory.max",
                                            folders.v2 + "/memory.current"},
        {folders.v1_memory + "/memory.limit_in_bytes",
         folders.v1_memory + "/memory.usage_in_bytes"}}) {
    const std::optional<std::uint64_t> limit = readNumber(limit_path);
    const std::optional<std::uint64_t> usage = readNumber(usage_path);
    if (limit && usage) return *limit > *usage ? *limit - *usage : 0;
  }
  return std::nullopt;
}

// What the address-space limit (`ulimit -v`, RLIMIT_AS) leaves beside what the process has
// mapped already (VmSize in /proc/self/status); nullopt when there is no limit.
std::optional<std::uint64_t> addressSpaceHeadroom() {
  rlimit limit{};
  if (getrlimit(RLIMIT_AS, &limit) != 0 || limit.rlim_cur == RLIM_INFINITY) return std::nullopt;
  const auto bound = static_cast<std::uint64_t>(limit.rlim_cur);
  const std::optional<std::uint64_t> mapped = procField("/proc/self/status", "VmSize:");
  if (!mapped) return bound;
  return bound > *mapped ? bound - *mapped : 0;
}

}  // namespace

std::optional<std::uint64_t> availableMemoryBytes() {
  std::optional<std::uint64_t> least;
  for (const std::optional<std::uint64_t> bound :
       {memAvailable(), cgroupHeadroom(), addressSpaceHeadroom()})
    if (bound && (!least || *bound < *least)) least = bound;
  return least;
}

std::string formatBytes(std::uint64_t bytes) {
  char text[32];
  const double b = static_cast<double>(bytes);
  if (b >= 1024.0 * 1024 * 1024)
    std::snprintf(text, sizeof text, "%.1f GiB", b / (1024.0 * 1024 * 1024));
  else if (b >= 1024.0 * 1024)
    std::snprintf(text, sizeof text, "%.0f MiB", b / (1024.0 * 1024));
  else if (b >= 1024.0)
    std::snprintf(text, sizeof text, "%.0f KiB", b / 1024.0);
  else
    std::snprintf(text, sizeof text, "%.0f bytes", b);
  return text;
}

}  // namespace srps::modeling
