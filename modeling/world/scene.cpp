#include "modeling/world/scene.hpp"

#include <cctype>

namespace srps::modeling {
namespace {

bool sameName(const std::string& a, const std::string& b) {
  if (a.size() != b.size()) return false;
  for (std::size_t i = 0; i < a.size(); ++i)
    if (std::tolower(static_cast<unsigned char>(a[i])) !=
        std::tolower(static_cast<unsigned char>(b[i])))
      return false;
  return true;
}

}  // namespace

const SceneObject* Scene::findObject(const std::string& name) const {
  for (const SceneObject& object : objects)
    if (sameName(object.name, name)) return &object;
  return nullptr;
}

SceneBodies addToCollisionWorld(const Scene& scene, CollisionWorld& world) {
  SceneBodies bodies;
  if (scene.support) {
    if (const auto* plane = std::get_if<HalfSpace>(&scene.support->shape))
      bodies.support = world.addHalfSpace(scene.support->name, *plane);
    else
      bodies.support =
          world.addBox(scene.support->name, std::get<OrientedBox>(scene.support->shape));
  }
  for (const Obstacle& obstacle : scene.obstacles) {
    if (const auto* box = std::get_if<OrientedBox>(&obstacle.shape))
      bodies.obstacles.push_back(world.addBox(obstacle.name, *box));
    else if (const auto* cylinder = std::get_if<Cylinder>(&obstacle.shape))
      bodies.obstacles.push_back(world.addCylinder(obstacle.name, *cylinder));
    else {
      const auto& placed = std::get<PlacedMesh>(obstacle.shape);
      bodies.obstacles.push_back(world.addMesh(obstacle.name, placed.mesh, placed.world_T_mesh));
    }
  }
  for (const SceneObject& object : scene.objects)
    bodies.objects.push_back(world.addMesh(object.name, object.mesh, object.world_T_object));
  return bodies;
}

}  // namespace srps::modeling
