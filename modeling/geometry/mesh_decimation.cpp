#include "modeling/geometry/mesh_decimation.hpp"

#include "modeling/geometry/detail/cgal_mesh.hpp"

// CGAL stays inside this file: its headers take seconds to compile.
#include <CGAL/Polygon_mesh_processing/bbox.h>
#include <CGAL/Surface_mesh_simplification/Edge_collapse_visitor_base.h>
#include <CGAL/Surface_mesh_simplification/edge_collapse.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
#include <stdexcept>
#include <string>
#include <unordered_map>
#include <vector>

namespace srps::modeling {

namespace {

namespace sms = CGAL::Surface_mesh_simplification;
using cgal::Point;
using cgal::SurfaceMesh;
using Face = SurfaceMesh::Face_index;
using Vertex = SurfaceMesh::Vertex_index;

// The largest turn of a triangle's normal one collapse may make, as its cosine (60°).
constexpr double kMinNormalCosine = 0.5;

std::array<Vertex, 3> cornersOf(const SurfaceMesh& mesh, Face f) {
  std::array<Vertex, 3> corners{};
  int k = 0;
  for (const Vertex v : mesh.vertices_around_face(mesh.halfedge(f)))
    if (k < 3) corners[static_cast<std::size_t>(k++)] = v;
  return corners;
}

CGAL::Bbox_3 boxOf(const std::array<Point, 3>& p) {
  return p[0].bbox() + p[1].bbox() + p[2].bbox();
}

// The faces of the mesh by the cells of a uniform grid that their bounding boxes overlap. A face
// that moves is entered again under its new cells: entries left under old cells, and those of
// removed faces, are only extra candidates, checked against the face as it is when read.
class FaceGrid {
 public:
  FaceGrid(const SurfaceMesh& mesh, double cell) : mesh_(mesh), cell_(cell) {
    const CGAL::Bbox_3 box = CGAL::Polygon_mesh_processing::bbox(mesh);
    origin_ = {box.xmin(), box.ymin(), box.zmin()};
    seen_.assign(mesh.num_faces(), 0);
    for (const Face f : mesh.faces()) insert(f);
  }

  void insert(Face f) {
    std::array<Point, 3> p;
    const std::array<Vertex, 3> c = cornersOf(mesh_, f);
    for (std::size_t k = 0; k < 3; ++k) p[k] = mesh_.point(c[k]);
    const auto [lo, hi] = cellRange(boxOf(p));
    const std::int64_t cells = (hi[0] - lo[0] + 1) * (hi[1] - lo[1] + 1) * (hi[2] - lo[2] + 1);
    if (cells > kMaxCellsPerFace) {
      oversized_.push_back(static_cast<std::uint32_t>(f.idx()));
      return;
    }
    for (std::int64_t i = lo[0]; i <= hi[0]; ++i)
      for (std::int64_t j = lo[1]; j <= hi[1]; ++j)
        for (std::int64_t k = lo[2]; k <= hi[2]; ++k)
          cells_[key(i, j, k)].push_back(static_cast<std::uint32_t>(f.idx()));
  }

  // Calls visit(face) once for each face not removed that is entered under a cell `box` overlaps.
  template <class Visit>
  void forEachNear(const CGAL::Bbox_3& box, Visit&& visit) {
    if (++stamp_ == 0) {
      std::fill(seen_.begin(), seen_.end(), 0u);
      stamp_ = 1;
    }
    const auto once = [&](std::uint32_t index) {
      if (seen_[index] == stamp_) return;
      seen_[index] = stamp_;
      const Face f(static_cast<SurfaceMesh::size_type>(index));
      if (!mesh_.is_removed(f)) visit(f);
    };
    for (const std::uint32_t index : oversized_) once(index);
    const auto [lo, hi] = cellRange(box);
    for (std::int64_t i = lo[0]; i <= hi[0]; ++i)
      for (std::int64_t j = lo[1]; j <= hi[1]; ++j)
        for (std::int64_t k = lo[2]; k <= hi[2]; ++k) {
          const auto cell = cells_.find(key(i, j, k));
          if (cell == cells_.end()) continue;
          for (const std::uint32_t index : cell->second) once(index);
        }
  }

 private:
  // A face whose box covers more cells than this is kept in a list that every query reads.
  static constexpr std::int64_t kMaxCellsPerFace = 512;

  std::pair<std::array<std::int64_t, 3>, std::array<std::int64_t, 3>> cellRange(
      const CGAL::Bbox_3& box) const {
    std::array<std::int64_t, 3> lo{}, hi{};
    for (int a = 0; a < 3; ++a) {
      lo[static_cast<std::size_t>(a)] = cellOf(box.min(a), a);
      hi[static_cast<std::size_t>(a)] = cellOf(box.max(a), a);
    }
    return {lo, hi};
  }
  std::int64_t cellOf(double x, int axis) const {
    return static_cast<std::int64_t>(
        std::floor((x - origin_[static_cast<std::size_t>(axis)]) / cell_));
  }
  static std::uint64_t key(std::int64_t i, std::int64_t j, std::int64_t k) {
    constexpr std::int64_t kOffset = std::int64_t{1} << 20;
    const auto part = [](std::int64_t v) {
      return static_cast<std::uint64_t>(v + kOffset) & 0x1FFFFF;
    };
    return part(i) << 42 | part(j) << 21 | part(k);
  }

  const SurfaceMesh& mesh_;
  double cell_;
  std::array<double, 3> origin_{};
  std::unordered_map<std::uint64_t, std::vector<std::uint32_t>> cells_;
  std::vector<std::uint32_t> oversized_;
  std::vector<std::uint32_t> seen_;
  std::uint32_t stamp_ = 0;
};

// A triangle a collapse would make: its corners and their vertex indices, the placed vertex -1.
struct MadeTriangle {
  std::array<Point, 3> corners;
  std::array<int, 3> ids;
};

// Refuses (returns none for) a collapse that turns a triangle by more than 60° or makes a
// triangle cross another. Called by CGAL when the collapse is about to be taken.
class KeepsASurface {
 public:
  KeepsASurface(const SurfaceMesh& mesh, FaceGrid& grid) : mesh_(&mesh), grid_(&grid) {}

  template <class Profile>
  boost::optional<Point> operator()(const Profile& profile,
                                    boost::optional<Point> placement) const {
    if (!placement) return placement;
    const Point& q2 = *placement;
    // The star's triangles, the one or two at the edge first (the collapse removes them); in the
    // others the second corner is the one the collapse places at q2.
    const auto& star = profile.triangles();
    const std::size_t at_edge =
        (profile.left_face_exists() ? 1u : 0u) + (profile.right_face_exists() ? 1u : 0u);
    std::vector<MadeTriangle> made;
    made.reserve(star.size());
    CGAL::Bbox_3 box;
    for (std::size_t i = at_edge; i < star.size(); ++i) {
      const auto& t = star[i];
      const Point& p = mesh_->point(t.v0);
      const Point& q = mesh_->point(t.v1);
      const Point& r = mesh_->point(t.v2);
      const auto before = CGAL::cross_product(p - q, r - q);
      const auto after = CGAL::cross_product(p - q2, r - q2);
      const double cosine_scale = std::sqrt(CGAL::to_double(before.squared_length()) *
                                            CGAL::to_double(after.squared_length()));
      if (!(cosine_scale > 0.0) ||
          CGAL::to_double(before * after) < kMinNormalCosine * cosine_scale)
        return boost::none;
      made.push_back(
          {{p, q2, r}, {static_cast<int>(t.v0.idx()), -1, static_cast<int>(t.v2.idx())}});
      box += boxOf(made.back().corners);
    }
    for (std::size_t a = 0; a < made.size(); ++a)
      for (std::size_t b = a + 1; b < made.size(); ++b)
        if (cgal::trianglesCross(made[a].corners, made[a].ids, made[b].corners, made[b].ids))
          return boost::none;
    // The triangles near them, the star's own left out (the collapse replaces those).
    const Vertex v0 = profile.v0(), v1 = profile.v1();
    bool crosses = false;
    grid_->forEachNear(box, [&](Face f) {
      if (crosses) return;
      const std::array<Vertex, 3> c = cornersOf(*mesh_, f);
      if (std::find(c.begin(), c.end(), v0) != c.end() ||
          std::find(c.begin(), c.end(), v1) != c.end())
        return;
      const std::array<Point, 3> p{mesh_->point(c[0]), mesh_->point(c[1]), mesh_->point(c[2])};
      const CGAL::Bbox_3 near = boxOf(p);
      if (!CGAL::do_overlap(near, box)) return;
      const std::array<int, 3> ids{static_cast<int>(c[0].idx()), static_cast<int>(c[1].idx()),
                                   static_cast<int>(c[2].idx())};
      for (const MadeTriangle& m : made)
        if (CGAL::do_overlap(near, boxOf(m.corners)) &&
            cgal::trianglesCross(m.corners, m.ids, p, ids)) {
          crosses = true;
          return;
        }
    });
    if (crosses) return boost::none;
    return placement;
  }

 private:
  const SurfaceMesh* mesh_;
  FaceGrid* grid_;
};

// Enters the triangles around each placed vertex in the grid under their new cells.
struct RegridAfterCollapse : sms::Edge_collapse_visitor_base<SurfaceMesh> {
  RegridAfterCollapse(const SurfaceMesh& mesh, FaceGrid& grid) : mesh(&mesh), grid(&grid) {}
  template <class Profile>
  void OnCollapsed(const Profile&, const Vertex& placed) {
    for (const Face f : mesh->faces_around_target(mesh->halfedge(placed)))
      if (f != SurfaceMesh::null_face()) grid->insert(f);
  }
  const SurfaceMesh* mesh;
  FaceGrid* grid;
};

// Stops when the mesh has no more than the triangles asked for.
struct AtMostTriangles {
  template <class Cost, class Profile>
  bool operator()(const Cost&, const Profile& profile, std::size_t, std::size_t) const {
    return profile.surface_mesh().number_of_faces() <= target;
  }
  std::size_t target;
};

}  // namespace

Mesh decimateMesh(const Mesh& mesh, std::size_t target_triangles) {
  if (target_triangles == 0 || mesh.triangleCount() <= target_triangles) return mesh;
  SurfaceMesh surface;
  if (const std::optional<std::size_t> t = cgal::addToSurfaceMesh(mesh, surface))
    throw std::invalid_argument(
        "decimateMesh: triangle " + std::to_string(*t) +
        " makes a non-manifold edge or vertex, or is wound against its neighbours; decimation "
        "needs a manifold, consistently wound mesh");
  // Grid cells of four mean edges: a few dozen triangles each at the start, and a triangle near
  // the end of a hundredfold decimation spans a few cells.
  double edge_sum = 0.0;
  for (const SurfaceMesh::Edge_index e : surface.edges())
    edge_sum += std::sqrt(CGAL::to_double(CGAL::squared_distance(
        surface.point(surface.vertex(e, 0)), surface.point(surface.vertex(e, 1)))));
  const double mean_edge = edge_sum / std::max<std::size_t>(1, surface.number_of_edges());
  if (!(mean_edge > 0.0)) return mesh;
  FaceGrid grid(surface, 4.0 * mean_edge);
  sms::edge_collapse(surface, AtMostTriangles{target_triangles},
                     CGAL::parameters::filter(KeepsASurface(surface, grid))
                         .visitor(RegridAfterCollapse(surface, grid)));
  return cgal::fromSurfaceMesh(surface);
}

}  // namespace srps::modeling
