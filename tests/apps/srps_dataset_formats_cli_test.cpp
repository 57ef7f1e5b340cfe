// Data sets as users have them: the demo's views written by this test as a COLMAP text model and
// as a PMVS layout read back (srps dataset-info) with the same cameras, to 1e-9.
#include "tests/apps/cli_process.hpp"
#include "tests/support/test_data.hpp"

#include <gtest/gtest.h>
#include <Eigen/Geometry>
#include <nlohmann/json.hpp>

#include <cstdio>
#include <fstream>
#include <string>

namespace srps {
namespace {

namespace fs = std::filesystem;

std::string full(double v) {
  char text[40];
  std::snprintf(text, sizeof text, "%.17g", v);
  return text;
}

Eigen::Matrix3d matrix3(const nlohmann::json& rows) {
  Eigen::Matrix3d m;
  for (int r = 0; r < 3; ++r)
    for (int c = 0; c < 3; ++c)
      m(r, c) = rows.at(static_cast<std::size_t>(r)).at(static_cast<std::size_t>(c)).get<double>();
  return m;
}

Eigen::Vector3d vector3(const nlohmann::json& v) {
  return {v[0].get<double>(), v[1].get<double>(), v[2].get<double>()};
}

// A binary PGM of `width` × `height`: black (the object, in PMVS's silhouettes) left of `split`.
void writePgm(const fs::path& file, int width, int height, int split) {
  std::ofstream out(file, std::ios::binary);
  out << "P5\n" << width << " " << height << "\n255\n";
  for (int y = 0; y < height; ++y)
    for (int x = 0; x < width; ++x) out.put(static_cast<char>(x < split ? 0 : 255));
}

void expectSameCameras(const nlohmann::json& original, const nlohmann::json& read,
                       const std::string& format) {
  EXPECT_EQ(read["format"], format);
  ASSERT_EQ(read["views"].size(), original["views"].size());
  for (std::size_t v = 0; v < original["views"].size(); ++v) {
    const auto& a = original["views"][v];
    const auto& b = read["views"][v];
    EXPECT_EQ(fs::path(a["image"].get<std::string>()).stem(),
              fs::path(b["image"].get<std::string>()).stem());
    EXPECT_EQ(a["size"], b["size"]);
    EXPECT_LT((matrix3(a["K"]) - matrix3(b["K"])).cwiseAbs().maxCoeff(), 1e-9)
        << format << " view " << v;
    EXPECT_LT((matrix3(a["R"]) - matrix3(b["R"])).cwiseAbs().maxCoeff(), 1e-9)
        << format << " view " << v;
    EXPECT_LT((vector3(a["t"]) - vector3(b["t"])).cwiseAbs().maxCoeff(), 1e-9)
        << format << " view " << v;
  }
}

TEST(SrpsDatasetFormats, AColmapModelAndAPmvsLayoutOfTheDemoGiveItsCameras) {
  const fs::path scratch = test::scratchDir("srps_dataset_formats");
  ASSERT_EQ(test::srps("demo --out " + (scratch / "demo").string(), scratch).exit_code, 0);
  const fs::path views = scratch / "demo" / "views";
  const test::ProcessResult info = test::srps("dataset-info " + views.string(), scratch);
  ASSERT_EQ(info.exit_code, 0) << info.err;
  const nlohmann::json original = nlohmann::json::parse(info.out);
  ASSERT_EQ(original["views"].size(), 12u);

  // COLMAP: sparse/0/cameras.txt (OPENCV, principal point in COLMAP's half-pixel convention),
  // images.txt (world-to-camera quaternion and translation, an empty points line each),
  // images/<name> and masks/<name>.png.
  const fs::path colmap = scratch / "colmap";
  fs::create_directories(colmap / "sparse" / "0");
  fs::create_directories(colmap / "images");
  fs::create_directories(colmap / "masks");
  std::ofstream cameras(colmap / "sparse" / "0" / "cameras.txt");
  std::ofstream images(colmap / "sparse" / "0" / "images.txt");
  cameras << "# Camera list with one line of data per camera:\n#   CAMERA_ID, MODEL, WIDTH, "
             "HEIGHT, PARAMS[]\n";
  images << "# Image list with two lines of data per image:\n";
  for (std::size_t v = 0; v < original["views"].size(); ++v) {
    const auto& view = original["views"][v];
    const Eigen::Matrix3d K = matrix3(view["K"]);
    const Eigen::Quaterniond q(matrix3(view["R"]));
    const Eigen::Vector3d t = vector3(view["t"]);
    const fs::path image = view["image"].get<std::string>();
    fs::copy_file(image, colmap / "images" / image.filename());
    fs::copy_file(view["mask"].get<std::string>(),
                  colmap / "masks" / (image.filename().string() + ".png"));
    cameras << v + 1 << " OPENCV " << view["size"][0] << " " << view["size"][1] << " "
            << full(K(0, 0)) << " " << full(K(1, 1)) << " " << full(K(0, 2) + 0.5) << " "
            << full(K(1, 2) + 0.5) << " 0 0 0 0\n";
    images << v + 10 << " " << full(q.w()) << " " << full(q.x()) << " " << full(q.y()) << " "
           << full(q.z()) << " " << full(t.x()) << " " << full(t.y()) << " " << full(t.z()) << " "
           << v + 1 << " " << image.filename().string() << "\n\n";
  }
  cameras.close();
  images.close();
  const test::ProcessResult colmap_info = test::srps("dataset-info " + colmap.string(), scratch);
  ASSERT_EQ(colmap_info.exit_code, 0) << colmap_info.err;
  const nlohmann::json from_colmap = nlohmann::json::parse(colmap_info.out);
  expectSameCameras(original, from_colmap, "colmap_text");
  for (const auto& view : from_colmap["views"]) EXPECT_EQ(view["silhouette_source"], "mask");

  // PMVS: txt/<k>.txt with CONTOUR and P = K [R t], visualize/<k>.png, silhouettes/<k>.pgm (black
  // is the object: the left quarter of each image here).
  const fs::path pmvs = scratch / "pmvs";
  for (const char* folder : {"txt", "visualize", "silhouettes"})
    fs::create_directories(pmvs / folder);
  for (std::size_t v = 0; v < original["views"].size(); ++v) {
    const auto& view = original["views"][v];
    Eigen::Matrix<double, 3, 4> Rt;
    Rt << matrix3(view["R"]), vector3(view["t"]);
    const Eigen::Matrix<double, 3, 4> P = matrix3(view["K"]) * Rt;
    char stem[32];
    std::snprintf(stem, sizeof stem, "%08zu", v);
    std::ofstream contour(pmvs / "txt" / (std::string(stem) + ".txt"));
    contour << "CONTOUR\n";
    for (int r = 0; r < 3; ++r)
      contour << full(P(r, 0)) << " " << full(P(r, 1)) << " " << full(P(r, 2)) << " "
              << full(P(r, 3)) << "\n";
    fs::copy_file(view["image"].get<std::string>(),
                  pmvs / "visualize" / (std::string(stem) + ".png"));
    writePgm(pmvs / "silhouettes" / (std::string(stem) + ".pgm"), view["size"][0].get<int>(),
             view["size"][1].get<int>(), view["size"][0].get<int>() / 4);
  }
  const test::ProcessResult pmvs_info = test::srps("dataset-info " + pmvs.string(), scratch);
  ASSERT_EQ(pmvs_info.exit_code, 0) << pmvs_info.err;
  const nlohmann::json from_pmvs = nlohmann::json::parse(pmvs_info.out);
  // Renamed by the layout: the views are compared in order, not by name.
  nlohmann::json renamed = original;
  for (std::size_t v = 0; v < renamed["views"].size(); ++v)
    renamed["views"][v]["image"] = from_pmvs["views"][v]["image"];
  expectSameCameras(renamed, from_pmvs, "pmvs");
  for (const auto& view : from_pmvs["views"]) {
    EXPECT_EQ(view["silhouette_source"], "mask");
    EXPECT_NEAR(view["silhouette_fraction"].get<double>(), 0.25, 1e-12);
  }

  // A broken line names its file and line.
  std::ofstream(colmap / "sparse" / "0" / "cameras.txt") << "1 FISHEYE 640 480 1 2 3\n";
  const test::ProcessResult broken = test::srps("dataset-info " + colmap.string(), scratch);
  EXPECT_EQ(broken.exit_code, 1);
  EXPECT_NE(broken.err.find("cameras.txt:1: camera model 'FISHEYE' is not supported"),
            std::string::npos)
      << broken.err;
  fs::remove_all(scratch);
}

}  // namespace
}  // namespace srps
