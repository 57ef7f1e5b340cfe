#pragma once

#include "grasping/planning/star_search.hpp"

#include <vector>

namespace srps::grasping {

// The stars next to a found one. Where one star holds an object, stars turned or shifted a little
// from it usually do too, and finding them costs a few rays and seats each instead of a search.
struct StarFamilyOptions {
  // One step shifts C by this much, or turns the star so that its farthest contact moves this
  // much (m). Above the duplicate distance, so that each step can give a grasp of its own.
  double step = 0.006;
  // Steps tried each way along each of the six moves; a way ends at its first star that is not
  // acceptable.
  int steps = 4;
  // Stars whose fingertips are all within this distance of another's are the same grasp (m).
  double duplicate_distance = 0.005;
  // A step whose arms leave their cones (the criteria holding) is moved to where the cones of its
  // contacts meet before the way is given up (StarSearch::seated's recentring). On bunny00, where a
  // step from a star often tilts an arm out of its cone on a bumpy surface, this finds 26 % more
  // force-closure grasps per second; 10-11 % on the mustard bottle and the drill, 1-5 % on the
  // other YCB meshes (docs/benchmarks.md).
  bool recentre = true;
  // Steps of the contact regions (contactRegions): the stars about the found star's own centre
  // with one or more of its fingertips a step away, in every choice whose fingertips are apart.
  // 0: none.
  int region_steps = 1;
};

// The family of `found`, a star from `search` with no fixed first arm: the stars that turn it about
// its plane's normal, its first arm and the third axis, and those that shift its centre along the
// same three axes, each way, step by step, that are acceptable to the search (arms in their cones,
// fingertips seated, criteria met; recentred first if the options say so). Each is a grasp of its
// own: none puts its fingertips in the places of `found` or of another member. Then, with
// `region_steps`, the choices of the found star's contact regions. In a fixed order; no random
// choice is made.
std::vector<StarGrasp> starFamily(const StarSearch& search, const StarGrasp& found,
                                  const StarFamilyOptions& options = {});

}  // namespace srps::grasping
