#include "grasping/planning/detail/contact_regions.hpp"

#include "grasping/evaluation/force_closure_certificate.hpp"
#include "grasping/evaluation/grasp_evaluator.hpp"

#include <Eigen/Geometry>

#include <algorithm>

namespace srps::grasping {

ContactRegions contactRegions(const StarSearch& search, const StarGrasp& found,
                              const ContactRegionOptions& options) {
  ContactRegions regions;
  for (std::size_t i = 0; i < 3; ++i) {
    regions.places[i].push_back(found.seats[i]);
    regions.arms[i].push_back(found.star.directions[i]);
  }
  const std::optional<Eigen::Vector3d> normal = meanPlaneNormal(found.star);
  if (!normal || !(options.step > 0.0) || options.steps < 1) return regions;
  const Eigen::Vector3d& centre = found.star.centre;
  // A place near one already kept, in its own region or another's, would give two choices with
  // every fingertip in the same places.
  const auto taken = [&](const FingertipSeat& seat) {
    return std::any_of(
        regions.places.begin(), regions.places.end(),
        [&](const std::vector<FingertipSeat>& places) {
          return std::any_of(places.begin(), places.end(), [&](const FingertipSeat& place) {
            return (place.centre - seat.centre).norm() <= options.duplicate_distance;
          });
        });
  };
  for (std::size_t i = 0; i < 3; ++i) {
    const Eigen::Vector3d& arm = found.star.directions[i];
    const double length = (found.seats[i].contacts.front().position - centre).norm();
    if (!(length > 0.0)) continue;
    // A grid of places about the contact: turns about the plane's normal move it along the star's
    // plane, turns about the third axis across it.
    const Eigen::Vector3d across = normal->cross(arm).normalized();
    const double angle = options.step / length;
    for (int u = -options.steps; u <= options.steps; ++u) {
      for (int v = -options.steps; v <= options.steps; ++v) {
        if (u == 0 && v == 0) continue;
        const Eigen::Vector3d turned =
            (Eigen::AngleAxisd(v * angle, across) * (Eigen::AngleAxisd(u * angle, *normal) * arm))
                .normalized();
        std::optional<FingertipSeat> place = search.seatedArm(centre, turned);
        if (!place || taken(*place)) continue;
        regions.places[i].push_back(std::move(*place));
        regions.arms[i].push_back(turned);
      }
    }
  }
  return regions;
}

std::vector<StarGrasp> regionGrasps(const StarGrasp& found, const ContactRegions& regions,
                                    const StarSearch& search) {
  std::vector<StarGrasp> grasps;
  const std::array<std::vector<FingertipSeat>, 3>& places = regions.places;
  for (std::size_t a = 0; a < places[0].size(); ++a) {
    for (std::size_t b = 0; b < places[1].size(); ++b) {
      if (!search.apart(places[0][a], places[1][b])) continue;
      for (std::size_t c = 0; c < places[2].size(); ++c) {
        if (a == 0 && b == 0 && c == 0) continue;  // the found star itself
        if (!search.apart(places[0][a], places[2][c]) || !search.apart(places[1][b], places[2][c]))
          continue;
        StarGrasp grasp;
        grasp.star.centre = found.star.centre;
        grasp.star.directions = {regions.arms[0][a], regions.arms[1][b], regions.arms[2][c]};
        grasp.seats = {places[0][a], places[1][b], places[2][c]};
        grasps.push_back(std::move(grasp));
      }
    }
  }
  return grasps;
}

std::vector<SingleMove> singleMoves(const ContactRegions& regions,
                                    const std::array<FingertipSeat, 3>& seats,
                                    const StarSearch& search) {
  std::vector<SingleMove> moves;
  for (std::size_t i = 0; i < 3; ++i)
    for (std::size_t p = 1; p < regions.places[i].size(); ++p)
      if (search.apart(regions.places[i][p], seats[(i + 1) % 3]) &&
          search.apart(regions.places[i][p], seats[(i + 2) % 3]))
        moves.push_back({i, p});
  return moves;
}

std::array<std::vector<FingertipSeat>, 3> singleMoveRegions(
    const StarSearch& search, const Eigen::Vector3d& centre,
    const std::array<FingertipSeat, 3>& seats, const Eigen::Vector3d& centre_of_mass,
    int friction_edges, const ContactRegionOptions& options) {
  std::array<std::vector<FingertipSeat>, 3> moves;
  StarGrasp grasp;
  grasp.star.centre = centre;
  grasp.seats = seats;
  for (std::size_t i = 0; i < 3; ++i) {
    const Eigen::Vector3d arm = seats[i].contacts.front().position - centre;
    if (seats[i].contacts.size() != 1 || !(arm.norm() > 0.0))
      return moves;  // not a force grasp's fingertips
    grasp.star.directions[i] = arm.normalized();
  }
  const ContactRegions regions = contactRegions(search, grasp, options);
  for (const SingleMove& move : singleMoves(regions, seats, search)) {
    const FingertipSeat& place = regions.places[move.arm][move.place];
    Grasp moved;
    moved.centre_of_mass = centre_of_mass;
    moved.star_centre = centre;
    for (std::size_t k = 0; k < 3; ++k)
      moved.contacts.push_back(k == move.arm ? place.contacts.front() : seats[k].contacts.front());
    if (certifyStarForceClosure(moved.contacts, centre, friction_edges) ||
        evaluateGrasp(moved, rankingEvaluation(friction_edges)).force_closure)
      moves[move.arm].push_back(place);
  }
  return moves;
}

}  // namespace srps::grasping
