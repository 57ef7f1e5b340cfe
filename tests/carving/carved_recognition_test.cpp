// Recognition of carved models: the five YCB objects (../shared/data/ycb_meshes) stand on a table,
// are photographed from a ring of cameras, carved into visual hulls and recognised against the
// library of all five. The full study (20 poses each) is the benchmark BM_CarvedYcbRecognition;
// this test runs two poses of each.

#include "modeling/geometry/mesh_io.hpp"
#include "modeling/world/object_library.hpp"
#include "perception/recognition.hpp"
#include "tests/carving/carved_objects.hpp"
#include "tests/support/pose_error.hpp"
#include "tests/support/test_data.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <iostream>

namespace fs = std::filesystem;
using namespace srps;

TEST(CarvedRecognition, YcbObjectsOnATableAreToldApartAndPlaced) {
  const auto data = test::sharedDataDir();
  SRPS_REQUIRE_DATA(data && fs::exists(*data / "ycb_meshes"), "../shared/data/ycb_meshes");
  const modeling::ObjectLibrary library = modeling::loadObjectLibrary(*data / "ycb_meshes");
  ASSERT_EQ(library.objects.size(), 5u);
  const double leaf = perception::defaultRecognitionLeaf(library);
  std::mt19937 random(17);
  std::vector<double> errors;
  for (const modeling::LibraryObject& entry : library.objects) {
    for (int k = 0; k < 2; ++k) {
      const Eigen::Isometry3d truth = carving::test::restingPose(entry.object.mesh, random, k == 1);
      modeling::Mesh placed = entry.object.mesh;
      for (Eigen::Vector3d& v : placed.vertices) v = truth * v;
      const modeling::Mesh carved = carving::test::carvedOnTable(placed, 192);
      const perception::RecognitionResult result =
          perception::recognizeObjects(perception::cloudFromMesh(carved, leaf / 3.0, 1), library);
      const perception::Detection& best = result.detections.front();
      const double error = test::addS(entry.object.mesh, best.input_T_object, truth);
      errors.push_back(error);
      std::cout << entry.object.name << (k == 1 ? " on its side" : " upright") << ": " << best.name
                << " score " << best.score << ", ADD-S " << 1000 * error << " mm, "
                << result.seconds << " s\n";
      EXPECT_EQ(best.name, entry.object.name);
      // Every other object scores well below it.
      for (const perception::Detection& other : result.candidates)
        if (other.name != entry.object.name) {
          EXPECT_LT(other.score, best.score - 0.05) << other.name;
        }
      EXPECT_LE(error, 0.005) << entry.object.name;
    }
  }
  // The goal: ADD-S within 3 mm in 95 % of cases (the 100-case study is the benchmark's).
  const auto within =
      std::count_if(errors.begin(), errors.end(), [](double e) { return e <= 0.003; });
  EXPECT_GE(within, 9) << "of " << errors.size();
}
