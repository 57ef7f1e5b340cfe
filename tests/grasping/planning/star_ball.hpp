#pragma once

#include "grasping/planning/star_search.hpp"
#include "modeling/geometry/mesh_topology.hpp"
#include "modeling/geometry/primitive_meshes.hpp"

#include <gtest/gtest.h>

namespace srps::grasping::test {

// A ball of radius 40 mm about the origin (the facets sag 0.02 mm), its search with the default
// options, and a star plane through it: every arm from the ball's centre leaves along the
// surface's normal, so a star about the centre is a grasp, and so is every star turned about it.
struct StarBall {
  static constexpr double kRadius = 0.04;
  const modeling::Mesh mesh = modeling::makeIcosphere(Eigen::Vector3d::Zero(), kRadius, 4);
  const modeling::ContactSurface surface{mesh};
  const StarSearchOptions options{};
  const modeling::SharpEdges sharp_edges{mesh, modeling::analyzeTopology(mesh),
                                         modeling::ContactSurface::kDefaultCreaseAngle,
                                         2.0 * options.min_edge_distance};
  const StarSearch search{surface, sharp_edges, Eigen::Vector3d::Zero(), options};
  const Eigen::Vector3d plane_normal = Eigen::Vector3d(0.2, -0.3, 1.0).normalized();
  const Eigen::Vector3d first = Eigen::Vector3d(1.0, 0.4, 0.1);

  // The regular star about the ball's centre, its fingertips seated.
  StarGrasp centred() const {
    const auto found = search.seated(regularStar(Eigen::Vector3d::Zero(), plane_normal, first));
    EXPECT_TRUE(found);
    return found.value_or(StarGrasp{});
  }
};

}  // namespace srps::grasping::test
