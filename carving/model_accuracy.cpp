#include "carving/model_accuracy.hpp"

#include "carving/carving_view.hpp"
#include "modeling/geometry/convex_hull.hpp"
#include "modeling/geometry/mesh_measures.hpp"
#include "modeling/geometry/mesh_topology.hpp"
#include "modeling/geometry/ray_caster.hpp"
#include "modeling/geometry/surface_samples.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <string>

namespace srps::carving {

namespace {

// Enough points for a stable 90th percentile and a share to 0.1 %, few enough that the nearest-
// point queries take well under a second.
constexpr std::size_t kMaxSamples = 200'000;
constexpr std::uint32_t kSampleSeed = 1;

std::vector<modeling::SurfaceSample> spreadSamples(const modeling::Mesh& mesh, double leaf_size) {
  const double area = modeling::surfaceArea(mesh);
  const double spacing =
      std::max(0.5 * leaf_size, std::sqrt(area / static_cast<double>(kMaxSamples)));
  return modeling::sampleSurface(mesh, spacing, kSampleSeed);
}

// Distances from each sample to the nearest point of `caster`'s surface, at most `cap` (a sample
// farther away counts as `cap`).
std::vector<double> distancesTo(const modeling::RayCaster& caster,
                                const std::vector<modeling::SurfaceSample>& samples, double cap) {
  std::vector<double> distances;
  distances.reserve(samples.size());
  int hint = -1;
  for (const auto& sample : samples) {
    const auto nearest = caster.closestPoint(sample.point, cap, hint);
    if (nearest) hint = nearest->triangle;
    distances.push_back(nearest ? nearest->distance : cap);
  }
  return distances;
}

}  // namespace

modeling::VoxelGrid leavesInsideMesh(const modeling::Mesh& mesh, const LeafLattice& lattice) {
  modeling::VoxelGrid inside = lattice.emptyGrid();
  const modeling::RayCaster caster(mesh);
  const double bottom =
      std::min(modeling::boundingBox(mesh).min.z(), lattice.box().min.z()) - lattice.leaf_size;
  const double duplicate = 1e-9 * std::max(1.0, lattice.leaf_size * lattice.count.maxCoeff());
  for (int j = 0; j < lattice.count.y(); ++j)
    for (int i = 0; i < lattice.count.x(); ++i) {
      const Eigen::Vector3d centre = lattice.leafCentre(i, j, 0);
      const Eigen::Vector3d origin(centre.x(), centre.y(), bottom);
      std::vector<std::pair<double, int>> crossings;
      for (const auto& hit : caster.allHits(origin, Eigen::Vector3d::UnitZ())) {
        const Eigen::Vector3d a = mesh.corner(static_cast<std::size_t>(hit.triangle), 0);
        const Eigen::Vector3d b = mesh.corner(static_cast<std::size_t>(hit.triangle), 1);
        const Eigen::Vector3d c = mesh.corner(static_cast<std::size_t>(hit.triangle), 2);
        const double facing = (b - a).cross(c - a).z();
        if (facing == 0) continue;
        const int sign = facing < 0 ? 1 : -1;
        const double z = origin.z() + hit.distance;
        if (!crossings.empty() && crossings.back().second == sign &&
            z - crossings.back().first < duplicate)
          continue;
        crossings.emplace_back(z, sign);
      }
      std::size_t next = 0;
      int winding = 0;
      for (int k = 0; k < lattice.count.z(); ++k) {
        const double z = lattice.leafCentre(i, j, k).z();
        while (next < crossings.size() && crossings[next].first < z)
          winding += crossings[next++].second;
        if (winding > 0) inside.set(i, j, k, true);
      }
    }
  return inside;
}

namespace {

std::vector<ConcavityRegion> concavityRegions(const modeling::VoxelGrid& concavity,
                                              const modeling::VoxelGrid& occupancy,
                                              const LeafLattice& lattice) {
  const double leaf_volume = std::pow(lattice.leaf_size, 3);
  std::vector<bool> visited(concavity.occupied.size(), false);
  std::vector<ConcavityRegion> regions;
  const auto index = [&](int i, int j, int k) {
    return static_cast<std::size_t>(i) +
           static_cast<std::size_t>(lattice.count.x()) *
               (static_cast<std::size_t>(j) +
                static_cast<std::size_t>(lattice.count.y()) * static_cast<std::size_t>(k));
  };
  std::vector<std::array<int, 3>> stack;
  for (int k = 0; k < lattice.count.z(); ++k)
    for (int j = 0; j < lattice.count.y(); ++j)
      for (int i = 0; i < lattice.count.x(); ++i) {
        if (!concavity.at(i, j, k) || visited[index(i, j, k)]) continue;
        ConcavityRegion region;
        std::size_t carved = 0;
        visited[index(i, j, k)] = true;
        stack.push_back({i, j, k});
        while (!stack.empty()) {
          const auto [a, b, c] = stack.back();
          stack.pop_back();
          ++region.leaves;
          carved += !occupancy.at(a, b, c);
          region.centre += lattice.leafCentre(a, b, c);
          for (int d = 0; d < 6; ++d) {
            std::array<int, 3> n{a, b, c};
            n[static_cast<std::size_t>(d / 2)] += d % 2 ? 1 : -1;
            if (!concavity.at(n[0], n[1], n[2]) || visited[index(n[0], n[1], n[2])]) continue;
            visited[index(n[0], n[1], n[2])] = true;
            stack.push_back(n);
          }
        }
        if (region.leaves < 27) continue;
        region.centre /= static_cast<double>(region.leaves);
        region.volume_m3 = static_cast<double>(region.leaves) * leaf_volume;
        region.carved_share = static_cast<double>(carved) / static_cast<double>(region.leaves);
        regions.push_back(region);
      }
  std::stable_sort(
      regions.begin(), regions.end(),
      [](const ConcavityRegion& x, const ConcavityRegion& y) { return x.leaves > y.leaves; });
  return regions;
}

}  // namespace

void checkReferenceMesh(const modeling::Mesh& reference) {
  const modeling::MeshTopology topology = modeling::analyzeTopology(reference);
  if (reference.triangleCount() == 0 || !topology.closed())
    throw CarvingError("the reference mesh is not closed (" +
                       std::to_string(topology.boundary_edges.size()) + " boundary and " +
                       std::to_string(topology.nonmanifold_edges.size()) +
                       " non-manifold edges): its inside is not defined");
  const double volume = modeling::signedVolume(reference);
  if (!(volume > 0))
    throw CarvingError("the reference mesh bounds no volume (signed volume " +
                       std::to_string(volume) + " m³; inward-facing?)");
}

ModelAccuracy compareWithReference(const modeling::Mesh& model_mesh,
                                   const modeling::VoxelGrid& occupancy, const LeafLattice& lattice,
                                   const modeling::Mesh& reference) {
  if (occupancy.nx != lattice.count.x() || occupancy.ny != lattice.count.y() ||
      occupancy.nz != lattice.count.z())
    throw CarvingError("reference comparison: the occupancy grid does not match the lattice");
  if (model_mesh.triangleCount() == 0)
    throw CarvingError("reference comparison: the model's mesh is empty");
  checkReferenceMesh(reference);
  ModelAccuracy result;
  result.reference_volume_m3 = modeling::signedVolume(reference);
  result.model_volume_m3 = modeling::signedVolume(model_mesh);
  result.volume_ratio = result.model_volume_m3 / result.reference_volume_m3;

  const double unbounded = modeling::RayCaster::kUnbounded;
  const auto model_samples = spreadSamples(model_mesh, lattice.leaf_size);
  const auto reference_samples = spreadSamples(reference, lattice.leaf_size);
  result.model_samples = model_samples.size();
  result.reference_samples = reference_samples.size();
  if (model_samples.empty() || reference_samples.empty())
    throw CarvingError("reference comparison: a surface has no area to sample");

  std::vector<double> model_to_reference =
      distancesTo(modeling::RayCaster(reference), model_samples, unbounded);
  const auto rank = static_cast<std::ptrdiff_t>(
      std::ceil(result.accuracy_share * static_cast<double>(model_to_reference.size())) - 1);
  std::nth_element(model_to_reference.begin(), model_to_reference.begin() + rank,
                   model_to_reference.end());
  result.accuracy_m = model_to_reference[static_cast<std::size_t>(rank)];

  result.completeness_distance_m = 1.25 * lattice.leaf_size;
  const std::vector<double> reference_to_model = distancesTo(
      modeling::RayCaster(model_mesh), reference_samples, 2 * result.completeness_distance_m);
  result.completeness = static_cast<double>(std::count_if(
                            reference_to_model.begin(), reference_to_model.end(),
                            [&](double d) { return d <= result.completeness_distance_m; })) /
                        static_cast<double>(reference_to_model.size());

  const modeling::VoxelGrid solid = leavesInsideMesh(reference, lattice);
  modeling::ConvexHull hull;
  try {
    hull = modeling::convexHull(reference.vertices);
  } catch (const modeling::ConvexHullError& error) {
    throw CarvingError(std::string("the reference mesh: ") + error.what());
  }
  // A leaf centre on a hull facet (a flat face of the reference) is outside the concavity: it
  // is inside the reference or beside it.
  const double on_facet = 1e-9 * (lattice.leaf_size * lattice.count.maxCoeff());
  modeling::VoxelGrid concavity = lattice.emptyGrid();
  std::size_t solid_leaves = 0, solid_carved = 0, concavity_leaves = 0, concavity_carved = 0;
  for (int k = 0; k < lattice.count.z(); ++k)
    for (int j = 0; j < lattice.count.y(); ++j)
      for (int i = 0; i < lattice.count.x(); ++i) {
        const bool free = !occupancy.at(i, j, k);
        if (solid.at(i, j, k)) {
          ++solid_leaves;
          solid_carved += free;
        } else if (hull.contains(lattice.leafCentre(i, j, k), -on_facet)) {
          concavity.set(i, j, k, true);
          ++concavity_leaves;
          concavity_carved += free;
        }
      }
  if (solid_leaves > 0)
    result.solid_carved_share =
        static_cast<double>(solid_carved) / static_cast<double>(solid_leaves);
  result.concavity_volume_m3 =
      static_cast<double>(concavity_leaves) * std::pow(lattice.leaf_size, 3);
  if (concavity_leaves > 0)
    result.concavity_carved_share =
        static_cast<double>(concavity_carved) / static_cast<double>(concavity_leaves);
  result.concavities = concavityRegions(concavity, occupancy, lattice);
  return result;
}

}  // namespace srps::carving
