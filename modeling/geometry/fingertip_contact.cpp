#include "modeling/geometry/fingertip_contact.hpp"

#include <stdexcept>
#include <string>

namespace srps::modeling {

ContactSurface::ContactSurface(Mesh mesh, double crease_angle)
    : mesh_(std::move(mesh)),
      caster_(mesh_),
      corner_normals_(creasedCornerNormals(mesh_, crease_angle)) {}

std::optional<FingertipContact> ContactSurface::touch(const FingertipSphere& fingertip) const {
  if (!(fingertip.radius > 0.0) || !fingertip.centre.allFinite())
    throw std::invalid_argument(
        "fingertip contact: the sphere needs a finite centre and a positive radius, got radius " +
        std::to_string(fingertip.radius));
  // Unbounded: a centre that has sunk deeper than the radius is still in contact.
  const auto nearest = caster_.closestPoint(fingertip.centre);
  if (!nearest) return std::nullopt;
  const Eigen::Vector3d s =
      interpolatedNormal(mesh_, corner_normals_, nearest->triangle, nearest->barycentric);
  const double depth = fingertip.radius - (fingertip.centre - nearest->point).dot(s);
  if (!(depth > 0.0)) return std::nullopt;
  return FingertipContact{nearest->triangle, nearest->point, s, -depth * s, depth};
}

}  // namespace srps::modeling
