#include "perception/point_cloud.hpp"

#include "modeling/ascii_case.hpp"
#include "modeling/geometry/mesh_topology.hpp"
#include "modeling/geometry/surface_samples.hpp"
#include "modeling/input_file.hpp"

#include <pcl/PCLPointCloud2.h>
#include <pcl/common/io.h>
#include <pcl/console/print.h>
#include <pcl/conversions.h>
#include <pcl/io/pcd_io.h>
#include <pcl/io/ply_io.h>
#include <pcl/point_types.h>

#include <cmath>
#include <fstream>
#include <set>
#include <sstream>

namespace srps::perception {
namespace {

// 2 GB of text holds about 60 million points: more than any scan recognition is meant for.
constexpr std::uintmax_t kMaxCloudBytes = 2'000'000'000;

// PCL's PCD reader trusts the header it parses (a file with none crashes it), so the header is
// checked first: every line up to DATA is a comment or one of the format's keywords, and the
// keywords the points depend on are all there.
std::optional<std::string> pcdHeaderProblem(const std::filesystem::path& path) {
  std::ifstream in(path, std::ios::binary);
  std::set<std::string> seen;
  std::string line;
  for (int number = 1; number <= 64 && std::getline(in, line); ++number) {
    if (line.empty() || line[0] == '#') continue;
    std::istringstream words(line);
    std::string key;
    words >> key;
    static const std::set<std::string> keys = {"VERSION", "FIELDS", "SIZE",      "TYPE",   "COUNT",
                                               "WIDTH",   "HEIGHT", "VIEWPOINT", "POINTS", "DATA"};
    if (!keys.contains(key))
      return path.string() + ":" + std::to_string(number) +
             ": expected a PCD header keyword (VERSION, FIELDS, SIZE, TYPE, COUNT, WIDTH, HEIGHT, "
             "VIEWPOINT, POINTS or DATA)";
    seen.insert(key);
    if (key == "DATA") {
      std::string kind;
      words >> kind;
      if (kind != "ascii" && kind != "binary" && kind != "binary_compressed")
        return path.string() + ":" + std::to_string(number) +
               ": DATA must be ascii, binary or binary_compressed";
      for (const char* needed : {"FIELDS", "SIZE", "TYPE", "WIDTH", "HEIGHT", "POINTS"})
        if (!seen.contains(needed))
          return path.string() + ": the PCD header has no " + needed + " line";
      return std::nullopt;
    }
  }
  return path.string() +
         ": no PCD header (its last line is DATA ascii, binary or binary_compressed)";
}

}  // namespace

PointCloud loadPointCloud(const std::filesystem::path& path, double scale) {
  if (const auto problem = modeling::inputFileProblem(path, "point cloud", kMaxCloudBytes))
    throw PointCloudError(*problem);
  std::error_code error;
  if (!std::filesystem::exists(path, error))
    throw PointCloudError(path.string() + ": no such file");
  if (!(scale > 0.0) || !std::isfinite(scale))
    throw PointCloudError(path.string() + ": the unit scale must be a positive number");
  // PCL reports on stderr what it skips (faces, missing fields); the outcome is judged here.
  pcl::console::setVerbosityLevel(pcl::console::L_ALWAYS);
  pcl::PCLPointCloud2 blob;
  Eigen::Vector4f origin = Eigen::Vector4f::Zero();
  Eigen::Quaternionf orientation = Eigen::Quaternionf::Identity();
  int version = 0;
  const std::string extension = modeling::asciiLower(path.extension().string());
  int status = -1;
  try {
    if (extension == ".pcd") {
      if (const auto problem = pcdHeaderProblem(path)) throw PointCloudError(*problem);
      status = pcl::PCDReader().read(path.string(), blob, origin, orientation, version);
    } else if (extension == ".ply") {
      status = pcl::PLYReader().read(path.string(), blob, origin, orientation, version);
    } else {
      throw PointCloudError(path.string() + ": expected a point cloud in .ply or .pcd format");
    }
  } catch (const PointCloudError&) {
    throw;
  } catch (const std::exception& failure) {
    throw PointCloudError(path.string() + ": cannot read the point cloud: " + failure.what());
  }
  if (status < 0)
    throw PointCloudError(path.string() + ": cannot read the point cloud (malformed or truncated " +
                          extension + " file)");
  if (pcl::getFieldIndex(blob, "x") < 0 || pcl::getFieldIndex(blob, "y") < 0 ||
      pcl::getFieldIndex(blob, "z") < 0)
    throw PointCloudError(path.string() + ": the points have no x, y, z coordinates");
  const bool has_normals = pcl::getFieldIndex(blob, "normal_x") >= 0 &&
                           pcl::getFieldIndex(blob, "normal_y") >= 0 &&
                           pcl::getFieldIndex(blob, "normal_z") >= 0;
  // PCL's conversion indexes the first point of an empty cloud, so an empty file stops here.
  if (static_cast<std::size_t>(blob.width) * blob.height == 0)
    throw PointCloudError(path.string() + ": the cloud has no points");
  pcl::PointCloud<pcl::PointXYZ> xyz;
  pcl::PointCloud<pcl::Normal> normals;
  pcl::fromPCLPointCloud2(blob, xyz);
  if (has_normals) pcl::fromPCLPointCloud2(blob, normals);

  PointCloud cloud;
  cloud.viewpoint = scale * origin.head<3>().cast<double>();
  std::size_t missing_normals = 0;
  for (std::size_t i = 0; i < xyz.size(); ++i) {
    const Eigen::Vector3d p = xyz[i].getVector3fMap().cast<double>();
    if (!p.allFinite()) continue;  // an organised scan marks pixels without a return as NaN
    const Eigen::Vector3d point = scale * p;
    if (!point.allFinite() || point.cwiseAbs().maxCoeff() > 1e4)
      throw PointCloudError(path.string() + ": point " + std::to_string(i) + " lies beyond 10 km");
    cloud.points.push_back(point);
    if (has_normals) {
      const Eigen::Vector3d n = normals[i].getNormalVector3fMap().cast<double>();
      const double length = n.norm();
      if (std::isfinite(length) && length > 1e-12) {
        cloud.normals.push_back(n / length);
      } else {
        cloud.normals.push_back(Eigen::Vector3d::Zero());
        ++missing_normals;
      }
    }
  }
  if (cloud.points.empty())
    throw PointCloudError(path.string() + ": the cloud has no points with finite coordinates");
  // Normals for only part of the points are no normals: recognition estimates them all anew.
  if (missing_normals > 0) cloud.normals.clear();
  return cloud;
}

PointCloud cloudFromMesh(const modeling::Mesh& mesh, double spacing, std::uint32_t seed,
                         const std::optional<Eigen::Vector3d>& scan_viewpoint) {
  modeling::Mesh oriented = mesh;
  const bool scan = scan_viewpoint && !modeling::analyzeTopology(mesh).closed();
  if (!scan) modeling::orientOutward(oriented);
  PointCloud cloud;
  if (scan) cloud.viewpoint = scan_viewpoint;
  for (const modeling::SurfaceSample& sample : modeling::sampleSurface(oriented, spacing, seed)) {
    Eigen::Vector3d normal = sample.normal;
    if (scan && normal.dot(*scan_viewpoint - sample.point) < 0.0) normal = -normal;
    cloud.points.push_back(sample.point);
    cloud.normals.push_back(normal);
  }
  return cloud;
}

}  // namespace srps::perception
