#include "apps/srps/command.hpp"
#include "apps/srps/json_output.hpp"
#include "apps/srps/mesh_report_json.hpp"

#include "grasping/grasp_evaluator.hpp"
#include "grasping/grasp_file.hpp"
#include "grasping/grasp_star.hpp"
#include "grasping/star_equilibrium.hpp"
#include "modeling/atomic_file.hpp"
#include "modeling/geometry/fingertip_contact.hpp"
#include "modeling/geometry/mesh_io.hpp"
#include "modeling/geometry/mesh_report.hpp"
#include "modeling/geometry/primitive_meshes.hpp"

#include <filesystem>
#include <iostream>
#include <memory>
#include <stdexcept>
#include <string>

namespace srps::app {

namespace {

struct DemoOptions {
  std::string out = "srps-demo";
};

// The embedded default object: a 6 cm block with one 3 cm octant cut away, which has exactly
// one concave corner — the place a fingertip seats itself for form closure (§4).
modeling::Mesh demoObject() {
  modeling::VoxelGrid grid(2, 2, 2, 0.03, Eigen::Vector3d::Zero());
  for (int k = 0; k < 2; ++k)
    for (int j = 0; j < 2; ++j)
      for (int i = 0; i < 2; ++i) grid.set(i, j, k, !(i == 1 && j == 1 && k == 1));
  return modeling::makeVoxelSurface(grid);
}


}  // namespace

Command addDemoCommand(CLI::App& app) {
  auto options = std::make_shared<DemoOptions>();
  CLI::App* sub = app.add_subcommand(
      "demo", "Run what srps can do on its embedded default data: build the demo object, write and reload it, "
              "inspect it, seat a fingertip in each concave corner, and evaluate a grasp star cast on a ball");
  sub->add_option("--out", options->out, "output folder")->capture_default_str();

  auto run = [options]() {
    const std::filesystem::path out = options->out;
    std::filesystem::create_directories(out);
    const std::filesystem::path mesh_file = out / "object.ply";
    modeling::saveMesh(demoObject(), mesh_file);
    std::cerr << "demo: wrote " << mesh_file.string() << '\n';

    modeling::Mesh mesh = modeling::loadMesh(mesh_file);
    const modeling::MeshReport report = modeling::inspectMesh(mesh);
    nlohmann::json result = toJson(report);
    result["file"] = mesh_file.string();

    // A 12 mm fingertip (the hand's tip radius) lowered into each concave corner along the
    // corner's vertex normal until the contact model of §2 reports 1 mm of penetration.
    constexpr double kTipRadius = 0.012, kPress = 0.001;
    const modeling::ContactSurface surface(mesh);
    nlohmann::json contacts = nlohmann::json::array();
    for (const auto& corner : report.concave_corners) {
      const Eigen::Vector3d axis = corner.normal.normalized();
      auto tipAt = [&](double lift) { return modeling::FingertipSphere{corner.position + lift * axis, kTipRadius}; };
      auto depthAt = [&](double lift) {
        const auto contact = surface.touch(tipAt(lift));
        return contact ? contact->depth : 0.0;
      };
      double near = 0.0, far = 10.0 * kTipRadius;  // depth falls as the tip rises
      for (int i = 0; i < 60; ++i) {
        const double mid = 0.5 * (near + far);
        (depthAt(mid) > kPress ? near : far) = mid;
      }
      const modeling::FingertipSphere tip = tipAt(far);
      nlohmann::json entry{{"vertex", corner.vertex}, {"tip_centre", vec(tip.centre)}, {"radius", tip.radius}};
      if (const auto contact = surface.touch(tip)) {
        entry["triangle"] = contact->triangle;
        entry["surface_point"] = vec(contact->surface_point);
        entry["normal"] = vec(contact->normal);
        entry["penetration"] = vec(contact->penetration);
        entry["depth"] = contact->depth;
      } else {
        entry["contact"] = nullptr;
      }
      contacts.push_back(entry);
    }
    result["fingertip_contacts"] = contacts;
    modeling::writeFileAtomically(out / "mesh-info.json", result.dump(2) + "\n");
    std::cerr << "demo: wrote " << (out / "mesh-info.json").string() << '\n';

    // A grasp star (§4, Fig. 2) cast from the centre of a 3 cm ball, evaluated by §5: the
    // tessellated version of the three-contact equator grasp (ε = 0.246795 on the true sphere).
    const modeling::ContactSurface ball(modeling::makeIcosphere(Eigen::Vector3d::Zero(), 0.03, 4));
    const auto star = grasping::regularStar(Eigen::Vector3d::Zero(), Eigen::Vector3d::UnitZ(), Eigen::Vector3d::UnitX());
    const auto grasp = grasping::castStar(ball, star, 0.5, Eigen::Vector3d::Zero());
    if (!grasp) throw std::logic_error("demo: the grasp star missed the demo ball");
    const std::filesystem::path grasp_file = out / "grasp.json";
    modeling::writeFileAtomically(grasp_file, grasping::graspToJson(*grasp).dump(2) + "\n");
    std::cerr << "demo: wrote " << grasp_file.string() << '\n';
    const grasping::GraspQuality quality = grasping::evaluateGrasp(*grasp, {});
    const auto equilibrium = grasping::checkStarEquilibrium(*grasp);

    const nlohmann::json summary{
        {"block", result},
        {"ball_grasp",
         {{"file", grasp_file.string()},
          {"force_closure", quality.force_closure},
          {"epsilon", quality.epsilon},
          {"volume", quality.volume},
          {"facets", quality.facets},
          {"equilibrium", equilibrium && equilibrium->holds()}}}};
    emitJson(summary, out / "demo.json");
    return 0;
  };
  return {sub, run};
}

}  // namespace srps::app
