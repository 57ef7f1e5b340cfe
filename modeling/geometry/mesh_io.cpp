#include "modeling/geometry/mesh_io.hpp"

#include "modeling/atomic_file.hpp"
#include "modeling/input_file.hpp"

#include "modeling/geometry/detail/mesh_formats.hpp"
#include "modeling/geometry/detail/polygon_triangulation.hpp"
#include "modeling/geometry/detail/text_cursor.hpp"

#include <algorithm>
#include <atomic>
#include <bit>
#include <cctype>
#include <cerrno>
#include <charconv>
#include <cstdint>
#include <cstring>
#include <limits>
#include <memory>
#include <string>
#include <string_view>
#include <system_error>
#include <type_traits>

#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

namespace srps::modeling {

namespace detail {

void PolygonList::triangulateInto(Mesh& mesh) const {
  std::size_t triangles = 0;
  for (std::uint32_t n : sizes_) triangles += n - 2;
  mesh.triangles.reserve(mesh.triangles.size() + triangles);
  const int* corner = corners_.data();
  for (std::uint32_t n : sizes_) {
    appendPolygon(mesh, std::span<const int>(corner, n));
    corner += n;
  }
}

}  // namespace detail

namespace {
namespace fs = std::filesystem;
using detail::cat;

std::string lowerExtension(const fs::path& path) {
  std::string ext = path.extension().string();
  std::transform(ext.begin(), ext.end(), ext.begin(),
                 [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
  return ext;
}

std::string errnoText(int error) {
  return std::error_code(error, std::generic_category()).message();
}

// Closes the descriptor on every exit path, including exceptions.
class FileDescriptor {
 public:
  explicit FileDescriptor(int fd) : fd_(fd) {}
  FileDescriptor(const FileDescriptor&) = delete;
  FileDescriptor& operator=(const FileDescriptor&) = delete;
  ~FileDescriptor() {
    if (fd_ >= 0) ::close(fd_);
  }
  int get() const { return fd_; }
  // Reports the result of close(), which is where some file systems first report a failed write.
  int release() {
    const int result = ::close(fd_);
    fd_ = -1;
    return result;
  }

 private:
  int fd_;
};

// The whole file in one buffer, so that the parsers work on memory with no I/O in their loops.
// The buffer is left uninitialised: zeroing megabytes only to overwrite them costs as much as
// parsing a small mesh.
class FileBytes {
 public:
  FileBytes(const fs::path& path, const std::string& shown) {
    FileDescriptor file(::open(path.c_str(), O_RDONLY | O_CLOEXEC));
    if (file.get() < 0) throw MeshFileError(cat(shown, ": cannot open: ", errnoText(errno)));
    struct stat info {};
    if (::fstat(file.get(), &info) != 0) {
      throw MeshFileError(cat(shown, ": cannot read: ", errnoText(errno)));
    }
    if (S_ISDIR(info.st_mode)) throw MeshFileError(cat(shown, ": cannot read: is a directory"));

    // st_size is only a hint (0 for pipes and some special files), so read until end of file;
    // the extra byte lets a regular file's end be seen without growing the buffer.
    std::size_t capacity = static_cast<std::size_t>(std::max<off_t>(info.st_size, 0)) + 1;
    data_ = std::make_unique_for_overwrite<char[]>(capacity);
    for (;;) {
      if (size_ == capacity) {
        auto bigger = std::make_unique_for_overwrite<char[]>(2 * capacity);
        std::memcpy(bigger.get(), data_.get(), size_);
        data_ = std::move(bigger);
        capacity *= 2;
      }
      const ssize_t got = ::read(file.get(), data_.get() + size_, capacity - size_);
      if (got < 0) {
        if (errno == EINTR) continue;
        throw MeshFileError(cat(shown, ": cannot read: ", errnoText(errno)));
      }
      if (got == 0) break;
      size_ += static_cast<std::size_t>(got);
    }
  }

  std::string_view view() const { return {data_.get(), size_}; }

 private:
  std::unique_ptr<char[]> data_;
  std::size_t size_ = 0;
};

bool isBlankText(std::string_view bytes) {
  return std::all_of(bytes.begin(), bytes.end(),
                     [](unsigned char c) { return c == ' ' || (c >= '\t' && c <= '\r'); });
}

void checkSavable(const Mesh& mesh, const std::string& shown) {
  if (mesh.vertices.size() > static_cast<std::size_t>(std::numeric_limits<int>::max())) {
    throw MeshFileError(
        cat(shown, ": cannot save: ", mesh.vertices.size(), " vertices do not fit 32-bit indices"));
  }
  if (const std::string problem = meshDataProblem(mesh); !problem.empty())
    throw MeshFileError(cat(shown, ": cannot save: ", problem));
}

template <class T>
void putLittleEndian(char*& out, T value) {
  static_assert(sizeof(T) == 4 || sizeof(T) == 8);
  using Bits = std::conditional_t<sizeof(T) == 4, std::uint32_t, std::uint64_t>;
  auto bits = std::bit_cast<Bits>(value);
  if constexpr (std::endian::native == std::endian::big) {
    if constexpr (sizeof(T) == 4) {
      bits = __builtin_bswap32(bits);
    } else {
      bits = __builtin_bswap64(bits);
    }
  }
  std::memcpy(out, &bits, sizeof bits);
  out += sizeof bits;
}

std::string encodePly(const Mesh& mesh) {
  std::string data =
      cat("ply\nformat binary_little_endian 1.0\ncomment written by srps\n", "element vertex ",
          mesh.vertices.size(), "\nproperty double x\nproperty double y\nproperty double z\n",
          "element face ", mesh.triangles.size(),
          "\nproperty list uchar int vertex_indices\nend_header\n");
  const std::size_t header = data.size();
  data.resize(header + mesh.vertices.size() * 24 + mesh.triangles.size() * 13);
  char* out = data.data() + header;
  for (const Eigen::Vector3d& v : mesh.vertices) {
    for (int k = 0; k < 3; ++k) putLittleEndian(out, v[k]);
  }
  for (const Eigen::Vector3i& t : mesh.triangles) {
    *out++ = 3;
    for (int k = 0; k < 3; ++k) putLittleEndian(out, static_cast<std::int32_t>(t[k]));
  }
  return data;
}

std::string encodeObj(const Mesh& mesh) {
  std::string data = "# written by srps\n";
  // 17 significant digits make every double read back exactly.
  data.reserve(data.size() + mesh.vertices.size() * 75 + mesh.triangles.size() * 30);
  char line[128];
  for (const Eigen::Vector3d& v : mesh.vertices) {
    char* out = line;
    *out++ = 'v';
    for (int k = 0; k < 3; ++k) {
      *out++ = ' ';
      out = std::to_chars(out, line + sizeof line, v[k], std::chars_format::general, 17).ptr;
    }
    *out++ = '\n';
    data.append(line, out);
  }
  for (const Eigen::Vector3i& t : mesh.triangles) {
    char* out = line;
    *out++ = 'f';
    for (int k = 0; k < 3; ++k) {
      *out++ = ' ';
      out = std::to_chars(out, line + sizeof line, t[k] + 1).ptr;
    }
    *out++ = '\n';
    data.append(line, out);
  }
  return data;
}

}  // namespace

Mesh loadMesh(const std::filesystem::path& path) {
  const std::string shown = path.string();
  // A folder or a device is no mesh, and /dev/zero would be read without end; 512 MiB holds a
  // binary mesh of some 20 million triangles.
  if (auto problem = inputFileProblem(path, "mesh file", std::uintmax_t{512} << 20))
    throw MeshFileError(*problem);
  const std::string ext = lowerExtension(path);
  Mesh (*reader)(const std::string&, std::string_view) = nullptr;
  if (ext == ".off") {
    reader = detail::readOff;
  } else if (ext == ".ply") {
    reader = detail::readPly;
  } else if (ext == ".obj") {
    reader = detail::readObj;
  } else if (ext == ".stl") {
    reader = detail::readStl;
  } else {
    throw MeshFileError(
        cat(shown, ": unsupported mesh format '", ext, "'; expected .off, .ply, .obj or .stl"));
  }
  const FileBytes file(path, shown);
  const std::string_view bytes = file.view();
  if (isBlankText(bytes)) throw MeshFileError(cat(shown, ": empty file"));
  return reader(shown, bytes);
}

void saveMesh(const Mesh& mesh, const std::filesystem::path& path) {
  const std::string shown = path.string();
  const std::string ext = lowerExtension(path);
  if (ext != ".ply" && ext != ".obj") {
    throw MeshFileError(
        cat(shown, ": cannot save: unsupported mesh format '", ext, "'; expected .ply or .obj"));
  }
  checkSavable(mesh, shown);
  try {
    writeFileAtomically(path, ext == ".ply" ? encodePly(mesh) : encodeObj(mesh));
  } catch (const FileWriteError& e) {
    throw MeshFileError(e.what());
  }
}

}  // namespace srps::modeling
