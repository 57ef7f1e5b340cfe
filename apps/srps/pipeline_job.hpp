#pragma once

#include "carving/carve_model.hpp"
#include "modeling/world/scene.hpp"

#include <Eigen/Geometry>
#include <nlohmann/json.hpp>

#include <cstdint>
#include <filesystem>
#include <optional>
#include <string>
#include <vector>

namespace srps::app {

// `srps pipeline` (and `srps demo`): a multi-view data set in, a robot program that picks the
// object out, every stage's result written into `out`.
struct PipelineOptions {
  std::filesystem::path dataset;
  std::filesystem::path out;
  // The cell the object joins (robot, support, obstacles); nullopt: defaultCell().
  std::optional<modeling::Scene> cell;
  std::string cell_source = "the default cell";
  // The data set's frame in the world (--object-pose); identity when not given. Either way the
  // object is then set down on the support: its lowest point on the support's top.
  Eigen::Isometry3d world_T_dataset = Eigen::Isometry3d::Identity();
  std::uint64_t seed = 1;
  double plan_time = 5.0;  // s per GOIN leg
  carving::CarveModelOptions carving = defaultCarving();
  double mu = 0.5;         // of the object's surface
  double density = 700.0;  // kg/m³: the object's mass is its model's volume times this
  // Where the program sets the object down: this far from where it stood, along the support (m).
  Eigen::Vector2d place_shift = Eigen::Vector2d(0.0, 0.2);
  std::size_t grasp_count = 10;  // ranked in grasps.json
  // A model library (docs/recognition.md): the carved model is recognised against it, and a
  // recognised object takes the carved model's place in the scene with its own mesh, pose and
  // properties; an unrecognised one leaves the carved model in place. Empty: no recognition.
  std::filesystem::path library;
  // Whether the hand may also touch the carved model where no two views saw its surface
  // (CarvedModel::observed_faces): there the silhouettes only bound it, and a contact planned on
  // it rests on a guess. Off: only observed faces are touchable.
  bool touch_unobserved = false;
  // Whether the model's leaves beside the object (carving::unclearedSpaceBesideTheObject: space
  // the views could not clear) are left out of the scene. Off: they are the obstacle
  // "uncleared_space", which the grasp and path planners keep the robot out of.
  bool ignore_uncleared = false;
  // The true object (data set frame, m, closed): carve.json and the carving stage then report the
  // model's accuracy against it (carving::compareWithReference).
  std::optional<modeling::Mesh> reference;

  // world_T_dataset from X Y Z (m) ROLL PITCH YAW (deg), as --object-pose and scene files write it.
  void setObjectPose(const std::vector<double>& xyz_rpy_degrees);
  // The carving's working volume from X0 Y0 Z0 X1 Y1 Z1 (m, data set frame); throws
  // std::invalid_argument when a minimum is not below its maximum.
  void setWorkingVolume(const std::vector<double>& box);

  // Carving for grasping: the largest piece only (one object), smoothed well past the voxel
  // staircase (the planner keeps contacts off creases, and a lightly smoothed voxel surface is
  // creases everywhere) and decimated to 4000 triangles.
  static carving::CarveModelOptions defaultCarving();
};

// The PUMA 560 with its built-in hand at the world origin and a table 0.6 × 1.0 m whose top is
// 300 mm below the shoulder, its near edge 350 mm in front of the robot.
modeling::Scene defaultCell();

// Runs the stages in the order of the data flow: cameras, carving, recognition (with a library),
// scene, grasps, program, compile, simulate, overlays. Each writes its files into options.out as it
// finishes and reports on stderr; the first that fails stops the pipeline, its reason in the
// summary. summary.json is written in every case and returned.
nlohmann::json runPipeline(const PipelineOptions& options);

}  // namespace srps::app
