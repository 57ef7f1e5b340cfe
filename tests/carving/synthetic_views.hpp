#pragma once

// Synthetic multi-view sets for the carving tests: known cameras around a known mesh, masks
// rendered here by rasterising the projected triangles with OpenCV (a path independent of the
// carving code), and brute-force references written separately from the library.

#include "carving/visual_hull.hpp"
#include "modeling/geometry/mesh.hpp"
#include "modeling/geometry/mesh_measures.hpp"
#include "perception/camera.hpp"

#include <opencv2/core.hpp>
#include <opencv2/imgproc.hpp>

#include <algorithm>
#include <cmath>
#include <numbers>
#include <vector>

namespace srps::carving::test {

// A pinhole camera at `eye` looking at `target`, image y pointing down along world -z where it can.
inline perception::Camera lookAt(const Eigen::Vector3d& eye, const Eigen::Vector3d& target,
                                 double focal, int width, int height) {
  const Eigen::Vector3d forward = (target - eye).normalized();
  Eigen::Vector3d up = Eigen::Vector3d::UnitZ();
  if (std::abs(forward.dot(up)) > 0.9) up = Eigen::Vector3d::UnitY();
  const Eigen::Vector3d right = forward.cross(up).normalized();
  const Eigen::Vector3d down = forward.cross(right);
  Eigen::Matrix3d R;
  R.row(0) = right;
  R.row(1) = down;
  R.row(2) = forward;
  Eigen::Matrix3d K;
  K << focal, 0, (width - 1) / 2.0, 0, focal, (height - 1) / 2.0, 0, 0, 1;
  return perception::cameraFromKRt(K, R, -R * eye, width, height);
}

// `count` cameras on a circle `elevation` (radians) above the horizontal plane through the
// origin, all at `distance` from it and looking at it, the first at azimuth `phase`: a turntable
// rig (the Middlebury rings are one such circle).
inline std::vector<perception::Camera> ring(int count, double elevation, double distance,
                                            double phase = 0, double focal = 420, int width = 320,
                                            int height = 240) {
  std::vector<perception::Camera> cameras;
  for (int i = 0; i < count; ++i) {
    const double a = phase + 2 * std::numbers::pi * i / count;
    cameras.push_back(
        lookAt(distance * Eigen::Vector3d(std::cos(elevation) * std::cos(a),
                                          std::cos(elevation) * std::sin(a), std::sin(elevation)),
               Eigen::Vector3d::Zero(), focal, width, height));
  }
  return cameras;
}

// `ring` cameras on a horizontal circle plus `sphere` on a Fibonacci sphere, all at `distance`.
inline std::vector<perception::Camera> ringAndSphere(int ring, int sphere, double distance,
                                                     double focal = 420, int width = 320,
                                                     int height = 240) {
  std::vector<perception::Camera> cameras;
  for (int i = 0; i < ring; ++i) {
    const double a = 2 * std::numbers::pi * i / ring;
    cameras.push_back(lookAt(distance * Eigen::Vector3d(std::cos(a), std::sin(a), 0.15),
                             Eigen::Vector3d::Zero(), focal, width, height));
  }
  for (int i = 0; i < sphere; ++i) {
    const double z = 1 - (2.0 * i + 1) / sphere;
    const double r = std::sqrt(1 - z * z), a = i * std::numbers::pi * (3 - std::sqrt(5.0));
    cameras.push_back(lookAt(distance * Eigen::Vector3d(r * std::cos(a), r * std::sin(a), z),
                             Eigen::Vector3d::Zero(), focal, width, height));
  }
  return cameras;
}

// The test's own projection, written from the definition x = K (R X + t).
inline Eigen::Vector3d projectHomogeneous(const perception::Camera& camera,
                                          const Eigen::Vector3d& p) {
  const Eigen::Isometry3d camera_T_world = camera.world_T_camera.inverse();
  return camera.K * (camera_T_world * p);
}

// Mask of the mesh: each projected triangle filled, then grown by one pixel so that every pixel
// the projection touches is object (a mask that only holds pixels whose centre is covered would
// let a voxel centre near the outline round onto a background pixel).
inline perception::Mask renderMask(const modeling::Mesh& mesh, const perception::Camera& camera,
                                   bool grow = true) {
  cv::Mat image(camera.height, camera.width, CV_8U, cv::Scalar(0));
  for (std::size_t t = 0; t < mesh.triangleCount(); ++t) {
    std::vector<cv::Point> corners;
    for (int c = 0; c < 3; ++c) {
      const Eigen::Vector3d h = projectHomogeneous(camera, mesh.corner(t, c));
      corners.emplace_back(cvRound(h.x() / h.z() * 256), cvRound(h.y() / h.z() * 256));
    }
    cv::fillConvexPoly(image, corners, cv::Scalar(255), cv::LINE_8, 8);
  }
  if (grow) cv::dilate(image, image, cv::Mat::ones(3, 3, CV_8U));
  perception::Mask mask;
  mask.width = camera.width;
  mask.height = camera.height;
  mask.pixels.assign(image.datastart, image.dataend);
  return mask;
}

inline std::vector<CarvingView> renderViews(const modeling::Mesh& mesh,
                                            const std::vector<perception::Camera>& cameras) {
  std::vector<CarvingView> views;
  for (const auto& camera : cameras) views.push_back({camera, renderMask(mesh, camera)});
  return views;
}

// Scaled and moved so that its bounding box is centred on the origin with longest side `size`.
inline modeling::Mesh normalised(modeling::Mesh mesh, double size) {
  const modeling::AlignedBox box = modeling::boundingBox(mesh);
  const Eigen::Vector3d middle = 0.5 * (box.min + box.max);
  const double scale = size / (box.max - box.min).maxCoeff();
  for (auto& v : mesh.vertices) v = scale * (v - middle);
  return mesh;
}

// Leaves whose centre lies inside the closed mesh, by the parity of crossings of a vertical ray
// through each column of centres (brute force over all triangles; for meshes that do not fold
// over a column, where two triangles meeting at one height would be two crossings).
inline modeling::VoxelGrid solidLeaves(const modeling::Mesh& mesh, const LeafLattice& lattice) {
  modeling::VoxelGrid grid = lattice.emptyGrid();
  for (int j = 0; j < lattice.count.y(); ++j)
    for (int i = 0; i < lattice.count.x(); ++i) {
      const Eigen::Vector3d c = lattice.leafCentre(i, j, 0);
      std::vector<double> hits;
      for (std::size_t t = 0; t < mesh.triangleCount(); ++t) {
        const Eigen::Vector3d &a = mesh.corner(t, 0), &b = mesh.corner(t, 1),
                              &d = mesh.corner(t, 2);
        const double area = (b.x() - a.x()) * (d.y() - a.y()) - (d.x() - a.x()) * (b.y() - a.y());
        if (area == 0) continue;
        const double w0 =
            ((b.x() - c.x()) * (d.y() - c.y()) - (d.x() - c.x()) * (b.y() - c.y())) / area;
        const double w1 =
            ((d.x() - c.x()) * (a.y() - c.y()) - (a.x() - c.x()) * (d.y() - c.y())) / area;
        const double w2 = 1 - w0 - w1;
        if (w0 < 0 || w1 < 0 || w2 < 0) continue;
        hits.push_back(w0 * a.z() + w1 * b.z() + w2 * d.z());
      }
      std::sort(hits.begin(), hits.end());
      // A column through an edge or corner shared by triangles meets each of them at one height:
      // one crossing.
      hits.erase(std::unique(hits.begin(), hits.end(),
                             [](double a, double b) { return std::abs(a - b) < 1e-12; }),
                 hits.end());
      for (int k = 0; k < lattice.count.z(); ++k) {
        const double z = lattice.leafCentre(i, j, k).z();
        const auto below = std::lower_bound(hits.begin(), hits.end(), z) - hits.begin();
        grid.set(i, j, k, below % 2 == 1);
      }
    }
  return grid;
}

// The dense reference hull, from the definition: a centre survives unless a camera in front of
// which it lies projects it onto a background pixel of the image.
inline modeling::VoxelGrid referenceHull(const std::vector<CarvingView>& views,
                                         const LeafLattice& lattice) {
  modeling::VoxelGrid grid = lattice.emptyGrid();
  for (int k = 0; k < lattice.count.z(); ++k)
    for (int j = 0; j < lattice.count.y(); ++j)
      for (int i = 0; i < lattice.count.x(); ++i) {
        const Eigen::Vector3d c = lattice.leafCentre(i, j, k);
        bool keep = true;
        for (const auto& view : views) {
          const Eigen::Vector3d h = projectHomogeneous(view.camera, c);
          if (h.z() <= 0) continue;
          const int x = static_cast<int>(std::floor(h.x() / h.z() + 0.5));
          const int y = static_cast<int>(std::floor(h.y() / h.z() + 0.5));
          if (x < 0 || y < 0 || x >= view.silhouette.width || y >= view.silhouette.height) continue;
          if (!view.silhouette.at(x, y)) {
            keep = false;
            break;
          }
        }
        grid.set(i, j, k, keep);
      }
  return grid;
}

inline double volumeIoU(const modeling::VoxelGrid& a, const modeling::VoxelGrid& b) {
  std::size_t both = 0, either = 0;
  for (std::size_t p = 0; p < a.occupied.size(); ++p) {
    both += a.occupied[p] && b.occupied[p];
    either += a.occupied[p] || b.occupied[p];
  }
  return either ? static_cast<double>(both) / static_cast<double>(either) : 1.0;
}

}  // namespace srps::carving::test
