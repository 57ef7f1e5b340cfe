#pragma once

#include "grasping/evaluation/contact.hpp"
#include "grasping/evaluation/wrench_space.hpp"

#include <cstddef>
#include <string>
#include <vector>

namespace srps::grasping {

// How a grasp's wrench space is built and measured.
struct EvaluationOptions {
  int edges = 8;  // m, primitive forces per friction cone
  WrenchSpaceKind space = WrenchSpaceKind::l1;
  bool hull_measures = true;  // also the volume and the facet count, which need the whole hull
};

// §5's measure of a grasp. When the origin lies strictly inside the grasp wrench space the
// grasp is force closure and ε is the radius of the largest ball about the origin inside it.
struct GraspQuality {
  bool force_closure = false;
  double epsilon = 0.0;
  double volume = 0.0;                // 6-D volume of the wrench space (hull_measures)
  std::size_t facets = 0;             // its facet count (hull_measures)
  std::vector<int> weakest_contacts;  // contacts spanning the facet nearest the origin
  double lambda = 0.0;                // the torque scale used
  std::string degenerate;  // why the grasp could not have force closure, when it is degenerate
};

// The origin counts as strictly inside when it is farther than this from every facet
// hyperplane; wrenches are of unit size, so this is round-off level.
inline constexpr double kStrictlyInside = 1e-12;

// The reference method: one Qhull call on every wrench of the space (3m points for L1 with
// three contacts, (m+1)³ for L∞). Never throws on degenerate grasps.
GraspQuality evaluateGraspOneCall(const Grasp& grasp, const EvaluationOptions& options);

// The same on given primitive wrenches, any number per contact (cone refinement and bounds use
// other force sets than the m inscribed ones). `lambda` is only reported back.
GraspQuality evaluateWrenchesOneCall(const std::vector<std::vector<Wrench>>& primitive,
                                     WrenchSpaceKind space, bool hull_measures);

// Why a grasp is degenerate before any hull is built (no contacts, a zero or non-finite normal,
// negative or non-finite μ, non-finite positions), or empty when it is well-formed. Normals are
// expected to be unit length; `normalizedGrasp` makes them so.
std::string degeneracyOf(const Grasp& grasp);
Grasp normalizedGrasp(const Grasp& grasp);

}  // namespace srps::grasping
