#include "apps/srps/carve_report_json.hpp"

#include "apps/srps/json_output.hpp"
#include "modeling/atomic_file.hpp"

#include <algorithm>

namespace srps::app {

nlohmann::json sectionsJson(const carving::CarvedModel& model) {
  nlohmann::json slices = nlohmann::json::array();
  for (const auto& section : model.sections) {
    nlohmann::json polygons = nlohmann::json::array();
    for (const auto& polygon : section.polygons) {
      nlohmann::json points = nlohmann::json::array();
      for (const auto& p : polygon.points) points.push_back({p.x(), p.y()});
      polygons.push_back(
          {{"hole", polygon.hole}, {"area", carving::signedArea(polygon)}, {"points", points}});
    }
    slices.push_back({{"z", section.z}, {"polygons", polygons}});
  }
  return {{"units", "m"}, {"thickness", model.lattice.leaf_size}, {"slices", slices}};
}

nlohmann::json modelAccuracyJson(const carving::ModelAccuracy& a) {
  nlohmann::json concavities = nlohmann::json::array();
  for (const carving::ConcavityRegion& region : a.concavities)
    concavities.push_back({{"leaves", region.leaves},
                           {"volume_m3", region.volume_m3},
                           {"carved_share", region.carved_share},
                           {"centre", vec(region.centre)}});
  return {{"accuracy_m", a.accuracy_m},
          {"accuracy_share", a.accuracy_share},
          {"completeness", a.completeness},
          {"completeness_distance_m", a.completeness_distance_m},
          {"samples", {{"model", a.model_samples}, {"reference", a.reference_samples}}},
          {"model_volume_m3", a.model_volume_m3},
          {"reference_volume_m3", a.reference_volume_m3},
          {"volume_ratio", a.volume_ratio},
          {"solid_carved_share", a.solid_carved_share},
          {"concavity_volume_m3", a.concavity_volume_m3},
          {"concavity_carved_share", a.concavity_carved_share},
          {"concavities", concavities}};
}

void writeCarveOutputs(const carving::CarvedModel& model, const std::filesystem::path& folder) {
  carving::writeCarvedModelFiles(model, folder);
  modeling::writeFileAtomically(folder / "sections.json", sectionsJson(model).dump(1) + "\n");
}

nlohmann::json carveReportJson(const carving::CarvedModel& model, const std::string& dataset,
                               const carving::CarveModelOptions& options) {
  nlohmann::json views = nlohmann::json::array();
  for (const carving::ViewAgreement& v : model.views) {
    nlohmann::json view = {{"image", v.image},
                           {"silhouette", v.silhouette},
                           {"backdrop_cleared_px", v.backdrop_cleared_px},
                           {"iou", v.mesh_iou},
                           {"leaf_iou", v.leaf_iou},
                           {"uncovered_band_px", v.uncovered_band_px}};
    if (v.correction) {
      const carving::ViewCorrection& c = *v.correction;
      view["camera_correction"] = {{"shift_px", {c.shift_px.x(), c.shift_px.y()}},
                                   {"roll_mrad", c.rotation_rad * 1e3},
                                   {"largest_motion_px", c.largest_motion_px},
                                   {"iou_before", c.iou_before},
                                   {"iou_after", c.iou_after}};
    }
    views.push_back(view);
  }
  nlohmann::json timings = nlohmann::json::object();
  for (const auto& [stage, seconds] : model.timings) timings[stage] = seconds;

  nlohmann::json result;
  result["dataset"] = dataset;
  result["views_used"] = model.views_used;
  result["views_total"] = model.views_total;
  result["resolution"] = options.resolution;
  result["leaf_size"] = model.lattice.leaf_size;
  result["working_volume"] = {{"min", vec(model.volume.min)},
                              {"max", vec(model.volume.max)},
                              {"from", model.volume_from_views ? "views" : "bbox"}};
  const carving::LeafLattice& lattice = model.lattice;
  result["lattice"] = {{"min", vec(lattice.box().min)},
                       {"max", vec(lattice.box().max)},
                       {"leaves", {lattice.count.x(), lattice.count.y(), lattice.count.z()}}};
  result["voxels"] = {{"visual_hull", model.hull.occupied_leaves},
                      {"unseen", model.unseen_leaves},
                      {"model", model.occupiedLeaves()},
                      {"volume_m3", model.volumeM3()},
                      {"inside_nodes", model.hull.inside_nodes},
                      {"node_tests", model.hull.node_tests},
                      {"leaf_tests", model.hull.leaf_tests},
                      {"coloured_surface_leaves", model.colours.size()},
                      {"occupied", model.leaf_states.occupied},
                      {"free", model.leaf_states.free},
                      {"unknown", model.leaf_states.unknown}};
  if (model.photo)
    result["photo_hull"] = {{"removed", model.photo->removed},
                            {"checked", model.photo->checked},
                            {"sweeps", model.photo->sweeps},
                            {"passes", model.photo->passes},
                            {"max_std_dev", options.photo_hull.max_std_dev}};
  if (model.stereo)
    result["stereo"] = {{"views_with_depth", model.stereo->views_with_depth},
                        {"depths", model.stereo->depths},
                        {"consistent_depths", model.stereo->consistent_depths},
                        {"removed", model.stereo->removed},
                        {"closed_back", model.stereo->closed_back},
                        {"fragments_removed", model.stereo->fragments_removed},
                        {"silhouette_kept", model.stereo->silhouette_kept}};
  const modeling::OccupancyMeshReport& mesh = model.mesh_report;
  result["mesh"] = {
      {"triangles", model.mesh.triangleCount()},
      {"vertices", model.mesh.vertexCount()},
      {"voxel_triangles", mesh.voxel_triangles},
      {"filled_voxels", mesh.filled_voxels},
      {"void_voxels", mesh.void_voxels},
      {"removed_voxels", mesh.removed_voxels},
      {"closed", mesh.closed},
      {"manifold", mesh.manifold},
      {"pieces", mesh.pieces},
      {"self_intersections", mesh.self_intersections},
      {"observed_faces",
       std::count(model.observed_faces.begin(), model.observed_faces.end(), true)},
      {"unobserved_area_share", carving::unobservedAreaShare(model.mesh, model.observed_faces)}};
  result["sections"] = model.sections.size();
  result["cameras_refined"] = options.refine_cameras;
  result["views"] = views;
  result["min_iou"] = model.min_mesh_iou;  // of model.ply's projection
  result["timings_s"] = timings;
  result["files"] = {"model.bt", "model.ot", "model.ply", "sections.json", "carve.json"};
  return result;
}

}  // namespace srps::app
