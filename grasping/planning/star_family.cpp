#include "grasping/planning/star_family.hpp"

#include "grasping/planning/detail/contact_regions.hpp"

#include <Eigen/Geometry>

#include <algorithm>
#include <array>

namespace srps::grasping {

std::vector<StarGrasp> starFamily(const StarSearch& search, const StarGrasp& found,
                                  const StarFamilyOptions& options) {
  std::vector<StarGrasp> members;
  const std::optional<Eigen::Vector3d> normal = meanPlaneNormal(found.star);
  if (!normal || !(options.step > 0.0)) return members;
  const Eigen::Vector3d& first = found.star.directions[0];
  const std::array<Eigen::Vector3d, 3> axes{*normal, first, normal->cross(first).normalized()};
  double farthest = 0.0;
  for (const FingertipSeat& seat : found.seats)
    farthest = std::max(farthest, (seat.contacts.front().position - found.star.centre).norm());
  if (!(farthest > 0.0)) return members;
  const double turn_step = options.step / farthest;

  // Whether `candidate` puts its fingertips where `found` or one of the first `compared` members
  // does.
  const auto knownAmong = [&](const StarGrasp& candidate, std::size_t compared) {
    if (sameFingertipPlaces(candidate.seats, found.seats, options.duplicate_distance)) return true;
    return std::any_of(members.begin(), members.begin() + static_cast<std::ptrdiff_t>(compared),
                       [&](const StarGrasp& member) {
                         return sameFingertipPlaces(candidate.seats, member.seats,
                                                    options.duplicate_distance);
                       });
  };
  for (const bool turn : {true, false}) {
    for (const Eigen::Vector3d& axis : axes) {
      for (const double sign : {1.0, -1.0}) {
        for (int k = 1; k <= options.steps; ++k) {
          GraspStar star = found.star;
          if (turn) {
            const Eigen::AngleAxisd rotation(sign * k * turn_step, axis);
            for (Eigen::Vector3d& direction : star.directions)
              direction = (rotation * direction).normalized();
          } else {
            star.centre += sign * k * options.step * axis;
          }
          std::optional<StarGrasp> member = search.seated(star, options.recentre);
          if (!member) break;
          if (!knownAmong(*member, members.size())) members.push_back(std::move(*member));
        }
      }
    }
  }
  if (options.region_steps > 0) {
    // The regions' choices differ from each other and from `found` by construction; only the
    // moved stars may put fingertips in the same places.
    const ContactRegions regions = contactRegions(
        search, found, {options.step, options.region_steps, options.duplicate_distance});
    const std::size_t moved = members.size();
    for (StarGrasp& choice : regionGrasps(found, regions, search))
      if (!knownAmong(choice, moved)) members.push_back(std::move(choice));
  }
  return members;
}

}  // namespace srps::grasping
