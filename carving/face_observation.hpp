#pragma once

#include "carving/leaf_lattice.hpp"
#include "carving/surface_colours.hpp"
#include "modeling/geometry/mesh.hpp"
#include "modeling/geometry/primitive_meshes.hpp"

#include <Eigen/Core>

#include <vector>

namespace srps::carving {

// Per triangle of the model's mesh, whether its surface was observed: at least `min_views` views
// face the triangle and saw (surfaceColours: facing the leaf, unhidden) a surface leaf within 1.5
// leaves of its centroid. A surface no view saw, such as the underside of an object photographed
// from above, is a guess of the silhouettes, not a measurement: a hand should not rely on touching
// it. `camera_centres` is parallel to the views that `colours` indexes.
std::vector<bool> observedFaces(const modeling::Mesh& mesh, const modeling::VoxelGrid& occupancy,
                                const LeafLattice& lattice, const std::vector<LeafColour>& colours,
                                const std::vector<Eigen::Vector3d>& camera_centres,
                                int min_views = 2);

// The share of the mesh's area on triangles not marked observed (0 for a mesh without area).
double unobservedAreaShare(const modeling::Mesh& mesh, const std::vector<bool>& observed);

}  // namespace srps::carving
