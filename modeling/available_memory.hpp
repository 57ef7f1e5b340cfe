#pragma once

#include <cstdint>
#include <optional>
#include <string>

namespace srps::modeling {

// Memory a job of this process may still allocate: the kernel's estimate of what can be allocated
// without swapping (MemAvailable in /proc/meminfo), lowered to what the process's control group
// has left when it is limited (cgroup v2 memory.max − memory.current, or v1's limit_in_bytes −
// usage_in_bytes), as a container's limit ends a job with an out-of-memory kill long before the
// machine runs short, and to what an address-space limit (`ulimit -v`) leaves beside the process's
// mappings. nullopt where none is known (not Linux, /proc not mounted, no limit).
std::optional<std::uint64_t> availableMemoryBytes();

// "3.3 GiB", "512 MiB", "900 bytes": a byte count as a person reads it in a message.
std::string formatBytes(std::uint64_t bytes);

}  // namespace srps::modeling
