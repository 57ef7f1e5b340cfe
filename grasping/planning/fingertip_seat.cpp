#include "grasping/planning/fingertip_seat.hpp"

#include "grasping/planning/detail/unit_vectors.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

namespace srps::grasping {
namespace {

// How far beyond one radius a seat's sphere starts, as a share of the radius.
constexpr double kSeatLift = 0.05;

double clearanceOf(const modeling::ContactSurface& surface, const Eigen::Vector3d& centre,
                   double radius) {
  const auto closest = surface.caster().closestPoint(centre, 2.0 * radius);
  return closest ? closest->distance - radius : radius;
}

// The foot of the perpendicular from `point` to the plane of `triangle`, when it lies inside the
// triangle and `point` above its outer side: then it is the triangle's nearest point to `point`.
std::optional<Eigen::Vector3d> footOnFace(const modeling::Mesh& mesh, int triangle,
                                          const Eigen::Vector3d& point) {
  if (triangle < 0 || static_cast<std::size_t>(triangle) >= mesh.triangles.size())
    return std::nullopt;
  const auto t = static_cast<std::size_t>(triangle);
  const Eigen::Vector3d& a = mesh.corner(t, 0);
  const Eigen::Vector3d& b = mesh.corner(t, 1);
  const Eigen::Vector3d& c = mesh.corner(t, 2);
  const Eigen::Vector3d area = (b - a).cross(c - a);
  const double twice_area = area.norm();
  if (!(twice_area > 0.0)) return std::nullopt;
  const Eigen::Vector3d normal = area / twice_area;
  const double height = (point - a).dot(normal);
  if (!(height > 0.0)) return std::nullopt;
  const Eigen::Vector3d foot = point - height * normal;
  // Barycentric weights from the signed areas of the sub-triangles, all of the same sign inside.
  const double wa = (b - foot).cross(c - foot).dot(normal),
               wb = (c - foot).cross(a - foot).dot(normal),
               wc = (a - foot).cross(b - foot).dot(normal);
  if (!(wa >= 0.0 && wb >= 0.0 && wc >= 0.0)) return std::nullopt;
  return foot;
}

}  // namespace

double contactSpread(const FingertipSeat& seat) {
  double spread = 0.0;
  for (std::size_t i = 0; i < seat.contacts.size(); ++i)
    for (std::size_t j = i + 1; j < seat.contacts.size(); ++j)
      spread = std::max(spread, angleBetween(seat.contacts[i].normal, seat.contacts[j].normal));
  return spread;
}

double fingertipPlacesDistance(std::span<const FingertipSeat> a, std::span<const FingertipSeat> b) {
  if (a.size() != b.size()) return std::numeric_limits<double>::infinity();
  double farthest = 0.0;
  for (const FingertipSeat& seat : a) {
    double nearest = std::numeric_limits<double>::infinity();
    for (const FingertipSeat& other : b)
      nearest = std::min(nearest, (other.centre - seat.centre).norm());
    farthest = std::max(farthest, nearest);
  }
  return farthest;
}

bool sameFingertipPlaces(std::span<const FingertipSeat> a, std::span<const FingertipSeat> b,
                         double distance) {
  if (a.size() != b.size()) return fingertipPlacesDistance(a, b) <= distance;
  // fingertipPlacesDistance(a, b) <= distance, left at the first fingertip with none of b's near:
  // most pairs a family or the planner compares are far apart, and their first fingertip says so.
  return std::all_of(a.begin(), a.end(), [&](const FingertipSeat& seat) {
    return std::any_of(b.begin(), b.end(), [&](const FingertipSeat& other) {
      return (other.centre - seat.centre).norm() <= distance;
    });
  });
}

std::optional<FingertipSeat> seatOnContact(const modeling::ContactSurface& surface,
                                           const Contact& contact, const SeatOptions& options,
                                           int contact_triangle) {
  // Start a little more than one radius out along the contact's (smoothed) normal, then let the
  // sphere settle on the faceted surface: the nearest surface point is where it touches, and the
  // sphere sits one radius from it along the line between them.
  //
  // Why a little more: a closest-point query from a centre d > r away from the surface also
  // proves the seat one radius from the point it finds. The ball of radius r there lies inside
  // the ball of radius d the query found empty, touching it only at that point. A start at
  // exactly one radius is at most r from the surface (the contact is on it), so a seat needed a
  // second query to check the sphere after it moved. Lifted by 5 %, one query does wherever no
  // face comes nearer than r: on a flat face, when the face is within 17.7° of the smoothed normal
  // (cos 17.7° = 1 / 1.05). On the star families' seats, queries per seat fell from 1.47 to 1.00 on
  // the soup can and from 1.9 to 1.25 on bunny00.
  const double r = options.tip_radius;
  const double lifted = r * (1.0 + kSeatLift);
  Eigen::Vector3d centre = contact.position - lifted * contact.normal.normalized();
  // The face last touched is near the next centre (and the contact's own face near the first):
  // the searches start from it.
  int near_triangle = contact_triangle;
  // On its own face, the start goes straight above the foot of its perpendicular when that lies
  // in the face: there the face is the nearest surface unless another comes nearer.
  if (const auto foot = footOnFace(surface.mesh(), contact_triangle, centre))
    centre = *foot + lifted * (centre - *foot).normalized();
  for (int iteration = 0; iteration < 16; ++iteration) {
    const auto closest = surface.caster().closestPoint(centre, 2.0 * r, near_triangle);
    if (!closest) return std::nullopt;
    near_triangle = closest->triangle;
    const Eigen::Vector3d offset = centre - closest->point;
    const double distance = offset.norm();
    if (!(distance > 0.0)) return std::nullopt;
    const Eigen::Vector3d out = offset / distance;
    if (distance >= r - options.touch_tolerance) {
      // Touching, or clear of the surface and moved in onto the nearest point (proved above).
      if (distance > r + options.touch_tolerance) centre = closest->point + r * out;
      // Settling only smooths out the facets; a sphere that slid away (into an inside corner)
      // rests somewhere else than the contact asked for.
      if (!options.touchable(closest->triangle) ||
          (closest->point - contact.position).norm() > options.max_settling)
        return std::nullopt;
      FingertipSeat seat;
      seat.centre = centre;
      seat.approach = -out;
      seat.contacts = {{closest->point, seat.approach, contact.mu}};
      return seat;
    }
    // Cutting into the surface: backed out along the line from the nearest point, lifted again.
    centre = closest->point + lifted * out;
  }
  return std::nullopt;
}

std::optional<FingertipSeat> seatInCorner(const modeling::ContactSurface& surface,
                                          const modeling::ConcaveCorner& corner,
                                          const SeatOptions& options) {
  const double r = options.tip_radius;
  const double normal_length = corner.normal.norm();
  if (!(normal_length > 0.0)) return std::nullopt;
  const Eigen::Vector3d out = corner.normal / normal_length;
  const auto centreAt = [&](double t) -> Eigen::Vector3d { return corner.position + t * out; };

  // The corner is the lowest point of its pit, so the sphere rests at least one radius out; march
  // on from there, then bisect to where it just stops cutting into the faces.
  const double step = r / 8.0, reach = 4.0 * r;
  double inside = r - step, outside = -1.0;
  for (double t = r; t <= reach + 1e-12; t += step) {
    if (clearanceOf(surface, centreAt(t), r) >= 0.0) {
      outside = t;
      break;
    }
    inside = t;
  }
  if (outside < 0.0) return std::nullopt;
  const auto bisect = [&](double width) {
    for (int i = 0; i < 60 && outside - inside > width; ++i) {
      const double middle = 0.5 * (inside + outside);
      (clearanceOf(surface, centreAt(middle), r) >= 0.0 ? outside : inside) = middle;
    }
  };
  // Most corners of a scanned mesh are pits the fingertip rests over on one smooth patch. Whether
  // it does is known before the sphere is placed exactly: every face the final sphere touches is
  // already within r + tolerance + gap of the present centre, and each contact normal turns by
  // at most asin(2 gap / r) on the way (nearest points move no farther than the centre does, and
  // no face is nearer than r). A spread too small even with that allowance is rejected here.
  bisect(r / 512.0);
  {
    const double gap = outside - inside;
    const Eigen::Vector3d centre = centreAt(outside);
    std::vector<Eigen::Vector3d> normals;
    for (const modeling::ClosestPoint& point :
         surface.caster().pointsWithin(centre, r + options.touch_tolerance + gap))
      normals.push_back((point.point - centre).normalized());
    double spread = 0.0;
    for (std::size_t i = 0; i < normals.size(); ++i)
      for (std::size_t j = i + 1; j < normals.size(); ++j)
        spread = std::max(spread, angleBetween(normals[i], normals[j]));
    if (normals.size() < 2 ||
        spread + 2.0 * std::asin(std::min(1.0, 2.0 * gap / r)) < options.min_corner_spread)
      return std::nullopt;
  }
  bisect(0.25 * options.touch_tolerance);
  FingertipSeat seat;
  seat.centre = centreAt(outside);
  seat.approach = -out;
  seat.corner_vertex = corner.vertex;

  // Every face within the tolerance is touched; faces sharing the touching edge or vertex
  // report the same point once.
  for (const modeling::ClosestPoint& point :
       surface.caster().pointsWithin(seat.centre, r + options.touch_tolerance)) {
    if (!options.touchable(point.triangle)) return std::nullopt;
    const Eigen::Vector3d normal = (point.point - seat.centre).normalized();
    const bool seen =
        std::any_of(seat.contacts.begin(), seat.contacts.end(), [&](const Contact& c) {
          return (c.position - point.point).norm() <= 10.0 * options.touch_tolerance;
        });
    if (!seen) seat.contacts.push_back({point.point, normal, options.mu});
  }
  if (seat.contacts.size() < 2 || contactSpread(seat) < options.min_corner_spread)
    return std::nullopt;

  // The finger comes in along the normal: the way out must be free.
  for (double s = r / 2.0; s <= options.withdrawal + 1e-12; s += r / 2.0)
    if (clearanceOf(surface, seat.centre + s * out, r) < -options.touch_tolerance)
      return std::nullopt;
  return seat;
}

}  // namespace srps::grasping
