#include "apps/srps/scene_gltf.hpp"

#include <tiny_gltf.h>

#include <algorithm>
#include <cmath>
#include <cstring>
#include <limits>
#include <map>
#include <sstream>
#include <stdexcept>
#include <tuple>

namespace srps::app {
namespace {

// Appends `count` values of `size` bytes to the buffer, 4-byte aligned, as a buffer view; its
// index.
int addView(tinygltf::Model& model, const void* data, std::size_t bytes, int target) {
  std::vector<unsigned char>& buffer = model.buffers.front().data;
  while (buffer.size() % 4 != 0) buffer.push_back(0);
  tinygltf::BufferView view;
  view.buffer = 0;
  view.byteOffset = buffer.size();
  view.byteLength = bytes;
  view.target = target;
  const auto* begin = static_cast<const unsigned char*>(data);
  buffer.insert(buffer.end(), begin, begin + bytes);
  model.bufferViews.push_back(view);
  return static_cast<int>(model.bufferViews.size()) - 1;
}

int addMesh(tinygltf::Model& model, const modeling::Mesh& mesh, int material) {
  std::vector<float> positions;
  std::vector<double> lo(3, std::numeric_limits<double>::infinity()),
      hi(3, -std::numeric_limits<double>::infinity());
  for (const Eigen::Vector3d& v : mesh.vertices)
    for (int a = 0; a < 3; ++a) {
      const float value = static_cast<float>(v[a]);
      positions.push_back(value);
      lo[static_cast<std::size_t>(a)] =
          std::min(lo[static_cast<std::size_t>(a)], static_cast<double>(value));
      hi[static_cast<std::size_t>(a)] =
          std::max(hi[static_cast<std::size_t>(a)], static_cast<double>(value));
    }
  std::vector<std::uint32_t> indices;
  for (const auto& t : mesh.triangles)
    for (int k = 0; k < 3; ++k) indices.push_back(static_cast<std::uint32_t>(t[k]));

  tinygltf::Accessor position;
  position.bufferView = addView(model, positions.data(), positions.size() * sizeof(float),
                                TINYGLTF_TARGET_ARRAY_BUFFER);
  position.componentType = TINYGLTF_COMPONENT_TYPE_FLOAT;
  position.count = mesh.vertices.size();
  position.type = TINYGLTF_TYPE_VEC3;
  position.minValues = lo;
  position.maxValues = hi;
  model.accessors.push_back(position);
  const int position_index = static_cast<int>(model.accessors.size()) - 1;

  tinygltf::Accessor index;
  index.bufferView = addView(model, indices.data(), indices.size() * sizeof(std::uint32_t),
                             TINYGLTF_TARGET_ELEMENT_ARRAY_BUFFER);
  index.componentType = TINYGLTF_COMPONENT_TYPE_UNSIGNED_INT;
  index.count = indices.size();
  index.type = TINYGLTF_TYPE_SCALAR;
  model.accessors.push_back(index);

  tinygltf::Primitive primitive;
  primitive.attributes["POSITION"] = position_index;
  primitive.indices = static_cast<int>(model.accessors.size()) - 1;
  primitive.material = material;
  primitive.mode = TINYGLTF_MODE_TRIANGLES;
  tinygltf::Mesh gltf_mesh;
  gltf_mesh.primitives.push_back(primitive);
  model.meshes.push_back(gltf_mesh);
  return static_cast<int>(model.meshes.size()) - 1;
}

}  // namespace

std::string gltfBinary(const std::vector<GltfGroup>& groups) {
  tinygltf::Model model;
  model.asset.version = "2.0";
  model.asset.generator = "srps";
  model.buffers.emplace_back();
  std::map<std::tuple<int, int, int, int>, int> materials;
  const auto materialFor = [&](const perception::Rgb& colour, double alpha) {
    const auto key = std::make_tuple(int(colour.r), int(colour.g), int(colour.b),
                                     static_cast<int>(std::lround(alpha * 255)));
    const auto found = materials.find(key);
    if (found != materials.end()) return found->second;
    tinygltf::Material material;
    material.name = "rgb " + std::to_string(colour.r) + " " + std::to_string(colour.g) + " " +
                    std::to_string(colour.b);
    // glTF's base colour is linear; the drawing's colours are sRGB.
    const auto linear = [](std::uint8_t c) { return std::pow(c / 255.0, 2.2); };
    material.pbrMetallicRoughness.baseColorFactor = {linear(colour.r), linear(colour.g),
                                                     linear(colour.b), alpha};
    material.pbrMetallicRoughness.metallicFactor = 0.0;
    material.pbrMetallicRoughness.roughnessFactor = 0.8;
    material.doubleSided = true;
    if (alpha < 1.0) material.alphaMode = "BLEND";
    model.materials.push_back(material);
    return materials[key] = static_cast<int>(model.materials.size()) - 1;
  };

  tinygltf::Node root;
  root.name = "srps world (z up)";
  root.rotation = {-std::sqrt(0.5), 0.0, 0.0, std::sqrt(0.5)};  // z up to glTF's y up
  model.nodes.push_back(root);
  for (const GltfGroup& group : groups) {
    tinygltf::Node group_node;
    group_node.name = group.name;
    for (std::size_t i = 0; i < group.drawing.items.size(); ++i) {
      const perception::OverlayItem& item = group.drawing.items[i];
      if (!item.mesh || item.mesh->triangles.empty()) continue;
      tinygltf::Node node;
      node.name = group.name + " / " + std::to_string(i);
      node.mesh = addMesh(model, *item.mesh, materialFor(item.colour, item.alpha));
      const Eigen::Matrix4d m = item.world_T_mesh.matrix();
      node.matrix.assign(m.data(), m.data() + 16);  // column-major, as glTF wants
      model.nodes.push_back(node);
      group_node.children.push_back(static_cast<int>(model.nodes.size()) - 1);
    }
    model.nodes.push_back(group_node);
    model.nodes.front().children.push_back(static_cast<int>(model.nodes.size()) - 1);
  }
  tinygltf::Scene scene;
  scene.name = "srps cell";
  scene.nodes.push_back(0);
  model.scenes.push_back(scene);
  model.defaultScene = 0;

  std::ostringstream out;
  tinygltf::TinyGLTF writer;
  if (!writer.WriteGltfSceneToStream(&model, out, false, true))
    throw std::runtime_error("scene.glb: TinyGLTF could not write the scene");
  return out.str();
}

}  // namespace srps::app
