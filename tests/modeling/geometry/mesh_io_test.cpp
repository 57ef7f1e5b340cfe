#include "modeling/geometry/mesh_io.hpp"

#include "modeling/geometry/detail/polygon_triangulation.hpp"
#include "tests/support/test_data.hpp"
#include "tests/support/thrown_message.hpp"

#include <gtest/gtest.h>
#include <Eigen/Geometry>

#include <algorithm>
#include <array>
#include <bit>
#include <charconv>
#include <cmath>
#include <cstdint>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <limits>
#include <numbers>
#include <string>
#include <string_view>
#include <vector>

namespace {

namespace fs = std::filesystem;
using Eigen::Vector3d;
using Eigen::Vector3i;
using srps::modeling::loadMesh;
using srps::modeling::Mesh;
using srps::modeling::MeshFileError;
using srps::modeling::saveMesh;

// ---------------------------------------------------------------------------------------------
// Helpers

// Little- or big-endian byte strings for the binary formats, assembled value by value.
class Bytes {
 public:
  Bytes& text(std::string_view s) {
    data_.append(s);
    return *this;
  }
  template <class T>
  Bytes& put(T value, bool big_endian = false) {
    char raw[sizeof(T)];
    std::memcpy(raw, &value, sizeof(T));
    if (big_endian != (std::endian::native == std::endian::big)) std::reverse(raw, raw + sizeof(T));
    data_.append(raw, sizeof(T));
    return *this;
  }
  Bytes& zeros(std::size_t n) {
    data_.append(n, '\0');
    return *this;
  }
  const std::string& str() const { return data_; }

 private:
  std::string data_;
};

class MeshIoTest : public ::testing::Test {
 protected:
  void SetUp() override {
    const auto* info = ::testing::UnitTest::GetInstance()->current_test_info();
    dir_ = srps::test::scratchDir(std::string("mesh_io-") + info->name());
  }
  void TearDown() override {
    std::error_code ignored;
    fs::remove_all(dir_, ignored);
  }

  fs::path write(const std::string& name, std::string_view bytes) const {
    const fs::path path = dir_ / name;
    std::ofstream out(path, std::ios::binary);
    out.write(bytes.data(), static_cast<std::streamsize>(bytes.size()));
    EXPECT_TRUE(out.good()) << path;
    return path;
  }

  std::vector<std::string> entries() const {
    std::vector<std::string> names;
    for (const auto& entry : fs::directory_iterator(dir_)) names.push_back(entry.path().filename());
    std::sort(names.begin(), names.end());
    return names;
  }

  fs::path dir_;
};

// The message of the MeshFileError that loading `path` throws; checks that it names the file.
std::string loadError(const fs::path& path) {
  const std::string what = srps::test::thrownMessage<MeshFileError>([&] { loadMesh(path); });
  EXPECT_NE(what.find(path.string()), std::string::npos) << "message lacks the path: " << what;
  return what;
}

#define EXPECT_CONTAINS(text, part)                          \
  EXPECT_NE(std::string(text).find(part), std::string::npos) \
      << "\"" << (text) << "\" lacks \"" << (part) << "\""

double totalArea(const Mesh& mesh) {
  double area = 0.0;
  for (std::size_t t = 0; t < mesh.triangleCount(); ++t) area += 0.5 * mesh.areaNormal(t).norm();
  return area;
}

double tetrahedraVolume(const Mesh& mesh) {
  double volume = 0.0;
  for (std::size_t t = 0; t < mesh.triangleCount(); ++t) {
    volume += mesh.corner(t, 0).dot(mesh.corner(t, 1).cross(mesh.corner(t, 2))) / 6.0;
  }
  return volume;
}

// Every undirected edge of a closed manifold mesh borders exactly two triangles, once each way.
bool isClosedAndConsistentlyWound(const Mesh& mesh) {
  std::vector<std::pair<int, int>> directed;
  for (const Vector3i& t : mesh.triangles) {
    for (int k = 0; k < 3; ++k) directed.emplace_back(t[k], t[(k + 1) % 3]);
  }
  std::sort(directed.begin(), directed.end());
  if (std::adjacent_find(directed.begin(), directed.end()) != directed.end()) return false;
  return std::all_of(directed.begin(), directed.end(), [&](const auto& e) {
    return std::binary_search(directed.begin(), directed.end(), std::pair(e.second, e.first));
  });
}

// Unit cube: corner x + 2y + 4z, faces as outward counter-clockwise quads.
Vector3d cubeCorner(int i) { return Vector3d(i & 1, (i >> 1) & 1, (i >> 2) & 1); }
constexpr std::array<std::array<int, 4>, 6> kCubeQuads = {{
    {0, 2, 3, 1},  // z = 0
    {4, 5, 7, 6},  // z = 1
    {0, 1, 5, 4},  // y = 0
    {2, 6, 7, 3},  // y = 1
    {0, 4, 6, 2},  // x = 0
    {1, 3, 7, 5},  // x = 1
}};

std::string cubeOff() {
  std::string text = "OFF\n8 6 12\n";
  for (int i = 0; i < 8; ++i) {
    const Vector3d c = cubeCorner(i);
    text += std::to_string(int(c.x())) + " " + std::to_string(int(c.y())) + " " +
            std::to_string(int(c.z())) + "\n";
  }
  for (const auto& q : kCubeQuads) {
    text += "4 " + std::to_string(q[0]) + " " + std::to_string(q[1]) + " " + std::to_string(q[2]) +
            " " + std::to_string(q[3]) + "\n";
  }
  return text;
}

using Facet = std::array<Vector3d, 3>;

std::vector<Facet> cubeFacets() {
  std::vector<Facet> facets;
  for (const auto& q : kCubeQuads) {
    facets.push_back({cubeCorner(q[0]), cubeCorner(q[1]), cubeCorner(q[2])});
    facets.push_back({cubeCorner(q[0]), cubeCorner(q[2]), cubeCorner(q[3])});
  }
  return facets;
}

std::string binaryStl(std::string_view header, const std::vector<Facet>& facets) {
  Bytes bytes;
  std::string padded(header);
  padded.resize(80, ' ');
  bytes.text(padded).put(static_cast<std::uint32_t>(facets.size()));
  for (const Facet& f : facets) {
    const Vector3d n = (f[1] - f[0]).cross(f[2] - f[0]).normalized();
    for (int k = 0; k < 3; ++k) bytes.put(static_cast<float>(n[k]));
    for (const Vector3d& p : f) {
      for (int k = 0; k < 3; ++k) bytes.put(static_cast<float>(p[k]));
    }
    bytes.put(std::uint16_t{0});
  }
  return bytes.str();
}

// The L-shaped hexagon (area 3), listed counter-clockwise from (2, 1) so that a fan from the
// first corner would cover the notch: only a real non-convex triangulation gets it right.
const std::vector<Vector3d> kLShape = {{2, 1, 0}, {1, 1, 0}, {1, 2, 0},
                                       {0, 2, 0}, {0, 0, 0}, {2, 0, 0}};

bool insideLShape(const Vector3d& p) {
  const bool in_square = p.x() > 0 && p.x() < 2 && p.y() > 0 && p.y() < 2;
  return in_square && !(p.x() > 1 && p.y() > 1);
}

// ---------------------------------------------------------------------------------------------
// Polygon triangulation

TEST(PolygonTriangulation, TriangleAndConvexPolygonPassAsFan) {
  const std::vector<Vector3d> vertices = {
      {0, 0, 0}, {1, 0, 0}, {1.5, 1, 0}, {0.5, 1.8, 0}, {-0.5, 1, 0}};
  std::vector<Vector3i> out;
  const std::vector<int> triangle = {2, 0, 1};
  srps::modeling::triangulatePolygon(vertices, triangle, out);
  ASSERT_EQ(out.size(), 1u);
  EXPECT_EQ(out[0], Vector3i(2, 0, 1));

  out.clear();
  const std::vector<int> pentagon = {0, 1, 2, 3, 4};
  srps::modeling::triangulatePolygon(vertices, pentagon, out);
  ASSERT_EQ(out.size(), 3u);
  EXPECT_EQ(out[0], Vector3i(0, 1, 2));
  EXPECT_EQ(out[1], Vector3i(0, 2, 3));
  EXPECT_EQ(out[2], Vector3i(0, 3, 4));
}

// Checks that `out` tiles the L-shape, each triangle wound like the polygon (about `normal`).
void expectTilesLShape(const std::vector<Vector3d>& vertices, const std::vector<Vector3i>& out,
                       const Vector3d& normal, const Eigen::Matrix3d& to_plane) {
  ASSERT_EQ(out.size(), 4u);
  double area = 0.0;
  for (const Vector3i& t : out) {
    const Vector3d a = vertices[t[0]], b = vertices[t[1]], c = vertices[t[2]];
    const Vector3d n = (b - a).cross(c - a);
    EXPECT_GT(n.dot(normal), 1e-9) << "triangle " << t.transpose() << " is flipped or degenerate";
    area += 0.5 * n.norm();
    EXPECT_TRUE(insideLShape(to_plane * ((a + b + c) / 3.0)))
        << "triangle " << t.transpose() << " leaves the polygon";
  }
  EXPECT_NEAR(area, 3.0, 1e-12);
}

TEST(PolygonTriangulation, NonConvexLShapeIsEarClippedKeepingWinding) {
  std::vector<int> ccw = {0, 1, 2, 3, 4, 5};
  std::vector<Vector3i> out;
  srps::modeling::triangulatePolygon(kLShape, ccw, out);
  expectTilesLShape(kLShape, out, Vector3d::UnitZ(), Eigen::Matrix3d::Identity());

  // The same polygon clockwise must give clockwise triangles.
  std::vector<int> cw(ccw.rbegin(), ccw.rend());
  out.clear();
  srps::modeling::triangulatePolygon(kLShape, cw, out);
  expectTilesLShape(kLShape, out, -Vector3d::UnitZ(), Eigen::Matrix3d::Identity());
}

TEST(PolygonTriangulation, TiltedNonConvexPolygonFarFromOrigin) {
  const Eigen::Matrix3d rotation =
      Eigen::AngleAxisd(0.7, Vector3d(1, 2, 3).normalized()).toRotationMatrix();
  const Vector3d offset(1000, -2000, 500);
  std::vector<Vector3d> moved;
  for (const Vector3d& p : kLShape) moved.push_back(rotation * p + offset);
  std::vector<Vector3i> out;
  srps::modeling::triangulatePolygon(moved, std::vector<int>{0, 1, 2, 3, 4, 5}, out);
  ASSERT_EQ(out.size(), 4u);
  double area = 0.0;
  for (const Vector3i& t : out) {
    const Vector3d n = (moved[t[1]] - moved[t[0]]).cross(moved[t[2]] - moved[t[0]]);
    EXPECT_GT(n.dot(rotation * Vector3d::UnitZ()), 1e-9);
    area += 0.5 * n.norm();
    const Vector3d centroid = (moved[t[0]] + moved[t[1]] + moved[t[2]]) / 3.0;
    EXPECT_TRUE(insideLShape(rotation.transpose() * (centroid - offset)));
  }
  EXPECT_NEAR(area, 3.0, 1e-9);
}

TEST(PolygonTriangulation, CombWithSeveralNotches) {
  // A comb with three teeth pointing up: area = 3 * 1 (base) + 2 * ... computed by shoelace.
  const std::vector<Vector3d> comb = {{0, 0, 0}, {5, 0, 0}, {5, 2, 0}, {4, 2, 0},
                                      {4, 1, 0}, {3, 1, 0}, {3, 2, 0}, {2, 2, 0},
                                      {2, 1, 0}, {1, 1, 0}, {1, 2, 0}, {0, 2, 0}};
  double shoelace = 0.0;
  for (std::size_t i = 0; i < comb.size(); ++i) {
    const Vector3d& a = comb[i];
    const Vector3d& b = comb[(i + 1) % comb.size()];
    shoelace += 0.5 * (a.x() * b.y() - b.x() * a.y());
  }
  std::vector<int> corners(comb.size());
  for (std::size_t i = 0; i < corners.size(); ++i) corners[i] = static_cast<int>(i);
  std::vector<Vector3i> out;
  srps::modeling::triangulatePolygon(comb, corners, out);
  ASSERT_EQ(out.size(), comb.size() - 2);
  double area = 0.0;
  for (const Vector3i& t : out) {
    const double z = (comb[t[1]] - comb[t[0]]).cross(comb[t[2]] - comb[t[0]]).z();
    EXPECT_GT(z, 0.0);
    area += 0.5 * z;
  }
  EXPECT_NEAR(area, shoelace, 1e-12);
  EXPECT_NEAR(shoelace, 8.0, 1e-12);
}

// ---------------------------------------------------------------------------------------------
// OFF

TEST_F(MeshIoTest, OffWithCommentsBlankLinesAndColours) {
  const fs::path path = write("colours.off",
                              "# made by hand\n"
                              "OFF\n"
                              "# counts next\n"
                              "4 2 0\n"
                              "\n"
                              "0 0 0\n"
                              "1 0 0   # trailing comment\n"
                              "1 1 0 0.5 0.5 0.5 1\n"
                              "0 1 0\n"
                              "3 0 1 2 255 0 0\n"
                              "3\t0 2 3\r\n");
  const Mesh mesh = loadMesh(path);
  ASSERT_EQ(mesh.vertexCount(), 4u);
  ASSERT_EQ(mesh.triangleCount(), 2u);
  EXPECT_EQ(mesh.vertices[2], Vector3d(1, 1, 0));
  EXPECT_EQ(mesh.triangles[0], Vector3i(0, 1, 2));
  EXPECT_EQ(mesh.triangles[1], Vector3i(0, 2, 3));
}

TEST_F(MeshIoTest, OffVariantsAndNumberForms) {
  const Mesh counts_on_keyword_line =
      loadMesh(write("a.off", "OFF 3 1 0\n+1.5 -2e-3 .25\n1 0 0\n0 1 0\n3 0 1 2\n"));
  ASSERT_EQ(counts_on_keyword_line.vertexCount(), 3u);
  EXPECT_EQ(counts_on_keyword_line.vertices[0], Vector3d(1.5, -2e-3, 0.25));

  const Mesh coff = loadMesh(write("b.off",
                                   "COFF\n3 1 0\n0 0 0 255 0 0 255\n1 0 0 0 255 0 255\n"
                                   "0 1 0 0 0 255 255\n3 0 1 2 10 20 30\n"));
  EXPECT_EQ(coff.vertices[1], Vector3d(1, 0, 0));
  EXPECT_EQ(coff.triangleCount(), 1u);

  const Mesh noff =
      loadMesh(write("c.off", "NOFF\n3 1\n0 0 0 0 0 1\n2 0 0 0 0 1\n0 2 0 0 0 1\n3 0 1 2\n"));
  EXPECT_EQ(noff.vertices[2], Vector3d(0, 2, 0));

  const Mesh stoff = loadMesh(
      write("d.off", "STOFF\n3 1 0\n0 0 0 0.1 0.2\n1 0 0 0.3 0.4\n0 1 0 0.5 0.6\n3 2 1 0\n"));
  EXPECT_EQ(stoff.triangles[0], Vector3i(2, 1, 0));

  const Mesh homogeneous =
      loadMesh(write("e.off", "4OFF\n3 1 0\n2 4 6 2\n1 0 0 1\n0 1 0 1\n3 0 1 2\n"));
  EXPECT_EQ(homogeneous.vertices[0], Vector3d(1, 2, 3));

  const Mesh no_keyword = loadMesh(write("f.off", "3 1 0\n0 0 0\n1 0 0\n0 1 0\n3 0 1 2\n"));
  EXPECT_EQ(no_keyword.triangleCount(), 1u);

  const Mesh upper_case_extension =
      loadMesh(write("G.OFF", "OFF\n3 1 0\n0 0 0\n1 0 0\n0 1 0\n3 0 1 2\n"));
  EXPECT_EQ(upper_case_extension.triangleCount(), 1u);
}

TEST_F(MeshIoTest, OffQuadCubeIsTriangulatedOutward) {
  const Mesh mesh = loadMesh(write("cube.off", cubeOff()));
  ASSERT_EQ(mesh.vertexCount(), 8u);
  ASSERT_EQ(mesh.triangleCount(), 12u);
  EXPECT_NEAR(totalArea(mesh), 6.0, 1e-12);
  EXPECT_NEAR(tetrahedraVolume(mesh), 1.0, 1e-12);
  EXPECT_TRUE(isClosedAndConsistentlyWound(mesh));
}

TEST_F(MeshIoTest, OffNonConvexHexagonKeepsAreaAndWinding) {
  std::string text = "OFF\n6 1 0\n";
  for (const Vector3d& p : kLShape) {
    text += std::to_string(int(p.x())) + " " + std::to_string(int(p.y())) + " 0\n";
  }
  text += "6 0 1 2 3 4 5\n";
  const Mesh mesh = loadMesh(write("l.off", text));
  ASSERT_EQ(mesh.vertexCount(), 6u);
  expectTilesLShape(mesh.vertices, mesh.triangles, Vector3d::UnitZ(), Eigen::Matrix3d::Identity());
}

TEST_F(MeshIoTest, OffErrorsNameFileLineAndElement) {
  // Fewer faces than the header says.
  std::string msg = loadError(write("short.off", "OFF\n3 2 0\n0 0 0\n1 0 0\n0 1 0\n3 0 1 2\n"));
  EXPECT_CONTAINS(msg, "short.off:");
  EXPECT_CONTAINS(msg, "1 of the 2 faces");

  msg = loadError(write("fewverts.off", "OFF\n3 1 0\n0 0 0\n1 0 0\n"));
  EXPECT_CONTAINS(msg, "2 of the 3 vertices");

  msg = loadError(write("range.off", "OFF\n3 2 0\n0 0 0\n1 0 0\n0 1 0\n3 0 1 2\n3 0 1 7\n"));
  EXPECT_CONTAINS(msg, "range.off:7: face 1 refers to vertex 7 but the file has 3 vertices");

  msg = loadError(write("negative.off", "OFF\n3 1 0\n0 0 0\n1 0 0\n0 1 0\n3 0 -1 2\n"));
  EXPECT_CONTAINS(msg, ":6: face 0 refers to vertex -1");

  msg = loadError(write("two.off", "OFF\n3 1 0\n0 0 0\n1 0 0\n0 1 0\n2 0 1\n"));
  EXPECT_CONTAINS(msg, "two.off:6: face 0 has 2 vertices; a face needs at least 3");

  msg = loadError(write("missing.off", "OFF\n3 1 0\n0 0 0\n1 0 0\n0 1 0\n4 0 1 2\n"));
  EXPECT_CONTAINS(msg, ":6: face 0 announces 4 vertices but the line has 3");

  msg = loadError(write("garbage.off", "OFF\n3 1 0\n0 0 0\n1 abc 0\n0 1 0\n3 0 1 2\n"));
  EXPECT_CONTAINS(msg, "garbage.off:4: vertex 1: expected a number but found 'abc'");

  msg = loadError(write("glued.off", "OFF\n3 1 0\n0 0 0\n1 0 0\n0 1 0\n3 0 1x 2\n"));
  EXPECT_CONTAINS(msg, ":6: face 0: expected a vertex index but found '1x'");

  msg = loadError(write("coords.off", "OFF\n3 1 0\n0 0 0\n1 0\n0 1 0\n3 0 1 2\n"));
  EXPECT_CONTAINS(msg, ":4: vertex 1 has 2 coordinates, expected 3");

  msg = loadError(write("nan.off", "OFF\n3 1 0\n0 0 0\n1 0 0\n0 nan 0\n3 0 1 2\n"));
  EXPECT_CONTAINS(msg, "nan.off:5: vertex 2 has a non-finite coordinate (nan)");

  msg = loadError(write("inf.off", "OFF\n3 1 0\n-inf 0 0\n1 0 0\n0 1 0\n3 0 1 2\n"));
  EXPECT_CONTAINS(msg, ":3: vertex 0 has a non-finite coordinate (-inf)");

  msg = loadError(write("overflow.off", "OFF\n3 1 0\n0 0 0\n1e999 0 0\n0 1 0\n3 0 1 2\n"));
  EXPECT_CONTAINS(msg, ":4: vertex 1 has a non-finite coordinate (inf)");

  // Finite, but beyond where the ray caster can trace from (found by the mesh fuzzers: inside
  // srps mesh-info the caster threw an undocumented error at 4e38, Embree aborted at 1e20).
  msg = loadError(write("beyond_float.off", "OFF\n3 1 0\n0 0 0\n0 -4e38 0\n0 1 0\n3 0 1 2\n"));
  EXPECT_CONTAINS(msg, ":4: vertex 1 has a coordinate beyond 1e+18 in magnitude (-4e+38)");
  msg = loadError(write("beyond_rays.off", "OFF\n3 1 0\n0 0 0\n0 0 2e18\n0 1 0\n3 0 1 2\n"));
  EXPECT_CONTAINS(msg, ":4: vertex 1 has a coordinate beyond 1e+18 in magnitude (2e+18)");

  msg = loadError(write("header.off", "OFX\n3 1 0\n"));
  EXPECT_CONTAINS(msg, "header.off:1: expected the OFF keyword but found 'OFX'");

  msg = loadError(write("counts.off", "OFF\nthree 1 0\n"));
  EXPECT_CONTAINS(msg, "counts.off:2: expected the vertex count but found 'three'");

  msg = loadError(write("binary.off", "OFF BINARY\n"));
  EXPECT_CONTAINS(msg, "binary OFF");

  // Underflow is not an error: the value rounds to zero.
  const Mesh tiny = loadMesh(write("tiny.off", "OFF\n3 1 0\n1e-999 0 0\n1 0 0\n0 1 0\n3 0 1 2\n"));
  EXPECT_EQ(tiny.vertices[0].x(), 0.0);
}

// ---------------------------------------------------------------------------------------------
// PLY

// One value of a PLY body; `last` ends an element instance (a line break in ASCII).
struct PlyValue {
  std::string type;
  double value;
  bool last = false;
};

std::string plyFile(std::string_view format, std::string_view header_body,
                    const std::vector<PlyValue>& values) {
  Bytes bytes;
  bytes.text("ply\nformat ").text(format).text(" 1.0\n").text(header_body).text("end_header\n");
  const bool ascii = format == "ascii";
  const bool big = format == "binary_big_endian";
  bool line_start = true;
  for (const PlyValue& v : values) {
    if (ascii) {
      char buffer[64];
      const bool is_float =
          v.type == "float" || v.type == "float32" || v.type == "double" || v.type == "float64";
      char* end = is_float
                      ? std::to_chars(buffer, buffer + 64, v.value).ptr
                      : std::to_chars(buffer, buffer + 64, static_cast<long long>(v.value)).ptr;
      if (!line_start) bytes.text(" ");
      bytes.text(std::string_view(buffer, static_cast<std::size_t>(end - buffer)));
      if (v.last) bytes.text("\n");
      line_start = v.last;
      continue;
    }
    const std::string& t = v.type;
    if (t == "char" || t == "int8")
      bytes.put(static_cast<std::int8_t>(v.value), big);
    else if (t == "uchar" || t == "uint8")
      bytes.put(static_cast<std::uint8_t>(v.value), big);
    else if (t == "short" || t == "int16")
      bytes.put(static_cast<std::int16_t>(v.value), big);
    else if (t == "ushort" || t == "uint16")
      bytes.put(static_cast<std::uint16_t>(v.value), big);
    else if (t == "int" || t == "int32")
      bytes.put(static_cast<std::int32_t>(v.value), big);
    else if (t == "uint" || t == "uint32")
      bytes.put(static_cast<std::uint32_t>(v.value), big);
    else if (t == "float" || t == "float32")
      bytes.put(static_cast<float>(v.value), big);
    else if (t == "double" || t == "float64")
      bytes.put(v.value, big);
    else
      ADD_FAILURE() << "bad type in test: " << t;
  }
  return bytes.str();
}

// Elements before and after the vertices, extra scalar and list properties of many types.
constexpr std::string_view kRichHeader =
    "comment made by hand\n"
    "obj_info not a scan\n"
    "element material 2\n"
    "property uchar red\n"
    "property list uchar float coefficients\n"
    "element vertex 5\n"
    "property float nx\n"
    "property double x\n"
    "property short y\n"
    "property float32 z\n"
    "property uint8 red\n"
    "property list uchar int neighbours\n"
    "property ushort flags\n"
    "element face 2\n"
    "property char kind\n"
    "property list uchar int vertex_indices\n"
    "property list uint8 float texcoord\n"
    "property uint32 id\n"
    "element edge 1\n"
    "property int vertex1\n"
    "property int32 vertex2\n";

const std::vector<Vector3d> kRichVertices = {
    {0.125, 0, 0}, {2, 0, 0.5}, {2, 2, 0.25}, {0, 2, -1.5}, {1, 3, 0}};

std::vector<PlyValue> richBody() {
  std::vector<PlyValue> v;
  for (int m = 0; m < 2; ++m) {
    v.insert(v.end(), {{"uchar", 200.0 + m}, {"uchar", 2}, {"float", 0.5}, {"float", 0.25, true}});
  }
  for (const Vector3d& p : kRichVertices) {
    v.insert(v.end(), {{"float", -0.5},
                       {"double", p.x()},
                       {"short", p.y()},
                       {"float32", p.z()},
                       {"uint8", 255},
                       {"uchar", 2},
                       {"int", 1},
                       {"int", 3},
                       {"ushort", 65535, true}});
  }
  v.insert(v.end(), {{"char", -3},
                     {"uchar", 4},
                     {"int", 0},
                     {"int", 1},
                     {"int", 2},
                     {"int", 3},
                     {"uint8", 2},
                     {"float", 0.5},
                     {"float", 1},
                     {"uint32", 4000000000.0, true}});
  v.insert(v.end(), {{"char", 7},
                     {"uchar", 3},
                     {"int", 3},
                     {"int", 2},
                     {"int", 4},
                     {"uint8", 0},
                     {"uint32", 1, true}});
  v.insert(v.end(), {{"int", 0}, {"int32", 1, true}});
  return v;
}

TEST_F(MeshIoTest, PlyAllThreeEncodingsWithExtraElementsAndProperties) {
  for (std::string format : {"ascii", "binary_little_endian", "binary_big_endian"}) {
    SCOPED_TRACE(format);
    const Mesh mesh = loadMesh(write(format + ".ply", plyFile(format, kRichHeader, richBody())));
    ASSERT_EQ(mesh.vertexCount(), 5u);
    ASSERT_EQ(mesh.triangleCount(), 3u);
    for (std::size_t i = 0; i < kRichVertices.size(); ++i)
      EXPECT_EQ(mesh.vertices[i], kRichVertices[i]);
    EXPECT_EQ(mesh.triangles[0], Vector3i(0, 1, 2));
    EXPECT_EQ(mesh.triangles[1], Vector3i(0, 2, 3));
    EXPECT_EQ(mesh.triangles[2], Vector3i(3, 2, 4));
  }
}

TEST_F(MeshIoTest, PlyFacesBeforeVerticesWithVertexIndexName) {
  const std::string header =
      "element face 1\n"
      "property list ushort uint vertex_index\n"
      "element vertex 4\n"
      "property int8 x\n"
      "property uint16 y\n"
      "property float64 z\n";
  std::vector<PlyValue> body = {
      {"ushort", 4}, {"uint", 0}, {"uint", 1}, {"uint", 2}, {"uint", 3, true}};
  for (const Vector3d& p :
       {Vector3d(-1, 0, 0), Vector3d(1, 0, 0), Vector3d(1, 1, 0), Vector3d(-1, 1, 0)}) {
    body.insert(body.end(), {{"int8", p.x()}, {"uint16", p.y()}, {"float64", p.z(), true}});
  }
  for (std::string format : {"ascii", "binary_big_endian"}) {
    const Mesh mesh = loadMesh(write(format + ".ply", plyFile(format, header, body)));
    ASSERT_EQ(mesh.vertexCount(), 4u);
    ASSERT_EQ(mesh.triangleCount(), 2u);
    EXPECT_EQ(mesh.vertices[0], Vector3d(-1, 0, 0));
    EXPECT_NEAR(totalArea(mesh), 2.0, 1e-15);
  }
}

constexpr std::string_view kSimplePlyHeader =
    "element vertex 4\n"
    "property float x\n"
    "property float y\n"
    "property float z\n"
    "element face 1\n"
    "property list uchar int vertex_indices\n";

std::string simpleAsciiPly(std::string_view vertex_lines, std::string_view face_lines) {
  return std::string("ply\nformat ascii 1.0\n") + std::string(kSimplePlyHeader) + "end_header\n" +
         std::string(vertex_lines) + std::string(face_lines);
}

TEST_F(MeshIoTest, PlyErrorsNameFileLineOrByteAndElement) {
  const std::string good_vertices = "0 0 0\n1 0 0\n1 1 0\n0 1 0\n";
  // Header lines 1..9, vertices on lines 10..13, the face on 14.
  std::string msg =
      loadError(write("nan.ply", simpleAsciiPly("0 0 0\n1 0 0\n1 1 0\n0 nan 0\n", "3 0 1 2\n")));
  EXPECT_CONTAINS(msg, "nan.ply:13: vertex 3 has a non-finite coordinate (nan)");

  // An element of no properties takes no bytes: its count cannot be checked against the file, and
  // the reader skipped 2e13 of them (found by the PLY fuzzer as a timeout).
  msg = loadError(write("empty_element.ply",
                        "ply\nformat ascii 1.0\nelement ex 20016004989434\nelement vertex 0\n"
                        "property float x\nend_header\n"));
  EXPECT_CONTAINS(msg,
                  "empty_element.ply:3: element 'ex' has 20016004989434 entries but no properties");

  msg = loadError(write("inf.ply", simpleAsciiPly("0 0 0\ninf 0 0\n1 1 0\n0 1 0\n", "3 0 1 2\n")));
  EXPECT_CONTAINS(msg, "inf.ply:11: vertex 1 has a non-finite coordinate (inf)");

  msg = loadError(write("range.ply", simpleAsciiPly(good_vertices, "3 0 1 4\n")));
  EXPECT_CONTAINS(msg, "range.ply:14: face 0 refers to vertex 4 but the file has 4 vertices");

  msg = loadError(write("two.ply", simpleAsciiPly(good_vertices, "2 0 1\n")));
  EXPECT_CONTAINS(msg, "two.ply:14: face 0 has 2 vertices; a face needs at least 3");

  msg =
      loadError(write("garbage.ply", simpleAsciiPly("0 0 0\n1 0 0\n1 x 0\n0 1 0\n", "3 0 1 2\n")));
  EXPECT_CONTAINS(msg, "garbage.ply:12: vertex 2: expected a number but found 'x'");

  msg = loadError(write("short.ply", simpleAsciiPly(good_vertices, "3 0 1\n")));
  EXPECT_CONTAINS(msg, "short.ply:15: file ends in face 0; the header announces 1");

  msg = loadError(write("novertex.ply",
                        "ply\nformat ascii 1.0\nelement face 0\n"
                        "property list uchar int vertex_indices\nend_header\n"));
  EXPECT_CONTAINS(msg, "novertex.ply: the PLY header has no vertex element");

  msg = loadError(write("noz.ply",
                        "ply\nformat ascii 1.0\nelement vertex 1\nproperty float x\n"
                        "property float y\nend_header\n0 0\n"));
  EXPECT_CONTAINS(msg, "noz.ply:3: the vertex element has no 'z' property");

  msg = loadError(write("nolist.ply",
                        "ply\nformat ascii 1.0\nelement vertex 0\nproperty float x\n"
                        "property float y\nproperty float z\nelement face 0\n"
                        "property int flags\nend_header\n"));
  EXPECT_CONTAINS(msg, "nolist.ply:7: the face element has no 'vertex_indices' list");

  msg = loadError(write("type.ply", "ply\nformat ascii 1.0\nelement vertex 0\nproperty real x\n"));
  EXPECT_CONTAINS(msg, "type.ply:4: unknown property type 'real'");

  msg = loadError(write("noend.ply", "ply\nformat ascii 1.0\nelement vertex 0\n"));
  EXPECT_CONTAINS(msg, "noend.ply:4: the header ends without 'end_header'");

  msg = loadError(write("magic.ply", "PLY\nformat ascii 1.0\n"));
  EXPECT_CONTAINS(msg, "magic.ply:1: not a PLY file");

  msg = loadError(write("format.ply", "ply\nformat binary_middle_endian 1.0\n"));
  EXPECT_CONTAINS(msg, "format.ply:2: unknown PLY format 'binary_middle_endian'");

  // Binary: byte offsets instead of lines.
  const std::string full = plyFile("binary_little_endian", kRichHeader, richBody());
  // Drop the edge (8 bytes) and the last 3 bytes of face 1.
  const std::string cut = full.substr(0, full.size() - 11);
  msg = loadError(write("cut.ply", cut));
  EXPECT_CONTAINS(msg, "cut.ply: truncated at byte " + std::to_string(cut.size()) +
                           ": face 1 is incomplete; the header announces 2");

  std::vector<PlyValue> nan_body;
  for (int i = 0; i < 4; ++i) {
    const double x = i == 2 ? std::numeric_limits<double>::quiet_NaN() : i;
    nan_body.insert(nan_body.end(), {{"double", x}, {"double", 0}, {"double", 0, true}});
  }
  nan_body.insert(nan_body.end(), {{"uchar", 3}, {"int", 0}, {"int", 1}, {"int", 2, true}});
  const std::string double_header =
      "element vertex 4\nproperty double x\nproperty double y\nproperty double z\n"
      "element face 1\nproperty list uchar int vertex_indices\n";
  const std::string nan_file = plyFile("binary_little_endian", double_header, nan_body);
  const std::size_t vertex2 = nan_file.find("end_header\n") + 11 + 2 * 24;
  msg = loadError(write("nan_binary.ply", nan_file));
  EXPECT_CONTAINS(msg, "nan_binary.ply: byte " + std::to_string(vertex2) +
                           ": vertex 2 has a non-finite coordinate (nan)");

  std::vector<PlyValue> range_body(nan_body.begin(), nan_body.begin() + 12);
  for (auto& v : range_body) v.value = 0.0;
  range_body.insert(range_body.end(), {{"uchar", 3}, {"int", 0}, {"int", 9}, {"int", 2, true}});
  msg =
      loadError(write("range_binary.ply", plyFile("binary_big_endian", double_header, range_body)));
  EXPECT_CONTAINS(msg, "face 0 refers to vertex 9 but the file has 4 vertices");
}

// ---------------------------------------------------------------------------------------------
// OBJ

TEST_F(MeshIoTest, ObjCornerFormsNegativeIndicesAndIgnoredStatements) {
  const fs::path path = write("forms.obj",
                              "# comment\n"
                              "mtllib forms.mtl\n"
                              "o thing\n"
                              "v 0 0 0\n"
                              "v 1 0 0 1.0\n"
                              "v 1 1 0\n"
                              "v 0 1 0 0.5 0.5 0.5\n"
                              "vt 0 0\n"
                              "vn 0 0 1\n"
                              "vp 0.5\n"
                              "g group\n"
                              "usemtl shiny\n"
                              "s off\n"
                              "f 1 2 3\n"
                              "f 1/1 3/1 4/1\n"
                              "f 1//1 2//1 3//1 # comment after a face\n"
                              "f 1/1/1 2/1/1 3/1/1 4/1/1\n"
                              "f -4 -3/1 -2//1\n"
                              "l 1 2\n"
                              "p 1\n");
  const Mesh mesh = loadMesh(path);
  ASSERT_EQ(mesh.vertexCount(), 4u);
  EXPECT_EQ(mesh.vertices[1], Vector3d(1, 0, 0));
  ASSERT_EQ(mesh.triangleCount(), 6u);
  EXPECT_EQ(mesh.triangles[0], Vector3i(0, 1, 2));
  EXPECT_EQ(mesh.triangles[1], Vector3i(0, 2, 3));
  EXPECT_EQ(mesh.triangles[2], Vector3i(0, 1, 2));
  EXPECT_EQ(mesh.triangles[3], Vector3i(0, 1, 2));
  EXPECT_EQ(mesh.triangles[4], Vector3i(0, 2, 3));
  EXPECT_EQ(mesh.triangles[5], Vector3i(0, 1, 2));
}

TEST_F(MeshIoTest, ObjFacesMayReferToVerticesDefinedLater) {
  const Mesh mesh = loadMesh(write("later.obj", "f 1 2 3 4\nv 0 0 0\nv 1 0 0\nv 1 1 0\nv 0 1 0\n"));
  ASSERT_EQ(mesh.triangleCount(), 2u);
  EXPECT_NEAR(totalArea(mesh), 1.0, 1e-15);
}

TEST_F(MeshIoTest, ObjErrorsNameFileLineAndFace) {
  const std::string square = "v 0 0 0\nv 1 0 0\nv 1 1 0\n";
  std::string msg = loadError(write("past.obj", square + "f -1 -2 -5\n"));
  EXPECT_CONTAINS(msg, "past.obj:4: face 1 refers to vertex -5 but only 3 vertices precede it");

  msg = loadError(write("zero.obj", square + "f 0 1 2\n"));
  EXPECT_CONTAINS(msg, "zero.obj:4: face 1 refers to vertex 0");

  msg = loadError(write("range.obj", square + "f 1 2 3\nf 1 2 4\n"));
  EXPECT_CONTAINS(msg, "range.obj:5: face 2 refers to vertex 4 but the file has 3 vertices");

  msg = loadError(write("two.obj", square + "f 1 2\n"));
  EXPECT_CONTAINS(msg, "two.obj:4: face 1 has 2 vertices; a face needs at least 3");

  msg = loadError(write("garbage.obj", "v 0 0 0\nv 1 zero 0\n"));
  EXPECT_CONTAINS(msg, "garbage.obj:2: vertex 2: expected a number but found 'zero'");

  msg = loadError(write("index.obj", square + "f 1 b 3\n"));
  EXPECT_CONTAINS(msg, "index.obj:4: face 1: expected a vertex index but found 'b'");

  msg = loadError(write("nan.obj", "v 0 0 0\nv 1 0 NaN\n"));
  EXPECT_CONTAINS(msg, "nan.obj:2: vertex 2 has a non-finite coordinate (nan)");

  msg = loadError(write("inf.obj", "# x\nv 0 infinity 0\n"));
  EXPECT_CONTAINS(msg, "inf.obj:2: vertex 1 has a non-finite coordinate (inf)");

  msg = loadError(write("coords.obj", "v 0 0\n"));
  EXPECT_CONTAINS(msg, "coords.obj:1: vertex 1 has 2 coordinates, expected 3");

  msg = loadError(write("binary.obj", std::string("v 0 0 0\n\0\x01\x02", 11)));
  EXPECT_CONTAINS(msg, "binary.obj: byte 8: NUL byte");
}

// ---------------------------------------------------------------------------------------------
// STL

TEST_F(MeshIoTest, AsciiStlTetrahedronMergesCorners) {
  const Vector3d a(0, 0, 0), b(1, 0, 0), c(0, 1, 0), d(0, 0, 1);
  const std::vector<Facet> facets = {{a, c, b}, {a, b, d}, {a, d, c}, {b, c, d}};
  std::string text = "solid tetra made by hand\n";
  for (std::size_t f = 0; f < facets.size(); ++f) {
    // Mixed case and odd spacing are accepted, as are both line endings.
    text +=
        f == 1 ? "  FACET NORMAL 0 0 0\r\n    OUTER LOOP\r\n" : "facet normal 0 0 0\n outer loop\n";
    for (const Vector3d& p : facets[f]) {
      text += "   vertex " + std::to_string(p.x()) + " " + std::to_string(p.y()) + "\t" +
              std::to_string(p.z()) + "\n";
    }
    text += " endloop\nendfacet\n";
  }
  text += "endsolid tetra made by hand\n";
  const Mesh mesh = loadMesh(write("tetra.stl", text));
  ASSERT_EQ(mesh.vertexCount(), 4u);
  ASSERT_EQ(mesh.triangleCount(), 4u);
  EXPECT_TRUE(isClosedAndConsistentlyWound(mesh));
  EXPECT_NEAR(tetrahedraVolume(mesh), 1.0 / 6.0, 1e-15);
  EXPECT_EQ(mesh.corner(0, 1), c);  // corners stay in file order
}

TEST_F(MeshIoTest, BinaryStlStartingWithSolidIsReadAsBinaryAndMerged) {
  const std::string bytes = binaryStl("solid cube, but binary", cubeFacets());
  ASSERT_EQ(bytes.size(), 84u + 50u * 12u);
  const Mesh mesh = loadMesh(write("cube.stl", bytes));
  ASSERT_EQ(mesh.triangleCount(), 12u);
  EXPECT_EQ(mesh.vertexCount(), 8u);
  EXPECT_TRUE(isClosedAndConsistentlyWound(mesh));
  EXPECT_NEAR(tetrahedraVolume(mesh), 1.0, 1e-12);
}

TEST_F(MeshIoTest, StlNegativeZeroMergesWithZero) {
  std::vector<Facet> facets = cubeFacets();
  for (Facet& f : facets) {
    for (Vector3d& p : f) {
      for (int k = 0; k < 3; ++k) {
        if (p[k] == 0.0 && (&f - facets.data()) % 2 == 0) p[k] = -0.0;
      }
    }
  }
  const Mesh mesh = loadMesh(write("zeros.stl", binaryStl("zeros", facets)));
  EXPECT_EQ(mesh.vertexCount(), 8u);
}

TEST_F(MeshIoTest, StlErrorsNameFileAndByteOrLine) {
  const std::string cube = binaryStl("solid cube", cubeFacets());
  std::string msg = loadError(write("cut.stl", cube.substr(0, 600)));
  EXPECT_CONTAINS(
      msg, "cut.stl: truncated at byte 600: header announces 12 facets (684 bytes), file has 600");

  msg = loadError(write("header.stl", binaryStl("binary cube", cubeFacets()).substr(0, 50)));
  EXPECT_CONTAINS(msg, "header.stl: truncated at byte 50");

  msg = loadError(write("long.stl", cube + std::string(10, '\0')));
  EXPECT_CONTAINS(msg,
                  "long.stl: header announces 12 facets (684 bytes) but the file has 694 bytes");

  std::vector<Facet> facets = cubeFacets();
  facets[3][1].y() = std::numeric_limits<double>::infinity();
  msg = loadError(write("inf.stl", binaryStl("inf", facets)));
  EXPECT_CONTAINS(msg, "inf.stl: byte " + std::to_string(84 + 3 * 50 + 12 + 12) +
                           ": facet 3 vertex 1 has a non-finite coordinate (inf)");

  const std::string one_facet =
      "solid t\nfacet normal 0 0 1\nouter loop\nvertex 0 0 0\nvertex 1 0 0\nvertex 0 1 0\n"
      "endloop\nendfacet\n";
  msg = loadError(write("ascii_cut.stl", one_facet + "facet normal 0 0 1\nouter loop\nvertex 0 0"));
  EXPECT_CONTAINS(msg, "ascii_cut.stl:11: file ends in facet 1");

  msg = loadError(write("no_end.stl", one_facet));
  EXPECT_CONTAINS(msg, "no_end.stl:9: file ends without 'endsolid'");

  msg = loadError(write(
      "garbage.stl", "solid t\nfacet normal 0 0 1\nouter loop\nvertex 0 0 0\nvertex 1 oops 0\n"));
  EXPECT_CONTAINS(msg, "garbage.stl:5: facet 0: expected a number but found 'oops'");

  msg = loadError(
      write("nan.stl", "solid t\nfacet normal 0 0 1\nouter loop\nvertex 0 0 0\nvertex 1 nan 0\n"));
  EXPECT_CONTAINS(msg, "nan.stl:5: facet 0 vertex 1 has a non-finite coordinate (nan)");

  msg = loadError(write("two.stl",
                        "solid t\nfacet normal 0 0 1\nouter loop\nvertex 0 0 0\n"
                        "vertex 1 0 0\nendloop\nendfacet\nendsolid\n"));
  EXPECT_CONTAINS(msg, "two.stl:6: facet 0 has 2 vertices; a facet needs 3");

  msg = loadError(write("keyword.stl", "solid t\nfacet normal 0 0 1\ninner loop\n"));
  EXPECT_CONTAINS(
      msg, "keyword.stl:3: facet 0: expected 'outer' after the facet normal but found 'inner'");
}

// ---------------------------------------------------------------------------------------------
// Errors common to every format

TEST_F(MeshIoTest, MissingFileUnknownExtensionDirectoryAndEmptyFiles) {
  std::string msg = loadError(dir_ / "does_not_exist.off");
  EXPECT_CONTAINS(msg, "does_not_exist.off: cannot open: No such file or directory");

  msg = loadError(write("mesh.xyz", "OFF\n0 0 0\n"));
  EXPECT_CONTAINS(msg, "mesh.xyz: unsupported mesh format '.xyz'");

  msg = loadError(write("no_extension", "OFF\n0 0 0\n"));
  EXPECT_CONTAINS(msg, "no_extension: unsupported mesh format ''");

  fs::create_directory(dir_ / "folder.ply");
  msg = loadError(dir_ / "folder.ply");
  EXPECT_CONTAINS(msg, "folder.ply: not a mesh file (a folder or a device)");
  // A device is refused before it is read (/dev/zero would never end).
  EXPECT_CONTAINS(loadError("/dev/zero"), "/dev/zero: not a mesh file (a folder or a device)");

  for (const char* name : {"empty.off", "empty.ply", "empty.obj", "empty.stl"}) {
    msg = loadError(write(name, ""));
    EXPECT_CONTAINS(msg, std::string(name) + ": empty file");
    msg = loadError(write(std::string("blank_") + name, " \n\t\r\n"));
    EXPECT_CONTAINS(msg, "empty file");
  }
}

TEST_F(MeshIoTest, ValidEmptyMeshesLoad) {
  EXPECT_TRUE(loadMesh(write("none.off", "OFF\n0 0 0\n")).empty());
  EXPECT_TRUE(loadMesh(write("points.obj", "v 1 2 3\n")).empty());
  const Mesh points = loadMesh(write("points.ply",
                                     "ply\nformat ascii 1.0\nelement vertex 1\n"
                                     "property float x\nproperty float y\n"
                                     "property float z\nend_header\n1 2 3\n"));
  EXPECT_EQ(points.vertexCount(), 1u);
  EXPECT_TRUE(points.empty());
}

// ---------------------------------------------------------------------------------------------
// Saving

// Numbers whose every digit matters, up to the largest coordinate a reader accepts.
Mesh awkwardMesh() {
  Mesh mesh;
  mesh.vertices = {{1.0 / 3.0, -2.0 / 7.0, 1e-300},
                   {12345.678901234567, -0.0, std::numbers::pi},
                   {srps::modeling::kMaxMeshCoordinate, std::numeric_limits<double>::denorm_min(),
                    -srps::modeling::kMaxMeshCoordinate},
                   {0.1, 0.2, 0.30000000000000004},
                   {-7.0, 8.5, std::nextafter(srps::modeling::kMaxMeshCoordinate, 0.0)}};
  mesh.triangles = {{0, 1, 2}, {2, 3, 4}, {4, 0, 1}};
  return mesh;
}

void expectSameMesh(const Mesh& a, const Mesh& b, double relative) {
  ASSERT_EQ(a.vertexCount(), b.vertexCount());
  ASSERT_EQ(a.triangleCount(), b.triangleCount());
  for (std::size_t i = 0; i < a.vertexCount(); ++i) {
    for (int k = 0; k < 3; ++k) {
      const double x = a.vertices[i][k];
      const double y = b.vertices[i][k];
      if (relative == 0.0) {
        EXPECT_EQ(std::bit_cast<std::uint64_t>(x), std::bit_cast<std::uint64_t>(y))
            << "vertex " << i << " coordinate " << k << ": " << x << " vs " << y;
      } else {
        EXPECT_LE(std::abs(x - y), relative * std::abs(x)) << "vertex " << i << " coordinate " << k;
      }
    }
  }
  for (std::size_t t = 0; t < a.triangleCount(); ++t) EXPECT_EQ(a.triangles[t], b.triangles[t]);
}

TEST_F(MeshIoTest, PlyRoundTripIsExact) {
  const Mesh mesh = awkwardMesh();
  const fs::path path = dir_ / "round.ply";
  saveMesh(mesh, path);
  std::ifstream in(path, std::ios::binary);
  const std::string bytes{std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
  EXPECT_TRUE(bytes.starts_with("ply\nformat binary_little_endian 1.0\n"));
  EXPECT_CONTAINS(bytes,
                  "element vertex 5\nproperty double x\nproperty double y\nproperty double z\n");
  EXPECT_CONTAINS(bytes, "element face 3\nproperty list uchar int vertex_indices\nend_header\n");
  EXPECT_EQ(bytes.size(), bytes.find("end_header\n") + 11 + 5 * 24 + 3 * 13);
  expectSameMesh(mesh, loadMesh(path), 0.0);
  EXPECT_EQ(entries(), std::vector<std::string>{"round.ply"});  // no temporary left behind
}

TEST_F(MeshIoTest, ObjRoundTripKeepsEveryDigit) {
  const Mesh mesh = awkwardMesh();
  const fs::path path = dir_ / "round.obj";
  saveMesh(mesh, path);
  expectSameMesh(mesh, loadMesh(path), 1e-15);
  expectSameMesh(mesh, loadMesh(path), 0.0);  // 17 significant digits are in fact exact
  std::ifstream in(path);
  const std::string text{std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
  EXPECT_CONTAINS(text, "\nf 1 2 3\nf 3 4 5\nf 5 1 2\n");
  EXPECT_CONTAINS(text, "v 0.33333333333333331 -0.2857142857142857");
}

TEST_F(MeshIoTest, SaveOverwritesAtomicallyAndReportsFailures) {
  const fs::path path = dir_ / "mesh.ply";
  Mesh first = awkwardMesh();
  saveMesh(first, path);
  Mesh second = loadMesh(write("quad.off", "OFF\n4 1 0\n0 0 0\n1 0 0\n1 1 0\n0 1 0\n4 0 1 2 3\n"));
  saveMesh(second, path);
  expectSameMesh(second, loadMesh(path), 0.0);

  auto saveError = [](const Mesh& mesh, const fs::path& target) {
    return srps::test::thrownMessage<MeshFileError>([&] { saveMesh(mesh, target); });
  };
  const fs::path nowhere = dir_ / "no" / "such" / "folder.obj";
  std::string msg = saveError(second, nowhere);
  EXPECT_CONTAINS(msg, nowhere.string() + ": cannot write:");

  msg = saveError(second, dir_ / "mesh.stl");
  EXPECT_CONTAINS(msg, "mesh.stl: cannot save: unsupported mesh format '.stl'");

  // Renaming over a non-empty folder fails after the data is written: the temporary must go.
  fs::create_directories(dir_ / "busy.obj" / "child");
  msg = saveError(second, dir_ / "busy.obj");
  EXPECT_CONTAINS(msg, "busy.obj: cannot write:");

  Mesh broken = second;
  broken.triangles.push_back({0, 1, 9});
  msg = saveError(broken, dir_ / "broken.ply");
  EXPECT_CONTAINS(
      msg, "broken.ply: cannot save: triangle 2 refers to vertex 9 but the mesh has 4 vertices");

  broken = second;
  broken.vertices[1].y() = std::numeric_limits<double>::quiet_NaN();
  msg = saveError(broken, dir_ / "broken.obj");
  EXPECT_CONTAINS(msg, "vertex 1 has a non-finite coordinate (nan)");

  EXPECT_EQ(entries(), (std::vector<std::string>{"busy.obj", "mesh.ply", "quad.off"}));
}

// ---------------------------------------------------------------------------------------------
// Real files

void expectValid(const Mesh& mesh) {
  for (const Vector3d& v : mesh.vertices) ASSERT_TRUE(v.allFinite());
  const int n = static_cast<int>(mesh.vertexCount());
  for (const Vector3i& t : mesh.triangles) {
    ASSERT_TRUE((t.array() >= 0).all() && (t.array() < n).all()) << t.transpose();
  }
}

TEST(MeshIoRealFiles, CgalBunnyOff) {
  const auto file = srps::test::cgalMesh("bunny00.off");
  SRPS_REQUIRE_DATA(file, "libcgal-demo mesh bunny00.off (set SRPS_CGAL_MESHES)");
  const Mesh mesh = loadMesh(*file);
  EXPECT_EQ(mesh.vertexCount(), 37706u);
  EXPECT_EQ(mesh.triangleCount(), 75408u);
  expectValid(mesh);
}

TEST(MeshIoRealFiles, CgalPigBinaryStlIsWelded) {
  const auto file = srps::test::cgalMesh("pig.stl");
  SRPS_REQUIRE_DATA(file, "libcgal-demo mesh pig.stl (set SRPS_CGAL_MESHES)");
  const Mesh mesh = loadMesh(*file);
  EXPECT_EQ(mesh.triangleCount(), 16848u);
  EXPECT_EQ(mesh.vertexCount(), 8642u);
  expectValid(mesh);
}

TEST(MeshIoRealFiles, CgalSpherePlyAndStlAgree) {
  const auto ply = srps::test::cgalMesh("sphere.ply");
  const auto stl = srps::test::cgalMesh("sphere.stl");
  SRPS_REQUIRE_DATA(ply, "libcgal-demo mesh sphere.ply (set SRPS_CGAL_MESHES)");
  SRPS_REQUIRE_DATA(stl, "libcgal-demo mesh sphere.stl (set SRPS_CGAL_MESHES)");
  const Mesh from_ply = loadMesh(*ply);
  const Mesh from_stl = loadMesh(*stl);
  EXPECT_EQ(from_ply.vertexCount(), 162u);
  EXPECT_EQ(from_ply.triangleCount(), 320u);
  EXPECT_EQ(from_stl.triangleCount(), 320u);
  EXPECT_EQ(from_stl.vertexCount(), 162u);
  EXPECT_NEAR(totalArea(from_stl), totalArea(from_ply), 1e-5 * totalArea(from_ply));
  expectValid(from_ply);
  expectValid(from_stl);
}

TEST(MeshIoRealFiles, CgalCubeQuadOff) {
  const auto file = srps::test::cgalMesh("cube_quad.off");
  SRPS_REQUIRE_DATA(file, "libcgal-demo mesh cube_quad.off (set SRPS_CGAL_MESHES)");
  const Mesh mesh = loadMesh(*file);
  EXPECT_EQ(mesh.vertexCount(), 8u);
  EXPECT_EQ(mesh.triangleCount(), 12u);
  EXPECT_NEAR(totalArea(mesh), 24.0, 1e-12);
  EXPECT_TRUE(isClosedAndConsistentlyWound(mesh));
}

TEST(MeshIoRealFiles, StanfordBunnyPly) {
  const auto data = srps::test::sharedDataDir();
  SRPS_REQUIRE_DATA(data, "shared data folder ($SRPS_DATA)");
  const fs::path file = *data / "stanford_bunny" / "bun_zipper.ply";
  if (!fs::is_regular_file(file)) GTEST_SKIP() << file << " not found";
  const Mesh mesh = loadMesh(file);
  EXPECT_EQ(mesh.vertexCount(), 35947u);
  EXPECT_EQ(mesh.triangleCount(), 69451u);
  expectValid(mesh);
}

TEST(MeshIoRealFiles, YcbObjs) {
  const auto data = srps::test::sharedDataDir();
  SRPS_REQUIRE_DATA(data, "shared data folder ($SRPS_DATA)");
  const fs::path folder = *data / "ycb_meshes";
  if (!fs::is_directory(folder)) GTEST_SKIP() << folder << " not found";
  int files = 0;
  for (const auto& entry : fs::directory_iterator(folder)) {
    if (entry.path().extension() != ".obj") continue;
    SCOPED_TRACE(entry.path().string());
    ++files;
    // Count statements independently of the reader (these files have only triangles).
    std::ifstream in(entry.path());
    std::size_t v_lines = 0;
    std::size_t f_lines = 0;
    for (std::string line; std::getline(in, line);) {
      v_lines += line.starts_with("v ");
      f_lines += line.starts_with("f ");
    }
    const Mesh mesh = loadMesh(entry.path());
    EXPECT_EQ(mesh.vertexCount(), v_lines);
    EXPECT_EQ(mesh.triangleCount(), f_lines);
    EXPECT_GT(mesh.vertexCount(), 7000u);
    expectValid(mesh);
  }
  EXPECT_GT(files, 0);
}

}  // namespace
