#pragma once

#include "modeling/geometry/primitive_meshes.hpp"

#include <Eigen/Core>

#include <vector>

namespace srps::carving {

// One closed outline in a slice: the boundary of the occupied leaf squares, in world x, y, with
// collinear vertices dropped. Outer boundaries run counter-clockwise (seen from +z), holes
// clockwise. Leaves that touch only at a corner are kept apart (4-connected regions).
struct SectionPolygon {
  std::vector<Eigen::Vector2d> points;
  bool hole = false;
};

// The model as a stack of planar cross-sections (the paper's "set of planar cross-sections"): one
// per leaf layer, at the height of the layer's leaf centres.
struct CrossSection {
  double z = 0;
  std::vector<SectionPolygon> polygons;
};

// Empty layers are left out. Each polygon's signed area is the area of its leaf squares (holes
// negative), so the stack's areas times the leaf size give the occupied volume.
std::vector<CrossSection> crossSections(const modeling::VoxelGrid& occupancy);

double signedArea(const SectionPolygon& polygon);

}  // namespace srps::carving
