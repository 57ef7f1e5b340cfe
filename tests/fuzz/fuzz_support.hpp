#pragma once
// What the fuzz targets share. A target hands one input to one reader and accepts only two
// endings: a result, or the reader's documented error type. Anything else (a crash, another
// exception, a leak, a hang, memory past libFuzzer's limit) is a finding.
//
// Readers that take a path read the input from a scratch folder of the process's own.

#include <cstddef>
#include <cstdint>
#include <filesystem>
#include <string>
#include <string_view>
#include <vector>

namespace srps::fuzz {

inline std::string_view asText(const std::uint8_t* data, std::size_t size) {
  return {reinterpret_cast<const char*>(data), size};
}

// A folder made once per process under the temporary folder and removed at a normal exit.
const std::filesystem::path& scratchFolder();

// Writes `bytes` to scratchFolder()/relative (making its folders), replacing what was there.
std::filesystem::path writeScratchFile(const std::filesystem::path& relative,
                                       std::string_view bytes);

// The parts of an input that holds several files, separated by lines of "%%" (a seed is the
// files joined that way); always `count` parts, the missing ones empty.
std::vector<std::string_view> splitParts(std::string_view input, std::size_t count);

}  // namespace srps::fuzz
