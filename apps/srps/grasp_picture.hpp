#pragma once

#include "grasping/grasp_planner.hpp"
#include "modeling/geometry/mesh.hpp"
#include "modeling/robots/hand_model.hpp"

#include <filesystem>
#include <vector>

namespace srps::app {

// `srps plan --picture`: the object with each grasp's contacts, friction cones and hand, seen
// from a virtual camera above and in front of it, the best grasps side by side (up to four),
// written atomically as a PNG.
void writeGraspPicture(const std::filesystem::path& path, const modeling::Mesh& object, const modeling::HandModel& hand,
                       const std::vector<grasping::PlannedGrasp>& grasps, double mu);

}  // namespace srps::app
