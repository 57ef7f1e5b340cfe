#include "apps/srps/trace_json.hpp"

#include "apps/srps/json_output.hpp"

#include <cstdio>
#include <stdexcept>

namespace srps::app {

nlohmann::json traceJson(const std::vector<control::TraceStep>& trace) {
  nlohmann::json steps = nlohmann::json::array();
  for (const control::TraceStep& step : trace) {
    nlohmann::json contacts = nlohmann::json::array();
    for (const control::TraceContact& c : step.contacts)
      contacts.push_back({{"segment", c.segment},
                          {"fingertip", c.fingertip},
                          {"object", c.object},
                          {"point", vec(c.point)},
                          {"normal", vec(c.normal)},
                          {"depth", c.depth},
                          {"force", vec(c.force)}});
    nlohmann::json objects = nlohmann::json::array();
    for (const Eigen::Isometry3d& pose : step.objects) objects.push_back(poseRows(pose));
    steps.push_back(
        {{"time", step.time},
         {"arm", std::vector<double>(step.arm.data(), step.arm.data() + 6)},
         {"hand", step.hand},
         {"contacts", contacts},
         {"held", step.held},
         {"held_object", step.held ? nlohmann::json(step.held_object) : nlohmann::json(nullptr)},
         {"command", step.command},
         {"line", step.line},
         {"objects", objects}});
  }
  return steps;
}

modeling::HandConfiguration handFromValues(const std::vector<double>& values,
                                           const std::string& where) {
  if (values.size() != 12)
    throw std::invalid_argument(where + ": expected 12 hand joint values, got " +
                                std::to_string(values.size()));
  modeling::HandConfiguration hand;
  for (int f = 0; f < 3; ++f)
    hand.fingers.emplace_back(values[4 * f], values[4 * f + 1], values[4 * f + 2],
                              values[4 * f + 3]);
  return hand;
}

std::vector<RobotFrame> traceKeyFrames(const nlohmann::json& steps, const std::string& where) {
  if (!steps.is_array() || steps.empty())
    throw std::invalid_argument(where + ": no \"steps\" in the trace");
  std::vector<RobotFrame> frames;
  int last_line = -1;
  for (std::size_t i = 0; i < steps.size(); ++i) {
    const nlohmann::json& step = steps[i];
    const std::string at = where + ": steps[" + std::to_string(i) + "]";
    try {
      const int line = step.at("line").get<int>();
      if (line == last_line && i + 1 != steps.size()) continue;
      last_line = line;
      RobotFrame frame;
      const auto arm = step.at("arm").get<std::vector<double>>();
      if (arm.size() != 6) throw std::invalid_argument("expected 6 arm joint values");
      for (int k = 0; k < 6; ++k) frame.arm[k] = arm[static_cast<std::size_t>(k)];
      frame.hand = handFromValues(step.at("hand").get<std::vector<double>>(), at);
      for (const auto& rows : step.value("objects", nlohmann::json::array())) {
        Eigen::Isometry3d pose = Eigen::Isometry3d::Identity();
        for (int r = 0; r < 3; ++r)
          for (int c = 0; c < 4; ++c)
            pose.matrix()(r, c) =
                rows.at(static_cast<std::size_t>(r)).at(static_cast<std::size_t>(c)).get<double>();
        frame.objects.push_back(pose);
      }
      char label[16];
      std::snprintf(label, sizeof label, "_k%02zu", frames.size());
      frame.label = label;
      frame.describe = {{"step", i},
                        {"line", line},
                        {"command", step.value("command", "")},
                        {"time", step.value("time", 0.0)}};
      frames.push_back(std::move(frame));
    } catch (const nlohmann::json::exception& error) {
      throw std::invalid_argument(at + ": " + error.what());
    }
  }
  return frames;
}

}  // namespace srps::app
