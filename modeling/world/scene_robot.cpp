#include "modeling/world/scene_robot.hpp"

#include "modeling/robots/built_in_hand.hpp"

#include "modeling/robots/hand_description.hpp"
#include "modeling/robots/robot_description.hpp"

namespace srps::modeling {

RobotModel robotForScene(const Scene& scene) {
  RobotDescription description{puma560Chain(), puma560LinkRadii()};
  if (!scene.robot_file.empty()) description = loadRobotDescription(scene.robot_file);
  description.chain.setWorldTBase(scene.world_T_base);
  HandModel hand = scene.hand_file.empty() ? builtInHand() : loadHandModel(scene.hand_file);
  return RobotModel(description.chain, description.link_radii, std::move(hand));
}

}  // namespace srps::modeling
