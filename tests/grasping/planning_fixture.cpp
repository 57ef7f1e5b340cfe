#include "tests/grasping/planning_fixture.hpp"

#include "grasping/grasp_quality.hpp"
#include "modeling/geometry/mesh_measures.hpp"
#include "modeling/geometry/mesh_topology.hpp"
#include "modeling/world/shape_distance.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <limits>

namespace srps::grasping::test {
namespace {

// Distance from a point to a triangle, by its Voronoi regions (written for the tests, not shared
// with the library).
double pointTriangleDistance(const Eigen::Vector3d& p, const Eigen::Vector3d& a, const Eigen::Vector3d& b,
                             const Eigen::Vector3d& c) {
  const auto segment = [](const Eigen::Vector3d& q, const Eigen::Vector3d& u, const Eigen::Vector3d& v) {
    const Eigen::Vector3d d = v - u;
    const double t = d.squaredNorm() > 0.0 ? std::clamp((q - u).dot(d) / d.squaredNorm(), 0.0, 1.0) : 0.0;
    return (u + t * d - q).norm();
  };
  const Eigen::Vector3d n = (b - a).cross(c - a);
  if (n.squaredNorm() > 0.0) {
    const Eigen::Vector3d projected = p - n * ((p - a).dot(n) / n.squaredNorm());
    const bool inside = (b - a).cross(projected - a).dot(n) >= 0.0 && (c - b).cross(projected - b).dot(n) >= 0.0 &&
                        (a - c).cross(projected - c).dot(n) >= 0.0;
    if (inside) return (projected - p).norm();
  }
  return std::min({segment(p, a, b), segment(p, b, c), segment(p, c, a)});
}

// Distance from a point to the nearest edge whose dihedral angle exceeds the crease angle.
double sharpEdgeDistance(const modeling::Mesh& mesh, const modeling::MeshTopology& topology, const Eigen::Vector3d& p) {
  double best = std::numeric_limits<double>::infinity();
  const double cos_crease = std::cos(modeling::ContactSurface::kDefaultCreaseAngle);
  for (const auto& edge : topology.edges) {
    bool sharp = edge.triangles.size() != 2;
    if (!sharp) {
      const Eigen::Vector3d n0 = mesh.areaNormal(static_cast<std::size_t>(edge.triangles[0])).normalized();
      const Eigen::Vector3d n1 = mesh.areaNormal(static_cast<std::size_t>(edge.triangles[1])).normalized();
      sharp = n0.dot(n1) < cos_crease;
    }
    if (!sharp) continue;
    const Eigen::Vector3d& a = mesh.vertices[static_cast<std::size_t>(edge.a)];
    const Eigen::Vector3d& b = mesh.vertices[static_cast<std::size_t>(edge.b)];
    best = std::min(best, modeling::segmentDistance(p, p, a, b));
  }
  return best;
}

}  // namespace

double meshDistance(const modeling::Mesh& mesh, const Eigen::Vector3d& p) {
  double best = std::numeric_limits<double>::infinity();
  for (std::size_t t = 0; t < mesh.triangles.size(); ++t)
    best = std::min(best, pointTriangleDistance(p, mesh.corner(t, 0), mesh.corner(t, 1), mesh.corner(t, 2)));
  return best;
}

void expectValidGrasp(const PlanningScene& scene, const PlannedGrasp& planned, const GraspPlanningOptions& options,
                      const std::string& label) {
  SCOPED_TRACE(label);
  const modeling::Mesh& mesh = scene.surface->mesh();
  const modeling::AlignedBox box = modeling::boundingBox(mesh);
  const double size = (box.max - box.min).norm();
  const double r = scene.hand.tipRadius();

  // Force closure under the reference evaluation (one Qhull call on every wrench), with the ε the
  // planner ranked by.
  EvaluationOptions reference;
  reference.edges = options.friction_edges;
  const GraspQuality quality = evaluateGraspOneCall(planned.grasp, reference);
  EXPECT_TRUE(quality.force_closure);
  EXPECT_NEAR(quality.epsilon, planned.quality.epsilon, 1e-9);
  EXPECT_GT(quality.epsilon, 0.0);

  ASSERT_EQ(planned.seats.size(), scene.hand.fingerCount());
  ASSERT_EQ(planned.hand.configuration.fingers.size(), scene.hand.fingerCount());
  std::size_t contacts = 0;
  const modeling::MeshTopology topology = modeling::analyzeTopology(mesh);
  for (std::size_t k = 0; k < planned.seats.size(); ++k) {
    const FingertipSeat& seat = planned.seats[k];
    contacts += seat.contacts.size();
    // b) reachable: the joints are within the limits and put the fingertip on its seat.
    const modeling::FingerJoints& q = planned.hand.configuration.fingers[k];
    EXPECT_TRUE(scene.hand.withinLimits(k, q, 1e-12)) << "finger " << k << " q " << q.transpose();
    const Eigen::Vector3d tip = planned.hand.world_T_palm * scene.hand.tipCentre(k, q);
    EXPECT_LT((tip - seat.centre).norm(), 1e-3) << "finger " << k;
    // The fingertip sphere touches the surface at its contacts and cuts into it nowhere.
    EXPECT_GT(meshDistance(mesh, seat.centre), r - 1e-6 * size) << "finger " << k;
    for (const Contact& c : seat.contacts) {
      EXPECT_LT(meshDistance(mesh, c.position), 1e-6 * size) << "finger " << k;
      EXPECT_NEAR((c.position - seat.centre).norm(), r, 1e-6 * size);
      EXPECT_LT((c.normal - (c.position - seat.centre).normalized()).norm(), 1e-6);
      EXPECT_DOUBLE_EQ(c.mu, options.mu);
      // c) not too close to an edge, for fingertips on faces (a corner seat sits against edges).
      if (seat.corner_vertex < 0) {
        EXPECT_GE(sharpEdgeDistance(mesh, topology, c.position), options.star.min_edge_distance - 1e-9);
      }
      if (scene.support_z) {
        EXPECT_GT(c.position.z(), *scene.support_z + options.support_exclusion - 1e-9);
      }
    }
    // a) fingertips apart.
    for (std::size_t j = k + 1; j < planned.seats.size(); ++j)
      EXPECT_GE((planned.seats[j].centre - seat.centre).norm(), options.star.min_tip_separation - 1e-9);
  }
  EXPECT_EQ(contacts, planned.grasp.contacts.size());

  // Each place of a finger's region: the fingertip rests on the surface there, meets criterion c)
  // and the support, and moved there alone it leaves the grasp force closure under the reference
  // evaluation.
  ASSERT_TRUE(planned.regions.empty() || planned.regions.size() == planned.seats.size());
  for (std::size_t k = 0; k < planned.regions.size(); ++k) {
    for (const FingertipSeat& place : planned.regions[k]) {
      ASSERT_EQ(place.contacts.size(), 1u);
      const Contact& c = place.contacts.front();
      EXPECT_LT(meshDistance(mesh, c.position), 1e-6 * size) << "finger " << k << " region";
      EXPECT_GT(meshDistance(mesh, place.centre), r - 1e-6 * size) << "finger " << k << " region";
      EXPECT_GE(sharpEdgeDistance(mesh, topology, c.position), options.star.min_edge_distance - 1e-9);
      if (scene.support_z) {
        EXPECT_GT(c.position.z(), *scene.support_z + options.support_exclusion - 1e-9);
      }
      EXPECT_GT((c.position - planned.seats[k].contacts.front().position).norm(), options.duplicate_distance * 0.5);
      Grasp moved = planned.grasp;
      moved.contacts[k] = c;
      EXPECT_TRUE(evaluateGraspOneCall(moved, reference).force_closure) << "finger " << k << " region";
    }
  }

  // No part of the hand but the fingertips touches the object (or the support); fingers clear of
  // each other.
  // The clearance the grasp reports is kept by every part, measured exactly (FCL distances), and
  // is at least the placement's minimum.
  const modeling::HandBodies bodies = scene.hand.bodies(planned.hand.world_T_palm, planned.hand.configuration);
  const double kept = planned.hand.min_clearance;
  EXPECT_GE(kept, options.palm.min_clearance);
  EXPECT_LE(kept, options.palm.clearance_cap);
  for (std::size_t body = 0; body < scene.world.size(); ++body) {
    const modeling::Proximity palm = scene.world.proximity(bodies.palm, body);
    EXPECT_FALSE(palm.overlapping) << "palm against " << scene.world.name(body);
    EXPECT_GE(palm.distance, kept - 1e-9) << "palm against " << scene.world.name(body);
    for (const auto& phalanx : bodies.phalanges) {
      const modeling::Proximity p = scene.world.proximity(phalanx.capsule, body);
      EXPECT_FALSE(p.overlapping) << phalanx.segment << " against " << scene.world.name(body);
      EXPECT_GE(p.distance, kept - 1e-9) << phalanx.segment << " against " << scene.world.name(body);
    }
    if (body == scene.object_body) continue;
    for (const auto& tip : bodies.fingertips) {
      const modeling::Proximity p = scene.world.proximity(tip.sphere, body);
      EXPECT_FALSE(p.overlapping) << tip.segment;
      EXPECT_GE(p.distance, kept - 1e-9) << tip.segment << " against " << scene.world.name(body);
    }
  }
  const std::size_t per_finger = bodies.phalanges.size() / scene.hand.fingerCount();
  for (std::size_t i = 0; i < bodies.phalanges.size(); ++i)
    for (std::size_t j = i + 1; j < bodies.phalanges.size(); ++j)
      if (i / per_finger != j / per_finger) {
        EXPECT_GT(modeling::clearance(bodies.phalanges[i].capsule, bodies.phalanges[j].capsule), 0.0)
            << bodies.phalanges[i].segment << " against " << bodies.phalanges[j].segment;
      }
}

}  // namespace srps::grasping::test
