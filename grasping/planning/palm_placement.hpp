#pragma once

#include "grasping/planning/fingertip_seat.hpp"
#include "modeling/robots/finger_ik.hpp"
#include "modeling/robots/hand_model.hpp"
#include "modeling/world/collision_world.hpp"

#include <Eigen/Geometry>

#include <array>
#include <cstddef>
#include <functional>
#include <optional>
#include <string>
#include <vector>

namespace srps::grasping {

struct PalmPlacementOptions {
  // The least distance between the hand (all but its fingertips on their seats) and anything
  // else, the object included (m).
  double min_clearance = 0.002;
  // A body farther than this from a hand part adds no more to the placement's score (m): the
  // score rewards room around the hand, not distance to a far wall.
  double clearance_cap = 0.05;
  // Distances from the palm face to the plane of the fingertip centres tried (m).
  std::vector<double> standoffs{0.02, 0.035, 0.05, 0.065, 0.08, 0.095, 0.11, 0.125, 0.14, 0.155};
  // Turns of the palm about its approach axis tried around the one that faces each finger at its
  // seat (rad), and tilts of the approach axis away from the fingertip plane's normal (rad, four
  // directions each), tried only when no untilted pose works. None by default: on the planning
  // corpus a 20° tilt pass placed a few more candidates but doubled the time to ten grasps (each
  // failed candidate paid for eight more pose grids); a crowded scene may want them.
  std::vector<double> roll_offsets{0.0, -0.2618, 0.2618};
  std::vector<double> tilts{};
  // At most this many kinematically feasible placements (evenly spread over all found) are
  // ranked by estimated clearance and checked exactly in that order, which bounds the time per
  // grasp.
  std::size_t max_collision_checks = 16;
  // Of those, the best-ranked this many are checked exactly; when all collide the pass gives up
  // (the estimate ranks colliding poses low, so the rest would collide too).
  std::size_t max_exact_checks = 4;
  modeling::FingerIkOptions ik;
  // Whether the robot that carries the hand can take the palm to a pose (its arm's inverse
  // kinematics within the joint limits, say): poses the hand alone could take but the arm cannot
  // are left out. Called on every candidate pose before the ranking, so it should be cheap.
  // Empty: every pose is the arm's.
  std::function<bool(const Eigen::Isometry3d& world_T_palm)> arm_accepts;
};

// Where the hand goes for a grasp: its palm pose, its joints, which seat each finger holds.
struct HandPlacement {
  Eigen::Isometry3d world_T_palm = Eigen::Isometry3d::Identity();
  modeling::HandConfiguration configuration;
  std::vector<int> seat_of_finger;  // finger k holds seats[seat_of_finger[k]]
  // The score maximised: clearance of the palm and each phalanx to each body, capped and summed
  // (m), as CollisionWorld::estimateClearance gives them.
  double accumulated_clearance = 0.0;
  // The least distance between the placed hand and any body of the world (m): the palm and every
  // phalanx to everything, the fingertips to everything but the object they rest on. Measured
  // with FCL's exact distances on the chosen placement (every placement tried only had to keep
  // PalmPlacementOptions::min_clearance, which is why this is at least that).
  double min_clearance = 0.0;
  std::string nearest_part;  // the hand's segment that comes that near (PALM, F1.1 … F3.3)
  std::string nearest_body;  // and the world's body it comes near to
};

// §4: "the palm position is selected so that the accumulated distance of the palm and the
// surrounding objects is maximal", then the fingers by inverse kinematics. Palm poses face the
// plane of the fingertip centres from either side; each must put every fingertip on its seat
// within the joint limits, keep the palm, the phalanges and the fingertips clear of every body of
// `world` (the fingertips may touch only `object_body`, where they rest) and the fingers clear of
// each other. nullopt when no pose tried does.
std::optional<HandPlacement> placeHand(const modeling::HandModel& hand,
                                       const modeling::CollisionWorld& world,
                                       std::size_t object_body,
                                       const std::vector<FingertipSeat>& seats,
                                       const PalmPlacementOptions& options = {});

// The exact clearance of a placed hand as HandPlacement reports it (min_clearance, nearest_part,
// nearest_body filled in; +∞ in a world with no body but the object). Each pair of hand part and
// body is bounded from below cheaply first, and FCL's distance is computed only where the bound
// is below the least distance found so far.
struct MeasuredClearance {
  double distance = 0.0;
  std::string part;
  std::string body;
};
MeasuredClearance measureClearance(const modeling::CollisionWorld& world, std::size_t object_body,
                                   const modeling::HandBodies& bodies);

// The largest distance between two fingertip centres the hand can reach, over every joint at its
// limits or at zero (where the extremes lie): no placement can hold fingertips farther apart,
// which lets a search drop such candidates before trying to place the hand (§4 criterion b).
double fingertipSpan(const modeling::HandModel& hand);

}  // namespace srps::grasping
