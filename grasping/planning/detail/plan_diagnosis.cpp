#include "grasping/planning/detail/plan_diagnosis.hpp"

#include "modeling/geometry/mesh_measures.hpp"

#include <algorithm>
#include <iomanip>
#include <sstream>
#include <vector>

namespace srps::grasping {
namespace {

// The area of the part of triangle `t` at or above z = `height`: the triangle clipped by that
// plane (Sutherland–Hodgman, one plane) and fanned from its first corner.
double areaAbove(const modeling::Mesh& mesh, std::size_t t, double height) {
  std::vector<Eigen::Vector3d> kept;
  for (int k = 0; k < 3; ++k) {
    const Eigen::Vector3d& a = mesh.corner(t, k);
    const Eigen::Vector3d& b = mesh.corner(t, (k + 1) % 3);
    const bool a_in = a.z() >= height, b_in = b.z() >= height;
    if (a_in) kept.push_back(a);
    if (a_in != b_in) kept.push_back(a + (height - a.z()) / (b.z() - a.z()) * (b - a));
  }
  double area = 0.0;
  for (std::size_t k = 2; k < kept.size(); ++k)
    area += 0.5 * (kept[k - 1] - kept[0]).cross(kept[k] - kept[0]).norm();
  return area;
}

std::string millimetres(double metres) {
  std::ostringstream text;
  text << std::setprecision(3) << 1000.0 * metres << " mm";
  return text.str();
}

}  // namespace

double touchableAreaFraction(const modeling::Mesh& mesh, const StarSearchOptions& star_options) {
  double total = 0.0, touchable = 0.0;
  for (std::size_t t = 0; t < mesh.triangles.size(); ++t) {
    const double area = 0.5 * mesh.areaNormal(t).norm();
    total += area;
    if (!star_options.seat.touchable(static_cast<int>(t))) continue;
    touchable += star_options.support_z
                     ? areaAbove(mesh, t, *star_options.support_z + star_options.support_exclusion)
                     : area;
  }
  return total > 0.0 ? touchable / total : 0.0;
}

double depthBelowSupport(const modeling::Mesh& mesh, const std::optional<double>& support_z) {
  if (!support_z || mesh.vertices.empty()) return 0.0;
  double lowest = mesh.vertices.front().z();
  for (const Eigen::Vector3d& v : mesh.vertices) lowest = std::min(lowest, v.z());
  return std::max(0.0, *support_z - lowest);
}

std::string emptyPlanReason(const GraspPlanningProblem& problem,
                            const GraspPlanningOptions& options, const GraspPlan& plan) {
  if (!plan.grasps.empty()) return {};
  const StarSearchOptions star_options = starSearchOptions(problem, options);
  const double fraction = touchableAreaFraction(problem.object.mesh(), star_options);
  const GraspPlanStatistics& s = plan.statistics;
  const bool marked =
      std::any_of(options.untouchable_triangles.begin(), options.untouchable_triangles.end(),
                  [](bool untouchable) { return untouchable; });
  std::ostringstream limits;
  if (options.support_z) {
    limits << "contacts keep " << millimetres(options.support_exclusion)
           << " above the support z = " << *options.support_z;
    if (marked) limits << " and off the faces marked untouchable";
  } else if (marked) {
    limits << "contacts keep off the faces marked untouchable";
  }
  std::ostringstream why;
  if (!(fraction > 0.0)) {
    why << "no part of the surface may be touched: "
        << (limits.str().empty() ? "the mesh has no area" : limits.str());
    return why.str();
  }
  if (s.force_closure == 0) {
    why << "no candidate was force closure with mu = " << options.mu << ": of " << s.star_starts
        << " grasp stars started (" << s.pinch_starts << " of them two-on-one), "
        << s.star_candidates << " brought every arm into its friction cone";
    if (s.triplets > 0) why << ", and " << s.triplets << " concave-corner triplets were tried";
  } else {
    why << s.force_closure
        << " force-closure candidates were found, but the hand fits none of them: its palm, "
        << "phalanges and free fingertips stay " << millimetres(options.palm.min_clearance)
        << " clear of the object, the support and the obstacles, and each fingertip must be "
           "reached by its finger";
  }
  if (!limits.str().empty()) {
    why << "; " << limits.str() << ", which leaves " << std::fixed << std::setprecision(1)
        << 100.0 * fraction << " % of the surface";
  }
  // A mesh in millimetres read as metres is a thousandth of its size: far smaller than the hand.
  const modeling::AlignedBox box = modeling::boundingBox(problem.object.mesh());
  const double size = (box.max - box.min).norm();
  if (size < star_options.min_tip_separation) {
    why << "; the object is only " << millimetres(size)
        << " across (its bounding box's diagonal), less than the "
        << millimetres(star_options.min_tip_separation)
        << " the fingertips keep apart: is the mesh in metres?";
  }
  return why.str();
}

}  // namespace srps::grasping
