#include "grasping/evaluation/grasp_file.hpp"

#include "modeling/input_file.hpp"

#include <nlohmann/json.hpp>

#include <cmath>
#include <fstream>
#include <sstream>

namespace srps::grasping {

namespace {

[[noreturn]] void fail(const std::string& source, const std::string& field,
                       const std::string& why) {
  throw GraspFileError(source + ": " + field + ": " + why);
}

Eigen::Vector3d vector3(const nlohmann::json& json, const std::string& source,
                        const std::string& field) {
  if (!json.is_array() || json.size() != 3) fail(source, field, "expected an array of 3 numbers");
  Eigen::Vector3d v;
  for (int k = 0; k < 3; ++k) {
    const auto& x = json[static_cast<std::size_t>(k)];
    if (!x.is_number()) fail(source, field, "expected an array of 3 numbers");
    v[k] = x.get<double>();
    if (!std::isfinite(v[k])) fail(source, field, "non-finite value");
  }
  return v;
}

double number(const nlohmann::json& json, const std::string& source, const std::string& field) {
  if (!json.is_number()) fail(source, field, "expected a number");
  const double x = json.get<double>();
  if (!std::isfinite(x)) fail(source, field, "non-finite value");
  return x;
}

// nlohmann reports the byte offset of a syntax error; users want the line and column.
std::string lineColumn(const std::string& text, std::size_t byte) {
  std::size_t line = 1, column = 1;
  for (std::size_t i = 0; i + 1 < byte && i < text.size(); ++i) {
    if (text[i] == '\n')
      ++line, column = 1;
    else
      ++column;
  }
  return std::to_string(line) + ":" + std::to_string(column);
}

}  // namespace

Grasp graspFromJson(const nlohmann::json& json, const std::string& source) {
  if (!json.is_object()) fail(source, "top level", "expected a JSON object");
  if (!json.contains("contacts")) fail(source, "contacts", "missing");
  const auto& contacts = json["contacts"];
  if (!contacts.is_array()) fail(source, "contacts", "expected an array");
  Grasp grasp;
  for (std::size_t i = 0; i < contacts.size(); ++i) {
    const std::string field = "contacts[" + std::to_string(i) + "]";
    const auto& c = contacts[i];
    if (!c.is_object()) fail(source, field, "expected an object with p, n and mu");
    for (const char* key : {"p", "n", "mu"})
      if (!c.contains(key)) fail(source, field + "." + key, "missing");
    Contact contact;
    contact.position = vector3(c["p"], source, field + ".p");
    contact.normal = vector3(c["n"], source, field + ".n");
    const double length = contact.normal.norm();
    if (length > 0.0) contact.normal /= length;
    contact.mu = number(c["mu"], source, field + ".mu");
    if (contact.mu < 0.0) fail(source, field + ".mu", "friction coefficient must not be negative");
    grasp.contacts.push_back(contact);
  }
  if (!json.contains("com"))
    fail(source, "com", "missing (the centre of gravity, torque reference)");
  grasp.centre_of_mass = vector3(json["com"], source, "com");
  if (json.contains("lambda") && !json["lambda"].is_null()) {
    grasp.lambda = number(json["lambda"], source, "lambda");
    if (!(*grasp.lambda > 0.0)) fail(source, "lambda", "must be positive");
  }
  if (json.contains("star_centre") && !json["star_centre"].is_null())
    grasp.star_centre = vector3(json["star_centre"], source, "star_centre");
  return grasp;
}

Grasp readGraspFile(const std::filesystem::path& path, std::optional<std::size_t> index) {
  const std::string source = path.string();
  if (auto problem = modeling::inputFileProblem(path, "grasp file", 64u << 20))
    throw GraspFileError(*problem);
  std::ifstream in(path, std::ios::binary);
  if (!in) throw GraspFileError(source + ": cannot open the file");
  std::ostringstream buffer;
  buffer << in.rdbuf();
  const std::string text = buffer.str();
  nlohmann::json json;
  try {
    json = nlohmann::json::parse(text);
  } catch (const nlohmann::json::exception& e) {
    std::string what = e.what();
    // nlohmann's "[json.exception.parse_error.101] parse error at line 3, column 2: syntax error
    // ..." loses its prefix and its position, which leads the message as file:line:column instead.
    if (const auto bracket = what.find("] ");
        what.starts_with("[json.exception.") && bracket != std::string::npos)
      what.erase(0, bracket + 2);
    if (const auto colon = what.find(": ");
        what.starts_with("parse error at line ") && colon != std::string::npos)
      what.erase(0, colon + 2);
    // A syntax error knows its byte; a number beyond a double (out_of_range.406) only names
    // itself, in quotes, so it is looked up in the text.
    std::size_t byte = 0;
    if (const auto* syntax = dynamic_cast<const nlohmann::json::parse_error*>(&e)) {
      byte = syntax->byte;
    } else if (const auto open = what.find('\''), close = what.rfind('\'');
               open != std::string::npos && close > open) {
      const std::size_t at = text.find(what.substr(open + 1, close - open - 1));
      if (at != std::string::npos) byte = at + 1;
    }
    throw GraspFileError(source + (byte > 0 ? ":" + lineColumn(text, byte) : std::string()) + ": " +
                         what);
  }
  if (json.is_object() && json.contains("grasps")) {
    const nlohmann::json& grasps = json["grasps"];
    if (!grasps.is_array()) throw GraspFileError(source + ": grasps: expected an array of grasps");
    if (grasps.empty()) {
      std::string why = source + ": the plan holds no grasps";
      if (json.contains("no_grasps_reason") && json["no_grasps_reason"].is_string())
        why += " (" + json["no_grasps_reason"].get<std::string>() + ")";
      throw GraspFileError(why);
    }
    const std::size_t k = index.value_or(0);
    if (k >= grasps.size())
      throw GraspFileError(source + ": grasps[" + std::to_string(k) + "]: the plan holds " +
                           std::to_string(grasps.size()) + " grasps (indices 0 to " +
                           std::to_string(grasps.size() - 1) + ")");
    return graspFromJson(grasps[k], source + ": grasps[" + std::to_string(k) + "]");
  }
  if (index && *index != 0)
    throw GraspFileError(source + ": a single grasp, not a plan: there is no grasp " +
                         std::to_string(*index));
  return graspFromJson(json, source);
}

nlohmann::json graspToJson(const Grasp& grasp) {
  auto vec = [](const Eigen::Vector3d& v) { return nlohmann::json::array({v.x(), v.y(), v.z()}); };
  nlohmann::json contacts = nlohmann::json::array();
  for (const Contact& c : grasp.contacts)
    contacts.push_back({{"p", vec(c.position)}, {"n", vec(c.normal)}, {"mu", c.mu}});
  nlohmann::json json{{"contacts", contacts}, {"com", vec(grasp.centre_of_mass)}};
  if (grasp.lambda) json["lambda"] = *grasp.lambda;
  if (grasp.star_centre) json["star_centre"] = vec(*grasp.star_centre);
  return json;
}

}  // namespace srps::grasping
