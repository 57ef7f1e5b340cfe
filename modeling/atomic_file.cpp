#include "modeling/atomic_file.hpp"

#include <fstream>
#include <random>
#include <string>
#include <system_error>

#include <unistd.h>

namespace srps::modeling {

namespace fs = std::filesystem;

void writeFileAtomically(const fs::path& path, const std::function<void(std::ostream&)>& write) {
  const fs::path folder = path.has_parent_path() ? path.parent_path() : fs::path(".");
  std::error_code ec;
  if (!fs::is_directory(folder, ec))
    throw FileWriteError(path.string() + ": cannot write: folder " + folder.string() + " does not exist");
  // The process id and a random suffix keep concurrent writers of the same file apart.
  std::random_device entropy;
  std::string name = ".";
  name += path.filename().string();
  name += '.';
  name += std::to_string(::getpid());
  name += '.';
  name += std::to_string(entropy());
  name += ".tmp";
  const fs::path temp = folder / name;
  try {
    {
      std::ofstream out(temp, std::ios::binary | std::ios::trunc);
      if (!out) throw FileWriteError(path.string() + ": cannot create a temporary file in " + folder.string());
      write(out);
      out.flush();
      if (!out) throw FileWriteError(path.string() + ": write failed (disk full?)");
    }
    fs::rename(temp, path, ec);
    if (ec) throw FileWriteError(path.string() + ": cannot replace the file: " + ec.message());
  } catch (...) {
    fs::remove(temp, ec);
    throw;
  }
}

void writeFileAtomically(const fs::path& path, std::string_view content) {
  writeFileAtomically(path, [&](std::ostream& out) { out.write(content.data(), static_cast<std::streamsize>(content.size())); });
}

}  // namespace srps::modeling
