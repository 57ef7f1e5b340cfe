#include "modeling/world/object_library.hpp"

#include "modeling/ascii_case.hpp"
#include "modeling/geometry/mesh_io.hpp"
#include "modeling/geometry/mesh_measures.hpp"
#include "modeling/world/detail/scene_entry_reader.hpp"

#include <algorithm>
#include <map>
#include <set>

namespace srps::modeling {
namespace {

constexpr const char* kIndexName = "library.yaml";

bool isMeshFile(const std::filesystem::path& path) {
  const std::string extension = asciiLower(path.extension().string());
  return extension == ".off" || extension == ".ply" || extension == ".obj" || extension == ".stl";
}

std::filesystem::path normalised(const std::filesystem::path& path) {
  std::error_code error;
  const std::filesystem::path canonical = std::filesystem::weakly_canonical(path, error);
  return error ? path.lexically_normal() : canonical;
}

// Surface centroid, for an open mesh (a scan) that encloses no volume.
Eigen::Vector3d areaCentroid(const Mesh& mesh) {
  Eigen::Vector3d sum = Eigen::Vector3d::Zero();
  double total = 0.0;
  for (std::size_t t = 0; t < mesh.triangleCount(); ++t) {
    const double area = 0.5 * mesh.areaNormal(t).norm();
    sum += area * (mesh.corner(t, 0) + mesh.corner(t, 1) + mesh.corner(t, 2)) / 3.0;
    total += area;
  }
  return sum / total;
}

class LibraryIndexReader : public SceneEntryReader {
 public:
  using SceneEntryReader::SceneEntryReader;

  ReferenceImage image(const YAML::Node& node, const std::string& field) const {
    requireMapping(node, field, {"file", "width", "pose"});
    ReferenceImage image;
    image.file = path(required(node, "file", field + ".file"), field + ".file");
    std::error_code error;
    if (!std::filesystem::is_regular_file(image.file, error))
      fail(field + ".file", "no such image: " + image.file.string(), node["file"]);
    image.width = positive(required(node, "width", field + ".width"), field + ".width");
    image.object_T_image = optionalPose(node, field);
    return image;
  }

  ObjectSymmetry symmetry(const YAML::Node& node, const std::string& field) const {
    requireMapping(node, field, {"axis", "point", "order"});
    ObjectSymmetry symmetry;
    const std::vector<double> a =
        numbers(required(node, "axis", field + ".axis"), field + ".axis", 3);
    symmetry.axis = Eigen::Vector3d(a[0], a[1], a[2]);
    if (!(symmetry.axis.norm() > 1e-9))
      fail(field + ".axis", "expected a non-zero direction", node["axis"]);
    symmetry.axis.normalize();
    if (node["point"]) {
      const std::vector<double> p = numbers(node["point"], field + ".point", 3);
      symmetry.point = Eigen::Vector3d(p[0], p[1], p[2]);
    }
    if (node["order"]) {
      const double order = number(node["order"], field + ".order");
      if (order != std::floor(order) || order < 0 || order == 1 || order > 360)
        fail(field + ".order", "expected 0 (continuous) or a whole number of turns from 2 to 360",
             node["order"]);
      symmetry.order = static_cast<int>(order);
    }
    return symmetry;
  }
};

double unitScale(const DescriptionReader& reader, const YAML::Node& node) {
  const auto scale = metresPerUnit(reader.text(node, "units"));
  if (!scale)
    reader.fail("units", "expected m, cm or mm, got " + DescriptionReader::describeNode(node),
                node);
  return *scale;
}

}  // namespace

std::optional<double> metresPerUnit(const std::string& unit) {
  if (unit == "m") return 1.0;
  if (unit == "cm") return 0.01;
  if (unit == "mm") return 0.001;
  return std::nullopt;
}

ObjectLibrary loadObjectLibrary(const std::filesystem::path& folder) {
  std::error_code error;
  if (!std::filesystem::is_directory(folder, error))
    throw ObjectLibraryError(
        folder.string() + ": " +
        (std::filesystem::exists(folder, error) ? "is not a folder" : "no such folder") +
        " (a model library is a folder of meshes)");
  ObjectLibrary library;
  library.folder = folder;
  std::set<std::string> names;
  std::set<std::filesystem::path> indexed;
  double scale = 1.0;
  const std::filesystem::path index = folder / kIndexName;
  if (std::filesystem::exists(index, error)) {
    library.index = index;
    try {
      const YAML::Node root = loadDescriptionDocument(index);
      const DescriptionReader top(index.string());
      if (!root.IsNull()) top.requireMapping(root, "", {"units", "objects"});
      if (root["units"]) scale = unitScale(top, root["units"]);
      const LibraryIndexReader reader(index.string(), folder, scale);
      if (root["objects"]) {
        const YAML::Node list = reader.sequence(root["objects"], "objects");
        for (std::size_t i = 0; i < list.size(); ++i) {
          const std::string field = "objects[" + std::to_string(i) + "]";
          if (!list[i]["mesh"])
            reader.fail(field, "a library object needs its mesh file ('mesh')", list[i]);
          LibraryObject entry;
          entry.object =
              reader.object(list[i], field, names, ObjectEntryKeys{false, {"symmetry", "image"}});
          entry.file = reader.path(list[i]["mesh"], field + ".mesh");
          if (list[i]["symmetry"])
            entry.symmetry = reader.symmetry(list[i]["symmetry"], field + ".symmetry");
          if (list[i]["image"]) entry.image = reader.image(list[i]["image"], field + ".image");
          if (!(surfaceArea(entry.object.mesh) > 0.0))
            reader.fail(field + ".mesh", "the mesh " + entry.file.string() + " has no area",
                        list[i]["mesh"]);
          indexed.insert(normalised(entry.file));
          library.objects.push_back(std::move(entry));
        }
      }
    } catch (const RobotDescriptionError& failure) {
      throw ObjectLibraryError(failure.what());
    }
  }

  std::vector<std::filesystem::path> files;
  for (const auto& entry : std::filesystem::directory_iterator(folder, error))
    if (entry.is_regular_file(error) && isMeshFile(entry.path()) &&
        !indexed.contains(normalised(entry.path())))
      files.push_back(entry.path());
  if (error)
    throw ObjectLibraryError(folder.string() + ": cannot list the folder: " + error.message());
  std::sort(files.begin(), files.end());
  std::map<std::string, std::filesystem::path> by_name;
  for (const std::filesystem::path& file : files) {
    LibraryObject entry;
    entry.file = file;
    entry.object.name = file.stem().string();
    if (!names.insert(asciiLower(entry.object.name)).second) {
      const auto other = by_name.find(asciiLower(entry.object.name));
      throw ObjectLibraryError(
          file.string() + ": the name '" + entry.object.name + "' is already taken" +
          (other != by_name.end() ? " by " + other->second.string() : " by an index entry") +
          " (objects are named by their file stems)");
    }
    by_name[asciiLower(entry.object.name)] = file;
    try {
      entry.object.mesh = loadMesh(file);
    } catch (const MeshFileError& failure) {
      throw ObjectLibraryError(failure.what());
    }
    if (!(surfaceArea(entry.object.mesh) > 0.0))
      throw ObjectLibraryError(file.string() + ": the mesh has no area");
    for (Eigen::Vector3d& v : entry.object.mesh.vertices) v *= scale;
    entry.object.mesh_source = file.string();
    const auto centroid = volumeCentroid(entry.object.mesh);
    entry.object.centre_of_gravity = centroid ? *centroid : areaCentroid(entry.object.mesh);
    entry.object.touchable.assign(entry.object.mesh.triangleCount(), true);
    library.objects.push_back(std::move(entry));
  }
  if (library.objects.empty())
    throw ObjectLibraryError(folder.string() +
                             ": holds no mesh (.off, .ply, .obj or .stl) and no index objects");
  return library;
}

}  // namespace srps::modeling
