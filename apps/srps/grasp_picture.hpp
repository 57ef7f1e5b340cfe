#pragma once

#include "grasping/planning/grasp_planner.hpp"
#include "modeling/geometry/mesh.hpp"
#include "modeling/robots/hand_model.hpp"
#include "modeling/world/scene.hpp"
#include "perception/image.hpp"

#include <cstddef>
#include <filesystem>
#include <optional>
#include <vector>

namespace srps::app {

// What the grasps were planned against, drawn with them and named in the legend.
struct GraspPictureContext {
  std::optional<double> support_z;         // the support plane z = support_z
  const modeling::Scene* scene = nullptr;  // its support and obstacles are drawn
  std::size_t first_rank = 1;              // the rank of the first grasp shown
};

// `srps plan --picture`: the object with each grasp's contacts, friction cones and hand, seen
// from a virtual camera above and in front of it, the best grasps side by side (up to four),
// each captioned with its rank, type, ε and clearance and a scale bar, above a legend of the
// colours and what the plan was made against.
perception::ColorImage drawGraspPicture(const modeling::Mesh& object,
                                        const modeling::HandModel& hand,
                                        const std::vector<grasping::PlannedGrasp>& grasps,
                                        double mu, const GraspPictureContext& context = {});

// The same written atomically as a PNG.
void writeGraspPicture(const std::filesystem::path& path, const modeling::Mesh& object,
                       const modeling::HandModel& hand,
                       const std::vector<grasping::PlannedGrasp>& grasps, double mu,
                       const GraspPictureContext& context = {});

}  // namespace srps::app
