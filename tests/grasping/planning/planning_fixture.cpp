#include "tests/grasping/planning/planning_fixture.hpp"

#include "grasping/evaluation/grasp_quality.hpp"
#include "modeling/geometry/mesh_measures.hpp"
#include "modeling/geometry/mesh_topology.hpp"
#include "modeling/world/shape_distance.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>
#include <random>
#include <vector>

namespace srps::grasping::test {
namespace {

// Distance from a point to a triangle, by its Voronoi regions (written for the tests, not shared
// with the library).
double pointTriangleDistance(const Eigen::Vector3d& p, const Eigen::Vector3d& a,
                             const Eigen::Vector3d& b, const Eigen::Vector3d& c) {
  const auto segment = [](const Eigen::Vector3d& q, const Eigen::Vector3d& u,
                          const Eigen::Vector3d& v) {
    const Eigen::Vector3d d = v - u;
    const double t =
        d.squaredNorm() > 0.0 ? std::clamp((q - u).dot(d) / d.squaredNorm(), 0.0, 1.0) : 0.0;
    return (u + t * d - q).norm();
  };
  const Eigen::Vector3d n = (b - a).cross(c - a);
  if (n.squaredNorm() > 0.0) {
    const Eigen::Vector3d projected = p - n * ((p - a).dot(n) / n.squaredNorm());
    const bool inside = (b - a).cross(projected - a).dot(n) >= 0.0 &&
                        (c - b).cross(projected - b).dot(n) >= 0.0 &&
                        (a - c).cross(projected - c).dot(n) >= 0.0;
    if (inside) return (projected - p).norm();
  }
  return std::min({segment(p, a, b), segment(p, b, c), segment(p, c, a)});
}

// Distance from a point to the nearest edge whose dihedral angle exceeds the crease angle.
double sharpEdgeDistance(const modeling::Mesh& mesh, const modeling::MeshTopology& topology,
                         const Eigen::Vector3d& p) {
  double best = std::numeric_limits<double>::infinity();
  const double cos_crease = std::cos(modeling::ContactSurface::kDefaultCreaseAngle);
  for (const auto& edge : topology.edges) {
    bool sharp = edge.triangles.size() != 2;
    if (!sharp) {
      const Eigen::Vector3d n0 =
          mesh.areaNormal(static_cast<std::size_t>(edge.triangles[0])).normalized();
      const Eigen::Vector3d n1 =
          mesh.areaNormal(static_cast<std::size_t>(edge.triangles[1])).normalized();
      sharp = n0.dot(n1) < cos_crease;
    }
    if (!sharp) continue;
    const Eigen::Vector3d& a = mesh.vertices[static_cast<std::size_t>(edge.a)];
    const Eigen::Vector3d& b = mesh.vertices[static_cast<std::size_t>(edge.b)];
    best = std::min(best, modeling::segmentDistance(p, p, a, b));
  }
  return best;
}

// Distance from a point to a solid box.
double pointBoxDistance(const Eigen::Vector3d& p, const modeling::OrientedBox& box) {
  const Eigen::Vector3d local = box.world_T_box.inverse() * p;
  return (local.cwiseAbs() - box.half_extents).cwiseMax(0.0).norm();
}

// The least distance between a hand part and one triangle of the object, computed feature by
// feature as above (valid while they do not meet, which a placed hand's parts never do).
double partTriangleDistance(const modeling::ProbeShape& part, const Eigen::Vector3d& a,
                            const Eigen::Vector3d& b, const Eigen::Vector3d& c) {
  if (const auto* sphere = std::get_if<modeling::Sphere>(&part))
    return pointTriangleDistance(sphere->centre, a, b, c) - sphere->radius;
  if (const auto* capsule = std::get_if<modeling::Capsule>(&part))
    return std::min({pointTriangleDistance(capsule->a, a, b, c),
                     pointTriangleDistance(capsule->b, a, b, c),
                     modeling::segmentDistance(capsule->a, capsule->b, a, b),
                     modeling::segmentDistance(capsule->a, capsule->b, b, c),
                     modeling::segmentDistance(capsule->a, capsule->b, c, a)}) -
           capsule->radius;
  // Two convex solids that do not meet are nearest at a vertex of one and the other, or at two
  // edges.
  const auto& box = std::get<modeling::OrientedBox>(part);
  std::array<Eigen::Vector3d, 8> corners;
  for (int k = 0; k < 8; ++k) {
    const Eigen::Vector3d sign((k & 1) ? 1.0 : -1.0, (k & 2) ? 1.0 : -1.0, (k & 4) ? 1.0 : -1.0);
    corners[static_cast<std::size_t>(k)] = box.world_T_box * sign.cwiseProduct(box.half_extents);
  }
  double best =
      std::min({pointBoxDistance(a, box), pointBoxDistance(b, box), pointBoxDistance(c, box)});
  for (const Eigen::Vector3d& corner : corners)
    best = std::min(best, pointTriangleDistance(corner, a, b, c));
  for (std::size_t i = 0; i < 8; ++i)
    for (std::size_t bit : {1u, 2u, 4u})
      if (!(i & bit))
        for (const auto& [u, v] : {std::pair{a, b}, std::pair{b, c}, std::pair{c, a}})
          best = std::min(best, modeling::segmentDistance(corners[i], corners[i | bit], u, v));
  return best;
}

// A part's height above the support plane z = support_z, less its extent below its centre line.
double heightAboveSupport(const modeling::ProbeShape& part, double support_z) {
  if (const auto* sphere = std::get_if<modeling::Sphere>(&part))
    return sphere->centre.z() - sphere->radius - support_z;
  if (const auto* capsule = std::get_if<modeling::Capsule>(&part))
    return std::min(capsule->a.z(), capsule->b.z()) - capsule->radius - support_z;
  const auto& box = std::get<modeling::OrientedBox>(part);
  const Eigen::Vector3d down = box.world_T_box.linear().transpose() * Eigen::Vector3d::UnitZ();
  return box.world_T_box.translation().z() - down.cwiseAbs().dot(box.half_extents) - support_z;
}

}  // namespace

double independentClearance(const PlanningScene& scene, const modeling::HandBodies& bodies) {
  const modeling::Mesh& mesh = scene.surface->mesh();
  std::vector<std::pair<modeling::ProbeShape, bool>> parts{
      {bodies.palm, false}};  // (part, rests on the object)
  for (const auto& phalanx : bodies.phalanges) parts.emplace_back(phalanx.capsule, false);
  for (const auto& tip : bodies.fingertips) parts.emplace_back(tip.sphere, true);
  double least = std::numeric_limits<double>::infinity();
  for (const auto& [part, rests] : parts) {
    if (scene.support_z) least = std::min(least, heightAboveSupport(part, *scene.support_z));
    if (rests) continue;
    for (std::size_t t = 0; t < mesh.triangles.size(); ++t)
      least = std::min(least, partTriangleDistance(part, mesh.corner(t, 0), mesh.corner(t, 1),
                                                   mesh.corner(t, 2)));
  }
  return least;
}

double meshDistance(const modeling::Mesh& mesh, const Eigen::Vector3d& p) {
  double best = std::numeric_limits<double>::infinity();
  for (std::size_t t = 0; t < mesh.triangles.size(); ++t)
    best = std::min(
        best, pointTriangleDistance(p, mesh.corner(t, 0), mesh.corner(t, 1), mesh.corner(t, 2)));
  return best;
}

void expectValidGrasp(const PlanningScene& scene, const PlannedGrasp& planned,
                      const GraspPlanningOptions& options, const std::string& label) {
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
        EXPECT_GE(sharpEdgeDistance(mesh, topology, c.position),
                  options.star.min_edge_distance - 1e-9);
      }
      if (scene.support_z) {
        EXPECT_GT(c.position.z(), *scene.support_z + options.support_exclusion - 1e-9);
      }
    }
    // a) fingertips apart.
    for (std::size_t j = k + 1; j < planned.seats.size(); ++j)
      EXPECT_GE((planned.seats[j].centre - seat.centre).norm(),
                options.star.min_tip_separation - 1e-9);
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
      EXPECT_GE(sharpEdgeDistance(mesh, topology, c.position),
                options.star.min_edge_distance - 1e-9);
      if (scene.support_z) {
        EXPECT_GT(c.position.z(), *scene.support_z + options.support_exclusion - 1e-9);
      }
      EXPECT_GT((c.position - planned.seats[k].contacts.front().position).norm(),
                options.duplicate_distance * 0.5);
      Grasp moved = planned.grasp;
      moved.contacts[k] = c;
      EXPECT_TRUE(evaluateGraspOneCall(moved, reference).force_closure)
          << "finger " << k << " region";
    }
  }

  // The type: a form grasp holds without friction. Its ε at μ = 0 is at most the support function
  // of the frictionless contact wrenches in any direction (sampled here, without the hull).
  if (planned.type == GraspType::form) {
    EXPECT_GT(planned.form_epsilon, 0.0);
    std::vector<Eigen::Matrix<double, 6, 1>> wrenches;
    double reach = 0.0;
    for (const Contact& c : planned.grasp.contacts)
      reach = std::max(reach, (c.position - planned.grasp.centre_of_mass).norm());
    for (const Contact& c : planned.grasp.contacts) {
      Eigen::Matrix<double, 6, 1> w;
      w << c.normal, (c.position - planned.grasp.centre_of_mass).cross(c.normal) / reach;
      wrenches.push_back(w);
    }
    std::mt19937 rng(5);
    std::normal_distribution<double> g;
    for (int k = 0; k < 5000; ++k) {
      Eigen::Matrix<double, 6, 1> u;
      for (int i = 0; i < 6; ++i) u[i] = g(rng);
      u.normalize();
      double support = -std::numeric_limits<double>::infinity();
      for (const auto& w : wrenches) support = std::max(support, u.dot(w));
      ASSERT_GE(support, planned.form_epsilon - 1e-9) << "direction " << k;
    }
  }
  // Eq. (4) where the planner says it holds: the star centre lies in the contacts' plane, inside
  // their triangle, and the push from each contact towards it is within the contact's cone.
  if (planned.equilibrium && planned.equilibrium->holds()) {
    const auto& cs = planned.grasp.contacts;
    ASSERT_EQ(cs.size(), 3u);
    const Eigen::Vector3d centre = *planned.grasp.star_centre;
    const Eigen::Vector3d normal =
        (cs[1].position - cs[0].position).cross(cs[2].position - cs[0].position);
    EXPECT_LT(std::abs(normal.normalized().dot(centre - cs[0].position)), 1e-9 * size);
    for (std::size_t i = 0; i < 3; ++i) {
      const Eigen::Vector3d& a = cs[i].position;
      const Eigen::Vector3d& b = cs[(i + 1) % 3].position;
      EXPECT_GT((b - a).cross(centre - a).dot(normal), 0.0)
          << "the centre is outside the contacts' triangle";
      const Eigen::Vector3d push = (centre - a).normalized();
      EXPECT_LE(std::acos(std::clamp(push.dot(cs[i].normal), -1.0, 1.0)),
                std::atan(cs[i].mu) + 1e-9);
    }
  }

  // No part of the hand but the fingertips touches the object (or the support); fingers clear of
  // each other.
  // The clearance the grasp reports is the least distance of any part to any body (the fingertips
  // to all but the object), as computed here feature by feature without FCL, and at least the
  // placement's minimum.
  const modeling::HandBodies bodies =
      scene.hand.bodies(planned.hand.world_T_palm, planned.hand.configuration);
  const double kept = planned.hand.min_clearance;
  EXPECT_GE(kept, options.palm.min_clearance - 1e-9);
  // FCL's libccd solver stops within its distance tolerance of 1e-6 m.
  EXPECT_NEAR(kept, independentClearance(scene, bodies), 2e-6)
      << "nearest: " << planned.hand.nearest_part << " to " << planned.hand.nearest_body;
  for (std::size_t body = 0; body < scene.world.size(); ++body) {
    const modeling::Proximity palm = scene.world.proximity(bodies.palm, body);
    EXPECT_FALSE(palm.overlapping) << "palm against " << scene.world.name(body);
    EXPECT_GE(palm.distance, kept - 1e-9) << "palm against " << scene.world.name(body);
    for (const auto& phalanx : bodies.phalanges) {
      const modeling::Proximity p = scene.world.proximity(phalanx.capsule, body);
      EXPECT_FALSE(p.overlapping) << phalanx.segment << " against " << scene.world.name(body);
      EXPECT_GE(p.distance, kept - 1e-9)
          << phalanx.segment << " against " << scene.world.name(body);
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
        EXPECT_GT(modeling::clearance(bodies.phalanges[i].capsule, bodies.phalanges[j].capsule),
                  0.0)
            << bodies.phalanges[i].segment << " against " << bodies.phalanges[j].segment;
      }
}

}  // namespace srps::grasping::test
