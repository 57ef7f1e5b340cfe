#include "apps/srps/scene_robot.hpp"

#include "apps/srps/embedded_hand.hpp"

#include "modeling/robots/hand_description.hpp"
#include "modeling/robots/robot_description.hpp"

namespace srps::app {

modeling::RobotModel robotForScene(const modeling::Scene& scene) {
  modeling::RobotDescription description{modeling::puma560Chain(), modeling::puma560LinkRadii()};
  if (!scene.robot_file.empty()) description = modeling::loadRobotDescription(scene.robot_file);
  description.chain.setWorldTBase(scene.world_T_base);
  modeling::HandModel hand =
      scene.hand_file.empty()
          ? modeling::parseHandModel(embeddedHandDescription(), "built-in hand.yaml")
          : modeling::loadHandModel(scene.hand_file);
  return modeling::RobotModel(description.chain, description.link_radii, std::move(hand));
}

}  // namespace srps::app
