#pragma once

#include "grasping/evaluation/contact.hpp"
#include "modeling/geometry/concave_corners.hpp"
#include "modeling/geometry/fingertip_contact.hpp"

#include <Eigen/Core>

#include <optional>
#include <span>
#include <vector>

namespace srps::grasping {

// A hemispherical fingertip resting against the object: where its centre is, the contacts it
// makes (one on a smooth face; several in a concave corner, §4: "a concave corner ... can
// provide more than one contact point for a single fingertip") and the direction it pushes in.
struct FingertipSeat {
  Eigen::Vector3d centre = Eigen::Vector3d::Zero();
  Eigen::Vector3d approach = Eigen::Vector3d::UnitZ();  // unit, into the object
  std::vector<Contact> contacts;
  int corner_vertex = -1;  // the concave corner it sits in, if any
};

struct SeatOptions {
  double tip_radius = 0.012;
  double mu = 0.5;
  // A face within this distance of the sphere is touched (m).
  double touch_tolerance = 1e-8;
  // A corner seat must touch faces whose normals differ by at least this much (rad): otherwise
  // the sphere rests on one smooth patch and the "corner" is scan noise at the fingertip's scale.
  double min_corner_spread = 0.35;  // 20°
  // How far a fingertip settling onto a faceted surface may move its contact (m).
  double max_settling = 0.005;
  // How far the fingertip must be able to back out along the corner's normal unobstructed (m).
  double withdrawal = 0.04;
  // Faces the fingertip may not touch (near the support, marked untouchable); empty: none.
  std::vector<bool> excluded_triangles;

  bool touchable(int triangle) const {
    const auto t = static_cast<std::size_t>(triangle);
    return triangle >= 0 && (excluded_triangles.empty() ||
                             (t < excluded_triangles.size() && !excluded_triangles[t]));
  }
};

// The largest angle between two of the seat's contact normals (rad): 0 for a fingertip on one
// face, large for one wedged into a corner.
double contactSpread(const FingertipSeat& seat);

// How far `a` puts its fingertips from `b`'s: the largest distance from one of `a`'s centres to the
// nearest of `b`'s; +∞ when they have different numbers of fingertips.
double fingertipPlacesDistance(std::span<const FingertipSeat> a, std::span<const FingertipSeat> b);

// Whether two grasps put their fingertips in the same places: fingertipPlacesDistance(a, b) is at
// most `distance`. The planner keeps one grasp of such a pair.
bool sameFingertipPlaces(std::span<const FingertipSeat> a, std::span<const FingertipSeat> b,
                         double distance);

// The fingertip resting on the surface at (or, on a faceted surface, next to) a contact: started
// just over one radius out along the contact's normal and settled until the nearest surface point
// is exactly one radius away. The seat's single contact is that point, its normal the line to the
// centre. nullopt when the sphere cannot rest there (it keeps cutting into another part).
// `contact_triangle`, the face the contact lies on when known, only makes the search faster.
std::optional<FingertipSeat> seatOnContact(const modeling::ContactSurface& surface,
                                           const Contact& contact, const SeatOptions& options,
                                           int contact_triangle = -1);

// The fingertip pushed into a concave corner along the corner's vertex normal until it rests on
// the faces around it, with every face it touches as a contact. nullopt when the corner is not
// accessible to the fingertip: the sphere does not reach into it, touches only one smooth patch,
// or cannot be withdrawn along the normal.
std::optional<FingertipSeat> seatInCorner(const modeling::ContactSurface& surface,
                                          const modeling::ConcaveCorner& corner,
                                          const SeatOptions& options);

}  // namespace srps::grasping
