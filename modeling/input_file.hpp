#pragma once

#include <cstdint>
#include <filesystem>
#include <optional>
#include <string>

namespace srps::modeling {

// Why a file cannot be read as one `what` ("program", "grasp file", ...), checked before reading:
// a folder or a device (/dev/zero) is none, and one larger than `max_bytes` is refused naming the
// bound, so that no reader reads without end. nullopt when it may be read (a file that does not
// exist is left to the reader's own message).
std::optional<std::string> inputFileProblem(const std::filesystem::path& path,
                                            const std::string& what, std::uintmax_t max_bytes);

}  // namespace srps::modeling
