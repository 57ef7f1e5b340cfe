#include "modeling/world/object_library.hpp"
#include "modeling/geometry/mesh_io.hpp"
#include "modeling/geometry/mesh_measures.hpp"
#include "modeling/geometry/primitive_meshes.hpp"
#include "modeling/robots/robot_description.hpp"
#include "modeling/world/scene_description.hpp"
#include "tests/support/test_data.hpp"
#include "tests/support/thrown_message.hpp"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <fstream>

namespace fs = std::filesystem;
using namespace srps;
using ::testing::HasSubstr;

namespace {

void write(const fs::path& file, const std::string& text) { std::ofstream(file) << text; }

std::string libraryError(const fs::path& folder) {
  return srps::test::thrownMessage<modeling::ObjectLibraryError>(
      [&] { modeling::loadObjectLibrary(folder); });
}

}  // namespace

TEST(ObjectLibrary, AFolderOfMeshesIsALibraryNamedByFileStems) {
  const fs::path folder = test::scratchDir("library_plain");
  modeling::saveMesh(modeling::makeBox({0, 0, 0}, {0.1, 0.2, 0.3}), folder / "crate.ply");
  modeling::saveMesh(modeling::makeBox({-1, -1, -1}, {1, 1, 1}), folder / "die.obj");
  write(folder / "notes.txt", "not a mesh");
  const modeling::ObjectLibrary library = modeling::loadObjectLibrary(folder);
  ASSERT_EQ(library.objects.size(), 2u);
  EXPECT_EQ(library.objects[0].object.name, "crate");
  EXPECT_EQ(library.objects[1].object.name, "die");
  EXPECT_TRUE(library.index.empty());
  // Defaults of a scene object, and the centre of gravity at the volume centroid.
  EXPECT_DOUBLE_EQ(library.objects[0].object.mu, 0.5);
  EXPECT_NEAR(
      (library.objects[0].object.centre_of_gravity - Eigen::Vector3d(0.05, 0.1, 0.15)).norm(), 0.0,
      1e-12);
}

TEST(ObjectLibrary, TheIndexSetsUnitsPropertiesAndSymmetry) {
  const fs::path folder = test::scratchDir("library_index");
  modeling::saveMesh(modeling::makeBox({0, 0, 0}, {100, 100, 50}), folder / "tin.ply");
  modeling::saveMesh(modeling::makeBox({0, 0, 0}, {20, 20, 20}), folder / "cube.ply");
  write(folder / "library.yaml",
        "units: mm\n"
        "objects:\n"
        "  - name: soup_can\n"
        "    mesh: tin.ply\n"
        "    mu: 0.3\n"
        "    mass: 0.35\n"
        "    symmetry: {axis: [0, 0, 1], point: [0.05, 0.05, 0], order: 0}\n");
  const modeling::ObjectLibrary library = modeling::loadObjectLibrary(folder);
  ASSERT_EQ(library.objects.size(), 2u);
  const modeling::LibraryObject& can = library.objects[0];
  EXPECT_EQ(can.object.name, "soup_can");
  EXPECT_DOUBLE_EQ(can.object.mu, 0.3);
  EXPECT_DOUBLE_EQ(can.object.mass, 0.35);
  // Millimetres into metres: the 100 mm edge is 0.1 m, and the centroid follows.
  EXPECT_NEAR(modeling::boundingBox(can.object.mesh).max.x(), 0.1, 1e-12);
  EXPECT_NEAR(can.object.centre_of_gravity.z(), 0.025, 1e-12);
  ASSERT_TRUE(can.symmetry.has_value());
  EXPECT_EQ(can.symmetry->order, 0);
  // The mesh the index does not name is in the library too, in the index's units.
  EXPECT_EQ(library.objects[1].object.name, "cube");
  EXPECT_NEAR(modeling::boundingBox(library.objects[1].object.mesh).max.x(), 0.02, 1e-12);
}

TEST(ObjectLibrary, BadLibrariesAreNamedErrors) {
  EXPECT_THAT(libraryError(test::scratchDir("library_none") / "missing"),
              HasSubstr("no such folder"));
  const fs::path empty = test::scratchDir("library_empty");
  write(empty / "readme.txt", "nothing");
  EXPECT_THAT(libraryError(empty), HasSubstr("holds no mesh"));

  const fs::path flat = test::scratchDir("library_flat");
  write(flat / "sheet.off", "OFF\n3 1 0\n0 0 0\n1 0 0\n2 0 0\n3 0 1 2\n");
  EXPECT_THAT(libraryError(flat), HasSubstr("sheet.off: the mesh has no area"));

  const fs::path twice = test::scratchDir("library_twice");
  modeling::saveMesh(modeling::makeBox({0, 0, 0}, {1, 1, 1}), twice / "part.ply");
  modeling::saveMesh(modeling::makeBox({0, 0, 0}, {1, 1, 1}), twice / "part.obj");
  EXPECT_THAT(libraryError(twice), HasSubstr("the name 'part' is already taken"));

  const fs::path units = test::scratchDir("library_units");
  modeling::saveMesh(modeling::makeBox({0, 0, 0}, {1, 1, 1}), units / "part.ply");
  write(units / "library.yaml", "units: inch\n");
  EXPECT_THAT(
      libraryError(units),
      HasSubstr("library.yaml: units: expected m, cm or mm, got 'inch' (line 1, column 8)"));
  write(units / "library.yaml",
        "objects:\n  - name: part\n    mesh: part.ply\n    pose: {translation: [0, 0, 0], rpy: [0, "
        "0, 0]}\n");
  EXPECT_THAT(libraryError(units), HasSubstr("objects[0].pose: unknown field"));
  write(units / "library.yaml",
        "objects:\n  - name: part\n    mesh: part.ply\n    symmetry: {axis: [0, 0, 0]}\n");
  EXPECT_THAT(libraryError(units),
              HasSubstr("objects[0].symmetry.axis: expected a non-zero direction"));
  write(units / "library.yaml",
        "objects:\n  - name: part\n    mesh: part.ply\n    image: {file: face.png, width: 0.1}\n");
  EXPECT_THAT(libraryError(units), HasSubstr("objects[0].image.file: no such image"));
  write(units / "face.png", "not decoded here");
  write(units / "library.yaml",
        "objects:\n  - name: part\n    mesh: part.ply\n    image: {file: face.png, width: -1}\n");
  EXPECT_THAT(libraryError(units), HasSubstr("objects[0].image.width: expected a positive number"));
  write(units / "library.yaml",
        "objects:\n  - name: part\n    mesh: part.ply\n"
        "    image: {file: face.png, width: 0.1, pose: {translation: [0, 0, 1], rpy: [180, 0, "
        "0]}}\n");
  const modeling::ObjectLibrary with_image = modeling::loadObjectLibrary(units);
  ASSERT_TRUE(with_image.objects[0].image.has_value());
  EXPECT_DOUBLE_EQ(with_image.objects[0].image->width, 0.1);
  EXPECT_NEAR(with_image.objects[0].image->object_T_image.translation().z(), 1.0, 1e-12);
}

// A scene's mesh object may be in other units: `scale` brings it to metres before its centre of
// gravity is computed.
TEST(SceneObjects, AMeshObjectIsScaledIntoMetres) {
  const fs::path folder = test::scratchDir("scene_scale");
  modeling::saveMesh(modeling::makeBox({0, 0, 0}, {40, 20, 10}), folder / "brick_mm.ply");
  write(folder / "scene.yaml",
        "objects:\n  - name: brick\n    mesh: brick_mm.ply\n    scale: 0.001\n");
  const modeling::Scene scene = modeling::loadScene(folder / "scene.yaml");
  ASSERT_EQ(scene.objects.size(), 1u);
  EXPECT_NEAR(modeling::boundingBox(scene.objects[0].mesh).max.x(), 0.04, 1e-12);
  EXPECT_NEAR((scene.objects[0].centre_of_gravity - Eigen::Vector3d(0.02, 0.01, 0.005)).norm(), 0.0,
              1e-12);
  write(folder / "scene.yaml",
        "objects:\n  - name: brick\n    box: {size: [1, 1, 1]}\n    scale: 0.001\n");
  EXPECT_THAT(srps::test::thrownMessage<modeling::RobotDescriptionError>(
                  [&] { modeling::loadScene(folder / "scene.yaml"); }),
              HasSubstr("objects[0].scale: applies to a mesh file only"));
}
