#include "modeling/world/collision_world.hpp"

#include <fcl/geometry/bvh/BVH_model.h>
#include <fcl/geometry/shape/box.h>
#include <fcl/geometry/shape/capsule.h>
#include <fcl/geometry/shape/cylinder.h>
#include <fcl/geometry/shape/halfspace.h>
#include <fcl/geometry/shape/sphere.h>
#include <fcl/math/bv/OBBRSS.h>
#include <fcl/narrowphase/collision.h>
#include <fcl/narrowphase/collision_object.h>
#include <fcl/narrowphase/distance.h>

#include <cmath>
#include <limits>
#include <stdexcept>
#include <vector>

namespace srps::modeling {
namespace {

using Geometry = std::shared_ptr<fcl::CollisionGeometryd>;

void requirePositive(double value, const std::string& what) {
  if (!(std::isfinite(value) && value > 0.0))
    throw std::invalid_argument(what + " must be positive and finite, got " +
                                std::to_string(value));
}

void requireFinite(const Eigen::Isometry3d& pose, const std::string& what) {
  if (!pose.matrix().allFinite()) throw std::invalid_argument(what + ": the pose is not finite");
}

// FCL's capsule is centred at its frame's origin along z.
fcl::CollisionObjectd capsuleObject(const Capsule& capsule) {
  const Eigen::Vector3d axis = capsule.b - capsule.a;
  const double length = axis.norm();
  Eigen::Isometry3d pose = Eigen::Isometry3d::Identity();
  pose.translation() = 0.5 * (capsule.a + capsule.b);
  if (length > 0.0)
    pose.linear() = Eigen::Quaterniond::FromTwoVectors(Eigen::Vector3d::UnitZ(), axis / length)
                        .toRotationMatrix();
  return fcl::CollisionObjectd(std::make_shared<fcl::Capsuled>(capsule.radius, length), pose);
}

fcl::CollisionObjectd probeObject(const ProbeShape& probe) {
  if (const auto* capsule = std::get_if<Capsule>(&probe)) {
    if (!capsule->a.allFinite() || !capsule->b.allFinite() || !(capsule->radius > 0.0))
      throw std::invalid_argument(
          "collision probe: a capsule needs finite ends and a positive radius");
    return capsuleObject(*capsule);
  }
  if (const auto* sphere = std::get_if<Sphere>(&probe)) {
    if (!sphere->centre.allFinite() || !(sphere->radius > 0.0))
      throw std::invalid_argument(
          "collision probe: a sphere needs a finite centre and a positive radius");
    Eigen::Isometry3d pose = Eigen::Isometry3d::Identity();
    pose.translation() = sphere->centre;
    return fcl::CollisionObjectd(std::make_shared<fcl::Sphered>(sphere->radius), pose);
  }
  const auto& box = std::get<OrientedBox>(probe);
  if (!box.world_T_box.matrix().allFinite() || !(box.half_extents.minCoeff() > 0.0))
    throw std::invalid_argument("collision probe: a box needs a finite pose and positive extents");
  return fcl::CollisionObjectd(std::make_shared<fcl::Boxd>(2.0 * box.half_extents),
                               box.world_T_box);
}

}  // namespace

struct CollisionWorld::Impl {
  struct Body {
    std::string name;
    Geometry geometry;
    // Built once: FCL recomputes a geometry's bounding box (every vertex of a mesh) whenever a
    // collision object is made of it.
    std::unique_ptr<fcl::CollisionObjectd> object;
    bool is_half_space = false;
    // Meshes only: their triangles in their own frame, for estimateClearance.
    std::unique_ptr<RayCaster> caster;
    Eigen::Isometry3d body_T_world = Eigen::Isometry3d::Identity();
  };
  std::vector<Body> bodies;

  std::size_t add(const std::string& name, Geometry geometry, const Eigen::Isometry3d& pose,
                  bool half_space = false) {
    auto object = std::make_unique<fcl::CollisionObjectd>(geometry, pose);
    bodies.push_back({name, std::move(geometry), std::move(object), half_space, nullptr,
                      Eigen::Isometry3d::Identity()});
    return bodies.size() - 1;
  }
};

CollisionWorld::CollisionWorld() : impl_(std::make_unique<Impl>()) {}
CollisionWorld::~CollisionWorld() = default;
CollisionWorld::CollisionWorld(CollisionWorld&&) noexcept = default;
CollisionWorld& CollisionWorld::operator=(CollisionWorld&&) noexcept = default;

std::size_t CollisionWorld::addMesh(const std::string& name, const Mesh& mesh,
                                    const Eigen::Isometry3d& world_T_mesh) {
  if (mesh.triangles.empty())
    throw std::invalid_argument("collision body '" + name + "': the mesh has no triangles");
  requireFinite(world_T_mesh, "collision body '" + name + "'");
  if (const std::string problem = meshDataProblem(mesh); !problem.empty())
    throw std::invalid_argument("collision body '" + name + "': " + problem);
  auto model = std::make_shared<fcl::BVHModel<fcl::OBBRSSd>>();
  model->beginModel(static_cast<int>(mesh.triangles.size()),
                    static_cast<int>(mesh.vertices.size()));
  std::vector<fcl::Vector3d> points(mesh.vertices.begin(), mesh.vertices.end());
  std::vector<fcl::Triangle> triangles;
  triangles.reserve(mesh.triangles.size());
  for (const Eigen::Vector3i& tri : mesh.triangles) triangles.emplace_back(tri[0], tri[1], tri[2]);
  model->addSubModel(points, triangles);
  model->endModel();
  const std::size_t index = impl_->add(name, model, world_T_mesh);
  impl_->bodies[index].caster = std::make_unique<RayCaster>(mesh);
  impl_->bodies[index].body_T_world = world_T_mesh.inverse();
  return index;
}

std::size_t CollisionWorld::addBox(const std::string& name, const OrientedBox& box) {
  for (int k = 0; k < 3; ++k)
    requirePositive(box.half_extents[k], "collision body '" + name + "': box half extent");
  requireFinite(box.world_T_box, "collision body '" + name + "'");
  return impl_->add(name, std::make_shared<fcl::Boxd>(2.0 * box.half_extents), box.world_T_box);
}

std::size_t CollisionWorld::addCylinder(const std::string& name, const Cylinder& cylinder) {
  requirePositive(cylinder.radius, "collision body '" + name + "': cylinder radius");
  requirePositive(cylinder.length, "collision body '" + name + "': cylinder length");
  requireFinite(cylinder.world_T_cylinder, "collision body '" + name + "'");
  return impl_->add(name, std::make_shared<fcl::Cylinderd>(cylinder.radius, cylinder.length),
                    cylinder.world_T_cylinder);
}

std::size_t CollisionWorld::addHalfSpace(const std::string& name, const HalfSpace& half_space) {
  const double length = half_space.normal.norm();
  if (!(length > 0.0) || !std::isfinite(length) || !std::isfinite(half_space.offset))
    throw std::invalid_argument("collision body '" + name +
                                "': a half-space needs a non-zero finite normal");
  return impl_->add(
      name,
      std::make_shared<fcl::Halfspaced>(half_space.normal / length, half_space.offset / length),
      Eigen::Isometry3d::Identity(), true);
}

std::size_t CollisionWorld::size() const { return impl_->bodies.size(); }

const std::string& CollisionWorld::name(std::size_t body) const {
  return impl_->bodies.at(body).name;
}

bool CollisionWorld::isHalfSpace(std::size_t body) const {
  return impl_->bodies.at(body).is_half_space;
}

AlignedBox CollisionWorld::bounds(std::size_t body) const {
  const Impl::Body& b = impl_->bodies.at(body);
  if (b.is_half_space) {
    const double inf = std::numeric_limits<double>::infinity();
    return {Eigen::Vector3d::Constant(-inf), Eigen::Vector3d::Constant(inf)};
  }
  const fcl::AABBd& box = b.object->getAABB();
  return {box.min_, box.max_};
}

void CollisionWorld::setPose(std::size_t body, const Eigen::Isometry3d& world_T_body) {
  Impl::Body& b = impl_->bodies.at(body);
  if (b.is_half_space)
    throw std::invalid_argument("collision body '" + b.name + "': a half-space cannot move");
  requireFinite(world_T_body, "collision body '" + b.name + "'");
  b.object->setTransform(world_T_body);
  b.object->computeAABB();
  if (b.caster) b.body_T_world = world_T_body.inverse();
}

const Eigen::Isometry3d& CollisionWorld::pose(std::size_t body) const {
  return impl_->bodies.at(body).object->getTransform();
}

bool CollisionWorld::bodiesOverlap(std::size_t first, std::size_t second) const {
  const Impl::Body& a = impl_->bodies.at(first);
  const Impl::Body& b = impl_->bodies.at(second);
  fcl::CollisionRequestd request;
  request.gjk_solver_type = fcl::GST_INDEP;
  fcl::CollisionResultd result;
  fcl::collide(a.object.get(), b.object.get(), request, result);
  return result.isCollision();
}

bool CollisionWorld::overlaps(const ProbeShape& probe, std::size_t body) const {
  const Impl::Body& b = impl_->bodies.at(body);
  const fcl::CollisionObjectd probe_object = probeObject(probe);
  fcl::CollisionRequestd request;
  request.gjk_solver_type = fcl::GST_INDEP;
  fcl::CollisionResultd result;
  fcl::collide(&probe_object, b.object.get(), request, result);
  return result.isCollision();
}

Proximity CollisionWorld::proximity(const ProbeShape& probe, std::size_t body) const {
  const Impl::Body& b = impl_->bodies.at(body);
  Proximity proximity;
  proximity.body = body;
  if (b.is_half_space) {
    // FCL has no distance to a half-space; it is the probe's lowest point above the plane.
    const auto& plane = static_cast<const fcl::Halfspaced&>(*b.geometry);
    double lowest = 0.0;
    if (const auto* capsule = std::get_if<Capsule>(&probe)) {
      lowest = std::min(plane.n.dot(capsule->a), plane.n.dot(capsule->b)) - capsule->radius;
    } else if (const auto* sphere = std::get_if<Sphere>(&probe)) {
      lowest = plane.n.dot(sphere->centre) - sphere->radius;
    } else {
      const auto& box = std::get<OrientedBox>(probe);
      const Eigen::Vector3d local = box.world_T_box.linear().transpose() * plane.n;
      lowest = plane.n.dot(box.world_T_box.translation()) - local.cwiseAbs().dot(box.half_extents);
    }
    const double clearance = lowest - plane.d;
    proximity.overlapping = clearance <= 0.0;
    proximity.distance = std::max(clearance, 0.0);
    return proximity;
  }
  const fcl::CollisionObjectd probe_object = probeObject(probe);
  if (overlaps(probe, body)) {
    proximity.overlapping = true;
    proximity.distance = 0.0;
    return proximity;
  }
  // libccd's GJK, not FCL's own: on a phalanx 1-30 mm from a mesh the latter comes out up to
  // 45 µm long (tests/bench/fcl_distance_bench.cpp), and a clearance must not be overstated. At
  // libccd's default tolerance (1e-6) it still came out 2.9 µm long on a clang build; at 1e-8 it
  // agrees with an exact feature-by-feature distance to well under a micrometre.
  fcl::DistanceRequestd request;
  request.gjk_solver_type = fcl::GST_LIBCCD;
  request.distance_tolerance = kDistanceTolerance;
  fcl::DistanceResultd result;
  fcl::distance(&probe_object, b.object.get(), request, result);
  proximity.distance = std::max(result.min_distance, 0.0);
  return proximity;
}

double CollisionWorld::estimateClearance(const ProbeShape& probe, std::size_t body,
                                         double cap) const {
  const Impl::Body& b = impl_->bodies.at(body);
  if (!b.caster) {
    const Proximity exact = proximity(probe, body);
    return exact.overlapping ? -1.0 : std::min(exact.distance, cap);
  }
  double margin = 0.0;
  std::vector<Eigen::Vector3d> points;
  if (const auto* capsule = std::get_if<Capsule>(&probe)) {
    points = {capsule->a, capsule->b, 0.5 * (capsule->a + capsule->b)};
    margin = capsule->radius;
  } else if (const auto* sphere = std::get_if<Sphere>(&probe)) {
    points = {sphere->centre};
    margin = sphere->radius;
  } else {
    const auto& box = std::get<OrientedBox>(probe);
    points = {box.world_T_box.translation()};
    margin = box.half_extents.norm();
  }
  double nearest = cap;
  for (const Eigen::Vector3d& point : points) {
    const auto closest = b.caster->closestPoint(b.body_T_world * point, nearest + margin);
    if (closest) nearest = std::min(nearest, closest->distance - margin);
  }
  return nearest;
}

double CollisionWorld::distanceLowerBound(const ProbeShape& probe, std::size_t body, double cap,
                                          double spacing) const {
  const Impl::Body& b = impl_->bodies.at(body);
  const auto* capsule = std::get_if<Capsule>(&probe);
  const auto* sphere = std::get_if<Sphere>(&probe);
  if (!b.caster || !(capsule || sphere)) return std::min(proximity(probe, body).distance, cap);
  std::vector<Eigen::Vector3d> points;
  double margin = 0.0;
  if (sphere) {
    points = {sphere->centre};
    margin = sphere->radius;
  } else {
    const double length = (capsule->b - capsule->a).norm();
    const int gaps = std::max(1, static_cast<int>(std::ceil(length / spacing)));
    for (int k = 0; k <= gaps; ++k)
      points.push_back(capsule->a + (capsule->b - capsule->a) * (static_cast<double>(k) / gaps));
    margin = capsule->radius + 0.5 * length / gaps;
  }
  double nearest = cap;
  int hint = -1;
  for (const Eigen::Vector3d& point : points) {
    const auto closest = b.caster->closestPoint(b.body_T_world * point, nearest + margin, hint);
    if (!closest) continue;
    hint = closest->triangle;
    nearest = std::min(nearest, closest->distance - margin);
  }
  // Near the surface the sampling's slack matters (a proof needs a millimetre or two): FCL's exact
  // distance there.
  if (capsule && nearest < spacing) return std::min(proximity(probe, body).distance, cap);
  return std::max(nearest, 0.0);
}

Proximity CollisionWorld::nearest(const ProbeShape& probe) const {
  Proximity best;
  best.distance = std::numeric_limits<double>::infinity();
  for (std::size_t body = 0; body < impl_->bodies.size(); ++body) {
    const Proximity candidate = proximity(probe, body);
    if (candidate.distance < best.distance || (candidate.overlapping && !best.overlapping))
      best = candidate;
    if (best.overlapping) break;
  }
  return best;
}

}  // namespace srps::modeling
