// STL, ASCII ("solid ... facet normal ... outer loop vertex ... endloop endfacet ... endsolid")
// and binary (80-byte header, uint32 facet count, 50 bytes per facet). STL repeats every corner
// in every facet; corners with identical coordinates are merged so that a closed surface comes
// out as a connected shared-vertex mesh.

#include "modeling/geometry/detail/mesh_formats.hpp"
#include "modeling/geometry/detail/text_cursor.hpp"

#include <bit>
#include <cctype>
#include <cstdint>
#include <cstring>
#include <vector>

namespace srps::modeling::detail {
namespace {

using Eigen::Vector3d;
using Scan = TextCursor::Scan;

constexpr std::size_t kHeaderBytes = 84;
constexpr std::size_t kFacetBytes = 50;

// Open-addressing table from exact coordinates to vertex index. Exact equality is the point:
// STL writers print or store each shared corner identically, and merging nearby but different
// points would change the geometry.
class VertexWelder {
 public:
  VertexWelder(std::vector<Vector3d>& vertices, std::size_t expected) : vertices_(vertices) {
    std::size_t capacity = 64;
    while (capacity < 2 * expected) capacity *= 2;
    slots_.assign(capacity, -1);
  }

  int indexOf(Vector3d p) {
    p.array() += 0.0;  // -0.0 == 0.0, so both must land in the same slot
    if (2 * (vertices_.size() + 1) > slots_.size()) grow();
    const std::size_t mask = slots_.size() - 1;
    for (std::size_t slot = hash(p) & mask;; slot = (slot + 1) & mask) {
      const int index = slots_[slot];
      if (index < 0) {
        slots_[slot] = static_cast<int>(vertices_.size());
        vertices_.push_back(p);
        return slots_[slot];
      }
      if (vertices_[static_cast<std::size_t>(index)] == p) return index;
    }
  }

 private:
  static std::size_t hash(const Vector3d& p) {
    std::uint64_t h = std::bit_cast<std::uint64_t>(p.x());
    h = h * 0x9E3779B97F4A7C15ull ^ std::bit_cast<std::uint64_t>(p.y());
    h = h * 0x9E3779B97F4A7C15ull ^ std::bit_cast<std::uint64_t>(p.z());
    // Final avalanche so that the low bits used for the slot depend on every coordinate bit.
    h ^= h >> 31;
    h *= 0xBF58476D1CE4E5B9ull;
    h ^= h >> 29;
    return static_cast<std::size_t>(h);
  }

  void grow() {
    slots_.assign(slots_.size() * 2, -1);
    const std::size_t mask = slots_.size() - 1;
    for (std::size_t i = 0; i < vertices_.size(); ++i) {
      std::size_t slot = hash(vertices_[i]) & mask;
      while (slots_[slot] >= 0) slot = (slot + 1) & mask;
      slots_[slot] = static_cast<int>(i);
    }
  }

  std::vector<Vector3d>& vertices_;
  std::vector<int> slots_;
};

std::uint32_t loadLittle32(const char* p) {
  std::uint32_t bits;
  std::memcpy(&bits, p, sizeof bits);
  if constexpr (std::endian::native == std::endian::big) bits = __builtin_bswap32(bits);
  return bits;
}

Mesh readBinary(const std::string& path, std::string_view bytes, std::uint32_t count) {
  Mesh mesh;
  // A closed triangle mesh has about half as many vertices as triangles.
  VertexWelder welder(mesh.vertices, count / 2 + 16);
  mesh.triangles.reserve(count);
  for (std::size_t f = 0; f < count; ++f) {
    const std::size_t facet = kHeaderBytes + kFacetBytes * f;
    const char* corner = bytes.data() + facet + 12;  // past the normal, which is recomputed anyway
    int index[3];
    for (int k = 0; k < 3; ++k, corner += 12) {
      const Vector3d p(std::bit_cast<float>(loadLittle32(corner)),
                       std::bit_cast<float>(loadLittle32(corner + 4)),
                       std::bit_cast<float>(loadLittle32(corner + 8)));
      if (const std::string bad = coordinateDefect(p); !bad.empty()) {
        throwMeshError(cat(path, ": byte ", static_cast<std::size_t>(corner - bytes.data()),
                           ": facet ", f, " vertex ", k, " has ", bad));
      }
      index[k] = welder.indexOf(p);
    }
    mesh.triangles.emplace_back(index[0], index[1], index[2]);
  }
  return mesh;
}

bool equalsNoCase(std::string_view a, std::string_view b) {
  if (a.size() != b.size()) return false;
  for (std::size_t i = 0; i < a.size(); ++i) {
    if (std::tolower(static_cast<unsigned char>(a[i])) !=
        std::tolower(static_cast<unsigned char>(b[i]))) {
      return false;
    }
  }
  return true;
}

class AsciiStlReader {
 public:
  AsciiStlReader(const std::string& path, std::string_view bytes) : in_(path, bytes) {}

  Mesh read() {
    Mesh mesh;
    VertexWelder welder(mesh.vertices, 1024);
    std::vector<int> corners;
    expect("solid", "at the start of the file");
    in_.skipLine();  // the solid's name
    for (;;) {
      const std::string_view word = in_.nextToken();
      if (word.empty()) in_.fail("file ends without 'endsolid'");
      if (equalsNoCase(word, "facet")) {
        expect("normal", "after 'facet'");
        for (int k = 0; k < 3; ++k) number();  // recomputed from the corners where needed
        expect("outer", "after the facet normal");
        expect("loop", "after 'outer'");
        corners.clear();
        for (;;) {
          const std::string_view item = in_.nextToken();
          if (equalsNoCase(item, "endloop")) break;
          if (!equalsNoCase(item, "vertex")) unexpected("'vertex' or 'endloop'", item);
          Vector3d p;
          for (int k = 0; k < 3; ++k) p[k] = number();
          if (const std::string bad = coordinateDefect(p); !bad.empty()) {
            in_.fail(cat("facet ", facet_, " vertex ", corners.size(), " has ", bad));
          }
          corners.push_back(welder.indexOf(p));
        }
        if (corners.size() < 3) {
          in_.fail(cat("facet ", facet_, " has ", corners.size(), " vertices; a facet needs 3"));
        }
        expect("endfacet", "after 'endloop'");
        appendPolygon(mesh, corners);
        ++facet_;
      } else if (equalsNoCase(word, "endsolid")) {
        in_.skipLine();  // the name again
        // Some files hold several solids one after another.
        const std::string_view next = in_.nextToken();
        if (next.empty()) break;
        if (!equalsNoCase(next, "solid")) unexpected("'solid' or the end of the file", next);
        in_.skipLine();
      } else {
        unexpected("'facet' or 'endsolid'", word);
      }
    }
    return mesh;
  }

 private:
  [[noreturn]] void unexpected(std::string_view wanted, std::string_view found) {
    if (found.empty()) in_.fail(cat("file ends in facet ", facet_, " where ", wanted, " belongs"));
    in_.fail(cat("facet ", facet_, ": expected ", wanted, " but found ", TextCursor::quote(found)));
  }
  void expect(std::string_view word, std::string_view where) {
    const std::string_view found = in_.nextToken();
    if (!equalsNoCase(found, word)) {
      unexpected(cat('\'', word, "' ", where), found);
    }
  }
  double number() {
    if (!in_.skipToToken()) in_.fail(cat("file ends in facet ", facet_));
    double value = 0.0;
    if (in_.scanDouble(value) != Scan::kOk) {
      in_.fail(cat("facet ", facet_, ": expected a number but found ", in_.describeNext()));
    }
    return value;
  }

  TextCursor in_;
  std::size_t facet_ = 0;
};

// ASCII files start with "solid", but so do some binary ones (the header is free text), which is
// why the size check in readStl comes first. Text never contains NUL, while any binary file with
// fewer than 2^24 facets has one in its count field.
bool looksLikeAscii(std::string_view bytes) {
  std::size_t start = 0;
  while (start < bytes.size() && std::isspace(static_cast<unsigned char>(bytes[start]))) ++start;
  return bytes.size() - start >= 5 && equalsNoCase(bytes.substr(start, 5), "solid") &&
         bytes.find('\0') == std::string_view::npos;
}

}  // namespace

Mesh readStl(const std::string& path, std::string_view bytes) {
  const std::size_t size = bytes.size();
  std::uint32_t count = 0;
  std::uint64_t expected = 0;
  if (size >= kHeaderBytes) {
    count = loadLittle32(bytes.data() + 80);
    expected = kHeaderBytes + std::uint64_t{kFacetBytes} * count;
    if (expected == size) return readBinary(path, bytes, count);
  }
  if (looksLikeAscii(bytes)) return AsciiStlReader(path, bytes).read();
  if (size < kHeaderBytes) {
    throwMeshError(cat(path, ": truncated at byte ", size, ": a binary STL file needs ",
                       kHeaderBytes, " bytes for its header, file has ", size));
  }
  if (size < expected) {
    throwMeshError(cat(path, ": truncated at byte ", size, ": header announces ", count,
                       " facets (", expected, " bytes), file has ", size));
  }
  throwMeshError(cat(path, ": header announces ", count, " facets (", expected,
                     " bytes) but the file has ", size, " bytes"));
}

}  // namespace srps::modeling::detail
