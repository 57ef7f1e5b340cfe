#include "modeling/atomic_file.hpp"

#include <atomic>
#include <cerrno>
#include <cstring>
#include <string>
#include <system_error>
#include <utility>
#include <vector>

#include <fcntl.h>
#include <unistd.h>

namespace srps::modeling {

namespace fs = std::filesystem;

namespace {

[[noreturn]] void fail(const fs::path& path, const std::string& why) {
  throw FileWriteError(path.string() + ": cannot write: " + why);
}

// The bytes in a fresh, synced file beside `path`; its name. Removes it again on failure.
fs::path stageFile(const fs::path& path, std::string_view content) {
  static std::atomic<unsigned> counter{0};
  const fs::path folder = path.parent_path().empty() ? fs::path(".") : path.parent_path();
  fs::path temp;
  int fd = -1;
  // O_EXCL with the pid and a counter keeps concurrent writers (threads or processes) apart.
  for (int attempt = 0; attempt < 100 && fd < 0; ++attempt) {
    std::string name = ".";
    name += path.filename().string();
    name += ".tmp-";
    name += std::to_string(::getpid());
    name += '-';
    name += std::to_string(counter.fetch_add(1));
    temp = folder / name;
    fd = ::open(temp.c_str(), O_WRONLY | O_CREAT | O_EXCL | O_CLOEXEC, 0666);
    if (fd < 0 && errno != EEXIST) break;
  }
  if (fd < 0) fail(path, std::strerror(errno));

  auto abandon = [&](const std::string& why) {
    ::close(fd);
    std::error_code ignored;
    fs::remove(temp, ignored);
    fail(path, why);
  };
  std::size_t written = 0;
  while (written < content.size()) {
    const ssize_t put = ::write(fd, content.data() + written, content.size() - written);
    if (put < 0) {
      if (errno == EINTR) continue;
      abandon(std::strerror(errno));
    }
    written += static_cast<std::size_t>(put);
  }
  // Without the sync a crash soon after the rename could leave an empty file under `path`.
  if (::fsync(fd) != 0) abandon(std::strerror(errno));
  if (::close(fd) != 0) {
    std::error_code ignored;
    fs::remove(temp, ignored);
    fail(path, std::strerror(errno));
  }
  return temp;
}

void moveIntoPlace(const fs::path& temp, const fs::path& path) {
  std::error_code ec;
  fs::rename(temp, path, ec);
  if (ec) {
    std::error_code ignored;
    fs::remove(temp, ignored);
    fail(path, ec.message());
  }
}

}  // namespace

void writeFileAtomically(const fs::path& path, std::string_view content) {
  moveIntoPlace(stageFile(path, content), path);
}

void writeFilesAtomically(const std::vector<std::pair<fs::path, std::string>>& files) {
  std::vector<fs::path> staged;
  try {
    for (const auto& [path, content] : files) staged.push_back(stageFile(path, content));
  } catch (const FileWriteError&) {
    for (const fs::path& temp : staged) {
      std::error_code ignored;
      fs::remove(temp, ignored);
    }
    throw;
  }
  for (std::size_t i = 0; i < files.size(); ++i) moveIntoPlace(staged[i], files[i].first);
}

}  // namespace srps::modeling
