// Loads a mesh and evaluates a grasp through the installed srps package, and checks both against
// values known without srps: exit 0 when they agree, 1 (with the reason) when not.
#include <srps/grasping/evaluation/grasp_evaluator.hpp>
#include <srps/modeling/geometry/mesh_io.hpp>
#include <srps/modeling/geometry/mesh_measures.hpp>

#include <cmath>
#include <cstdio>
#include <exception>
#include <numbers>

namespace {

int failures = 0;

void expectNear(const char* what, double value, double expected, double tolerance) {
  const bool ok = std::abs(value - expected) <= tolerance;
  std::printf("%s: %.9g (expected %.9g) %s\n", what, value, expected, ok ? "ok" : "WRONG");
  if (!ok) ++failures;
}

}  // namespace

int main(int argc, char** argv) {
  if (argc != 2) {
    std::fprintf(stderr, "usage: srps_consumer CUBE.off (the cube [-1, 1]³)\n");
    return 2;
  }
  try {
    // The cube [-1, 1]³: area 6 · 2² and volume 2³.
    const srps::modeling::Mesh cube = srps::modeling::loadMesh(argv[1]);
    expectNear("cube area", srps::modeling::surfaceArea(cube), 24.0, 1e-12);
    expectNear("cube volume", srps::modeling::signedVolume(cube), 8.0, 1e-12);

    // Three contacts 120° apart on a unit circle pushing to its centre, μ = 0.5, eight edges per
    // cone: force closure with L1 ε = 0.246795 (srps's regression value of this grasp, shared
    // by its three exact evaluators).
    srps::grasping::Grasp equator;
    for (int i = 0; i < 3; ++i) {
      const double a = 2.0 * std::numbers::pi * i / 3.0;
      const Eigen::Vector3d p(std::cos(a), std::sin(a), 0.0);
      equator.contacts.push_back({p, -p, 0.5});
    }
    equator.lambda = 1.0;
    const srps::grasping::GraspQuality quality = srps::grasping::evaluateGrasp(equator, {});
    expectNear("equator force closure", quality.force_closure ? 1.0 : 0.0, 1.0, 0.0);
    expectNear("equator epsilon", quality.epsilon, 0.246795, 5e-7);

    // Two point contacts can never resist a torque about the line through them.
    srps::grasping::Grasp pinch;
    pinch.contacts = {{{1, 0, 0}, {-1, 0, 0}, 0.8}, {{-1, 0, 0}, {1, 0, 0}, 0.8}};
    expectNear("pinch force closure",
               srps::grasping::evaluateGrasp(pinch, {}).force_closure ? 1.0 : 0.0, 0.0, 0.0);
  } catch (const std::exception& error) {
    std::fprintf(stderr, "srps_consumer: %s\n", error.what());
    return 1;
  }
  return failures == 0 ? 0 : 1;
}
