#include "modeling/robots/hand_description.hpp"

#include "modeling/robots/detail/description_reader.hpp"

#include <sstream>
#include <stdexcept>
#include <string>
#include <utility>
#include <vector>

namespace srps::modeling {
namespace {

class HandReader : public DescriptionReader {
 public:
  using DescriptionReader::DescriptionReader;

  FingerDescription finger(const YAML::Node& node, const std::string& field) const {
    requireMapping(node, field, {"name", "base", "lengths", "limits"});
    FingerDescription finger;
    finger.name = text(required(node, "name", field + ".name"), field + ".name");
    finger.palm_T_base = pose(required(node, "base", field + ".base"), field + ".base");
    const std::vector<double> lengths =
        numbers(required(node, "lengths", field + ".lengths"), field + ".lengths", 4);
    const YAML::Node limits = required(node, "limits", field + ".limits");
    if (!limits.IsSequence() || limits.size() != 4)
      fail(
          field + ".limits",
          "expected four [min, max] pairs (abduction, three flexions), got " + describeNode(limits),
          limits);
    for (std::size_t k = 0; k < 4; ++k) {
      const std::string where = field + ".limits[" + std::to_string(k) + "]";
      const std::vector<double> pair = numbers(limits[k], where, 2);
      if (pair[0] > pair[1]) {
        std::ostringstream what;
        what << "minimum " << pair[0] << " deg exceeds maximum " << pair[1] << " deg";
        fail(where, what.str(), limits[k]);
      }
      finger.lengths[k] = lengths[k];
      finger.q_min[k] = pair[0] * kDegree;
      finger.q_max[k] = pair[1] * kDegree;
    }
    return finger;
  }

  HandModel hand(const YAML::Node& root) const {
    requireMapping(root, "", {"name", "palm", "tip_radius", "phalanx_radius", "mount", "fingers"});
    HandDescription description;
    if (root["name"]) description.name = text(root["name"], "name");
    const YAML::Node palm = required(root, "palm", "palm");
    requireMapping(palm, "palm", {"half_extents"});
    const std::vector<double> half =
        numbers(required(palm, "half_extents", "palm.half_extents"), "palm.half_extents", 3);
    description.palm_half_extents = Eigen::Vector3d(half[0], half[1], half[2]);
    description.tip_radius = number(required(root, "tip_radius", "tip_radius"), "tip_radius");
    description.phalanx_radius =
        number(required(root, "phalanx_radius", "phalanx_radius"), "phalanx_radius");
    if (root["mount"]) description.flange_T_palm = pose(root["mount"], "mount");
    const YAML::Node fingers = required(root, "fingers", "fingers");
    if (!fingers.IsSequence() || fingers.size() == 0)
      fail("fingers", "expected a non-empty sequence of fingers, got " + describeNode(fingers),
           fingers);
    for (std::size_t i = 0; i < fingers.size(); ++i)
      description.fingers.push_back(finger(fingers[i], "fingers[" + std::to_string(i) + "]"));
    try {
      return HandModel(std::move(description));
    } catch (const std::invalid_argument& error) {
      throw RobotDescriptionError(file() + ": " + error.what());
    }
  }
};

}  // namespace

namespace {

HandModel readHand(const YAML::Node& root, const std::string& source) {
  const HandReader reader(source);
  try {
    return reader.hand(root);
  } catch (const YAML::Exception& error) {
    throw RobotDescriptionError(source + ": " + error.what());
  }
}

}  // namespace

HandModel loadHandModel(const std::filesystem::path& path) {
  return readHand(loadDescriptionDocument(path), path.string());
}

HandModel parseHandModel(const std::string& text, const std::string& source) {
  return readHand(parseDescriptionDocument(text, source), source);
}

}  // namespace srps::modeling
