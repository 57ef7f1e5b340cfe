// Object File Format (Geomview): an optional "[ST][C][N][4][n]OFF" keyword, the vertex, face
// and edge counts, one vertex per line, then one face per line as "n i0 ... i(n-1)". Anything
// after the numbers a line needs (texture coordinates, normals, colours) is ignored, as are
// '#' comments.

#include "modeling/geometry/detail/mesh_formats.hpp"
#include "modeling/geometry/detail/text_cursor.hpp"

#include <algorithm>
#include <cctype>
#include <cstdint>
#include <limits>

namespace srps::modeling::detail {
namespace {

using Scan = TextCursor::Scan;

struct OffLayout {
  bool homogeneous = false;    // "4OFF": x y z w, meaning (x/w, y/w, z/w)
  bool has_dimension = false;  // "nOFF": the dimension precedes the counts
};

OffLayout readKeyword(TextCursor& in) {
  OffLayout layout;
  // Some writers omit the keyword and start with the counts ("4OFF" is a keyword, though).
  const std::string_view first = in.peekToken();
  if (!first.ends_with("OFF") && std::isdigit(static_cast<unsigned char>(first.front()))) {
    return layout;
  }

  const std::string_view keyword = in.token();
  std::string_view rest = keyword;
  auto take = [&rest](std::string_view prefix) {
    if (!rest.starts_with(prefix)) return false;
    rest.remove_prefix(prefix.size());
    return true;
  };
  take("ST");
  take("C");
  take("N");
  layout.homogeneous = take("4");
  layout.has_dimension = take("n");
  if (rest != "OFF") {
    in.fail(cat("expected the OFF keyword but found ", TextCursor::quote(keyword)));
  }
  if (!in.atLineEnd() && std::isalpha(static_cast<unsigned char>(in.peek()))) {
    const std::string_view word = in.token();
    if (word == "BINARY") in.fail("binary OFF files are not supported");
    in.fail(cat("unexpected ", TextCursor::quote(word), " after ", TextCursor::quote(keyword)));
  }
  return layout;
}

int readCount(TextCursor& in, const char* what) {
  if (!in.skipToToken()) in.fail(cat("file ends before the ", what, " count"));
  std::int64_t value = 0;
  if (in.scanInt(value) != Scan::kOk) {
    in.fail(cat("expected the ", what, " count but found ", in.describeNext()));
  }
  if (value < 0 || value > std::numeric_limits<int>::max()) {
    in.fail(cat("invalid ", what, " count ", value));
  }
  return static_cast<int>(value);
}

}  // namespace

Mesh readOff(const std::string& path, std::string_view bytes) {
  TextCursor in(path, bytes, '#');
  if (!in.skipToToken()) in.fail("empty file");
  const OffLayout layout = readKeyword(in);
  if (layout.has_dimension) {
    const int dimension = readCount(in, "dimension");
    if (dimension != 3) {
      in.fail(
          cat("only 3-dimensional nOFF files are supported, this one has dimension ", dimension));
    }
  }
  const int vertex_count = readCount(in, "vertex");
  const int face_count = readCount(in, "face");
  in.skipLine();  // the edge count, which nothing uses

  Mesh mesh;
  // A count from a corrupt header must not allocate more than the file could hold.
  mesh.vertices.reserve(
      std::min<std::size_t>(static_cast<std::size_t>(vertex_count), bytes.size() / 6 + 1));
  const int coordinates = layout.homogeneous ? 4 : 3;
  for (int i = 0; i < vertex_count; ++i) {
    if (!in.skipToToken()) {
      in.fail(
          cat("file ends after ", i, " of the ", vertex_count, " vertices the header announces"));
    }
    double c[4] = {0.0, 0.0, 0.0, 1.0};
    for (int k = 0; k < coordinates; ++k) {
      switch (in.scanDouble(c[k])) {
        case Scan::kOk:
          break;
        case Scan::kEndOfLine:
          in.fail(cat("vertex ", i, " has ", k, " coordinates, expected ", coordinates));
        case Scan::kBad:
          in.fail(cat("vertex ", i, ": expected a number but found ", in.describeNext()));
      }
    }
    const Eigen::Vector3d p = Eigen::Vector3d(c[0], c[1], c[2]) / c[3];
    if (const std::string bad = coordinateDefect(p); !bad.empty()) {
      in.fail(cat("vertex ", i, " has ", bad));
    }
    mesh.vertices.push_back(p);
    in.skipLine();
  }

  // All vertices are known by now, so faces are triangulated as they come.
  mesh.triangles.reserve(
      std::min<std::size_t>(static_cast<std::size_t>(face_count), bytes.size() / 8 + 1));
  std::vector<int> corners;
  for (int f = 0; f < face_count; ++f) {
    if (!in.skipToToken()) {
      in.fail(cat("file ends after ", f, " of the ", face_count, " faces the header announces"));
    }
    std::int64_t n = 0;
    if (in.scanInt(n) != Scan::kOk) {
      in.fail(cat("face ", f, ": expected the number of vertices but found ", in.describeNext()));
    }
    if (n < 3) in.fail(cat("face ", f, " has ", n, " vertices; a face needs at least 3"));
    corners.clear();
    for (std::int64_t k = 0; k < n; ++k) {
      std::int64_t index = 0;
      switch (in.scanInt(index)) {
        case Scan::kOk:
          break;
        case Scan::kEndOfLine:
          in.fail(cat("face ", f, " announces ", n, " vertices but the line has ", k));
        case Scan::kBad:
          in.fail(cat("face ", f, ": expected a vertex index but found ", in.describeNext()));
      }
      if (index < 0 || index >= vertex_count) {
        in.fail(cat("face ", f, " refers to vertex ", index, " but the file has ", vertex_count,
                    " vertices"));
      }
      corners.push_back(static_cast<int>(index));
    }
    appendPolygon(mesh, corners);
    in.skipLine();  // per-face colour
  }
  return mesh;
}

}  // namespace srps::modeling::detail
