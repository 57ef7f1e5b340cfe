#include "apps/srps/command.hpp"
#include "apps/srps/json_output.hpp"

#include "grasping/evaluation/cone_refinement.hpp"
#include "grasping/evaluation/grasp_evaluator.hpp"
#include "grasping/evaluation/grasp_file.hpp"
#include "grasping/evaluation/grasp_quality.hpp"
#include "grasping/evaluation/star_equilibrium.hpp"
#include "grasping/planning/grasp_plan_file.hpp"

#include <algorithm>
#include <chrono>
#include <iostream>
#include <map>
#include <memory>
#include <optional>
#include <stdexcept>
#include <string>
#include <vector>

namespace srps::app {

namespace {

// Primitive wrenches (contacts × cone edges) of an L1 wrench space srps eval builds a hull of.
constexpr std::size_t kMaxPrimitiveWrenches = 2048;

struct EvalOptions {
  std::string grasp_file;
  int edges = 8;
  grasping::WrenchSpaceKind space = grasping::WrenchSpaceKind::l1;
  int repeat = 0;
  std::string cone = "linear";
  bool bracket = false;
  double tolerance = 1e-6;
  std::optional<std::size_t> index;
};

nlohmann::json equilibriumJson(const grasping::Grasp& grasp) {
  const auto check = grasping::checkStarEquilibrium(grasp);
  if (!check) return nullptr;
  return grasping::starEquilibriumJson(*check);
}

// Median wall time of one ε evaluation (what a planner pays per candidate), microseconds.
double medianMicroseconds(const grasping::Grasp& grasp, const grasping::EvaluationOptions& options,
                          int repeat) {
  std::vector<double> times;
  times.reserve(static_cast<std::size_t>(repeat));
  for (int i = 0; i < repeat; ++i) {
    const auto start = std::chrono::steady_clock::now();
    const grasping::GraspQuality q = grasping::evaluateGrasp(grasp, options);
    const auto stop = std::chrono::steady_clock::now();
    if (q.epsilon < 0.0) return -1.0;  // keeps the call from being optimised away
    times.push_back(std::chrono::duration<double, std::micro>(stop - start).count());
  }
  std::nth_element(times.begin(), times.begin() + static_cast<long>(times.size() / 2), times.end());
  return times[times.size() / 2];
}

}  // namespace

Command addEvalCommand(CLI::App& app) {
  auto options = std::make_shared<EvalOptions>();
  CLI::App* sub = app.add_subcommand(
      "eval",
      "Evaluate a grasp file (§5): force closure, epsilon (the largest origin-centred ball in the "
      "grasp "
      "wrench space), its volume and facets, and the star-centre equilibrium of eq. (4)");
  sub->add_option("GRASP", options->grasp_file,
                  "grasp file (JSON: contacts with p, n, mu; com; lambda), or a grasps file of "
                  "srps plan / srps pipeline")
      ->required();
  sub->add_option("--index", options->index, "which grasp of a grasps file (0: the best)");
  sub->add_option("--edges", options->edges, "primitive forces per friction cone (m)")
      ->capture_default_str()
      ->check(CLI::Range(3, 256));
  const std::map<std::string, grasping::WrenchSpaceKind> spaces{
      {"l1", grasping::WrenchSpaceKind::l1}, {"linf", grasping::WrenchSpaceKind::linf}};
  sub->add_option("--gws", options->space, "grasp wrench space: l1 (eq. 7) or linf (eq. 8)")
      ->transform(CLI::CheckedTransformer(spaces, CLI::ignore_case))
      ->default_str("l1");
  sub->add_option("--cone", options->cone,
                  "friction cones: linear (the m-edge pyramid) or exact (the circular cones to "
                  "--tolerance, certified)")
      ->check(CLI::IsMember({"linear", "exact"}, CLI::ignore_case))
      ->capture_default_str();
  sub->add_option("--tolerance", options->tolerance,
                  "width of the certified interval for --cone exact")
      ->capture_default_str()
      ->check(CLI::Range(1e-12, 1.0));
  sub->add_flag("--bracket", options->bracket,
                "also report the certified interval of the true-cone epsilon at this m (inscribed "
                "and circumscribed pyramids)");
  sub->add_option("--repeat", options->repeat,
                  "time N evaluations of epsilon and report the median as time_us")
      ->check(CLI::Range(1, 10'000'000));

  auto run = [options, spaces]() {
    const grasping::Grasp grasp = grasping::readGraspFile(options->grasp_file, options->index);
    // The L1 hull's cost grows with the contacts' count times the cone edges far faster than
    // linearly: 50 contacts take 0.9 s at 8 edges, 10 s at 32 and 55 s and 1.4 GB at 64.
    const std::size_t primitives = grasp.contacts.size() * static_cast<std::size_t>(options->edges);
    if (options->space == grasping::WrenchSpaceKind::l1 && primitives > kMaxPrimitiveWrenches)
      throw std::runtime_error(options->grasp_file + ": " + std::to_string(grasp.contacts.size()) +
                               " contacts x " + std::to_string(options->edges) +
                               " edges = " + std::to_string(primitives) +
                               " primitive wrenches; srps eval takes at most " +
                               std::to_string(kMaxPrimitiveWrenches) + " (fewer --edges)");
    if (const std::string why = grasping::degeneracyOf(grasping::normalizedGrasp(grasp));
        !why.empty())
      std::cerr << "srps eval: " << options->grasp_file << ": warning: degenerate grasp (" << why
                << "): evaluated as without force closure\n";
    grasping::EvaluationOptions evaluation;
    evaluation.edges = options->edges;
    evaluation.space = options->space;
    evaluation.hull_measures = true;
    const grasping::GraspQuality quality = grasping::evaluateGrasp(grasp, evaluation);

    std::string gws;
    for (const auto& [name, kind] : spaces)
      if (kind == options->space) gws = name;
    nlohmann::json result{{"file", options->grasp_file},
                          {"force_closure", quality.force_closure},
                          {"epsilon", quality.epsilon},
                          {"volume", quality.volume},
                          {"facets", quality.facets},
                          {"weakest_contacts", quality.weakest_contacts},
                          {"lambda", quality.lambda},
                          {"equilibrium", equilibriumJson(grasp)},
                          {"options", {{"edges", options->edges}, {"gws", gws}}}};
    if (options->index) result["index"] = *options->index;
    if (!quality.degenerate.empty()) result["degenerate"] = quality.degenerate;
    result["options"]["cone"] = options->cone;
    if (options->cone == "exact") {
      const grasping::ExactConeResult exact =
          grasping::exactConeEpsilon(grasp, options->space, options->tolerance);
      // The answer for the true cones replaces the pyramid's; the pyramid's stays for reference.
      result["pyramid_epsilon"] = quality.epsilon;
      result["force_closure"] = exact.force_closure;
      result["epsilon"] = exact.epsilon;
      result["exact_cone"] = {{"status", std::string(grasping::statusName(exact.status))},
                              {"lower", exact.lower},
                              {"upper", exact.upper},
                              {"primitives", exact.primitives},
                              {"iterations", exact.iterations},
                              {"tolerance", options->tolerance}};
      if (!exact.reason.empty()) result["exact_cone"]["reason"] = exact.reason;
    }
    if (options->bracket) {
      const grasping::EpsilonBracket bracket =
          grasping::epsilonBracket(grasp, options->edges, options->space);
      result["bracket"] = {{"lower", bracket.lower},
                           {"upper", bracket.upper},
                           {"lower_force_closure", bracket.lower_force_closure},
                           {"upper_force_closure", bracket.upper_force_closure}};
      if (!bracket.reason.empty()) result["bracket"]["reason"] = bracket.reason;
    }
    if (options->repeat > 0) {
      evaluation.hull_measures = false;
      result["time_us"] = medianMicroseconds(grasp, evaluation, options->repeat);
      result["options"]["repeat"] = options->repeat;
    }
    emitJson(result);
    return 0;
  };
  return {sub, run};
}

}  // namespace srps::app
