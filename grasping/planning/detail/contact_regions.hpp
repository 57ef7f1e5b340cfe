#pragma once

#include "grasping/planning/star_search.hpp"

#include <array>
#include <vector>

namespace srps::grasping {

// Where each fingertip of a found star may also go with the star's centre C kept: around each
// contact, the places a step away on the surface that C's push still reaches inside their cone,
// each seated and meeting the criteria that concern one fingertip. A sampled form of the
// independent contact regions of Roa and Suárez (2009): a hand that misses a contact by a step
// lands in its region, and every choice of one place per region whose fingertips are apart is a
// candidate grasp of its own.
struct ContactRegionOptions {
  // A step moves a contact this far across the surface, by turning its arm about C (m).
  double step = 0.006;
  // The places tried form a square grid about the contact, this many steps each way along the
  // star's plane and across it; 0 gives every region its contact alone.
  int steps = 1;
  // Places within this distance of another (of any region) are dropped, so that every choice is
  // a grasp of its own (m).
  double duplicate_distance = 0.005;
};

struct ContactRegions {
  // Per arm, the places: the found star's own seat first, then the others in a fixed order.
  std::array<std::vector<FingertipSeat>, 3> places;
  // The arm from C to each place (unit), in the same order.
  std::array<std::vector<Eigen::Vector3d>, 3> arms;
};

// The regions of `found`, a star from `search` with no fixed first arm. No random choice is made.
ContactRegions contactRegions(const StarSearch& search, const StarGrasp& found,
                              const ContactRegionOptions& options = {});

// Every choice of one place per region but the found star's own, whose fingertips are apart
// (StarSearch::apart): each a star about the found star's centre with its arms at the places
// chosen. Their force closure is left to the caller, as for the star's.
std::vector<StarGrasp> regionGrasps(const StarGrasp& found, const ContactRegions& regions,
                                    const StarSearch& search);

// A choice that moves one fingertip alone: arm `arm` to regions.places[arm][place] (place ≥ 1).
struct SingleMove {
  std::size_t arm = 0;
  std::size_t place = 0;
};

// Every place of every region that its fingertip may move to alone, the other two staying at
// `seats`, with the fingertips still apart (StarSearch::apart); in arm, then place, order.
std::vector<SingleMove> singleMoves(const ContactRegions& regions,
                                    const std::array<FingertipSeat, 3>& seats,
                                    const StarSearch& search);

// Per fingertip of a force grasp about the star centre `centre` (seats in arm order), the places
// of its region other than its seat that it may move to alone, the other two staying, with the
// grasp still force closure: proved by the star's certificate or, where that cannot, by the L1
// evaluation with `friction_edges` (torques about `centre_of_mass`). A placement tolerance: a
// finger that lands at one of them instead of its seat still holds the object with the others.
std::array<std::vector<FingertipSeat>, 3> singleMoveRegions(
    const StarSearch& search, const Eigen::Vector3d& centre,
    const std::array<FingertipSeat, 3>& seats, const Eigen::Vector3d& centre_of_mass,
    int friction_edges, const ContactRegionOptions& options = {});

}  // namespace srps::grasping
