#pragma once

#include "modeling/geometry/mesh.hpp"
#include "modeling/geometry/ray_caster.hpp"
#include "modeling/geometry/vertex_normals.hpp"

#include <Eigen/Core>

#include <optional>
#include <vector>

namespace srps::modeling {

// A hemispherical fingertip, treated as a sphere for contact computations (§2).
struct FingertipSphere {
  Eigen::Vector3d centre = Eigen::Vector3d::Zero();
  double radius = 0.0;
};

// The fingertip touching one triangle of the object (§2 assumes at most one at a time: the
// nearest).
struct FingertipContact {
  int triangle = -1;
  Eigen::Vector3d surface_point = Eigen::Vector3d::Zero();  // nearest point of the mesh
  Eigen::Vector3d normal = Eigen::Vector3d::Zero();         // s of eq. (1), unit, outward
  // p of eq. (2): along s, from the surface to the deepest point of the finger, so it points
  // into the object; its length is the penetration depth.
  Eigen::Vector3d penetration = Eigen::Vector3d::Zero();
  double depth = 0.0;
};

// The object a fingertip can touch: its mesh, a BVH over it and the normals of eq. (1), built
// once and queried many times by the simulator and the grasp planner.
class ContactSurface {
 public:
  // Dihedral angles sharper than this are edges of a flat-faced part, not tessellated curvature.
  static constexpr double kDefaultCreaseAngle = 0.5235987755982988;  // 30°

  explicit ContactSurface(Mesh mesh, double crease_angle = kDefaultCreaseAngle);

  const Mesh& mesh() const { return mesh_; }
  const RayCaster& caster() const { return caster_; }
  const CornerNormals& cornerNormals() const { return corner_normals_; }

  // The contact of a fingertip sphere with the surface, or nullopt when they do not touch.
  // Depth is measured along the eq. (1) normal s at the nearest surface point q:
  // depth = r − (c − q)·s, which is r − distance on a flat face and grows past r once the
  // centre has gone under the surface.
  std::optional<FingertipContact> touch(const FingertipSphere& fingertip) const;

 private:
  Mesh mesh_;
  RayCaster caster_;
  CornerNormals corner_normals_;
};

}  // namespace srps::modeling
