#include "modeling/geometry/convex_hull.hpp"

#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <string>

extern "C" {
#include <libqhull_r/qhull_ra.h>
}

namespace srps::modeling {

bool ConvexHull::contains(const Eigen::Vector3d& p, double tolerance) const {
  for (std::size_t f = 0; f < normals.size(); ++f)
    if (normals[f].dot(p) + offsets[f] > tolerance) return false;
  return true;
}

ConvexHull convexHull(const std::vector<Eigen::Vector3d>& points) {
  if (points.size() < 4)
    throw ConvexHullError("a solid convex hull needs at least 4 points, got " +
                          std::to_string(points.size()));
  std::vector<coordT> coordinates;
  coordinates.reserve(3 * points.size());
  for (const Eigen::Vector3d& p : points)
    coordinates.insert(coordinates.end(), {p.x(), p.y(), p.z()});

  // Qhull reports into a FILE: an in-memory one keeps its text for the error message and off the
  // user's terminal.
  char* text = nullptr;
  std::size_t text_size = 0;
  FILE* errors = open_memstream(&text, &text_size);
  qhT storage;
  qhT* qh = &storage;
  qh_zero(qh, errors);
  // 'FA': the volume. The default options merge coplanar facets (no joggling: it would move the
  // input).
  char options[] = "qhull Pp FA";
  const int code = qh_new_qhull(qh, 3, static_cast<int>(points.size()), coordinates.data(), False,
                                options, nullptr, errors);
  ConvexHull hull;
  if (code == qh_ERRnone) {
    facetT* facet;
    FORALLfacets {
      hull.normals.emplace_back(facet->normal[0], facet->normal[1], facet->normal[2]);
      hull.offsets.push_back(facet->offset);
    }
    hull.volume = qh->totvol;
  }
  qh_freeqhull(qh, !qh_ALL);
  int still_long = 0, total_long = 0;
  qh_memfreeshort(qh, &still_long, &total_long);
  std::string message;
  if (errors) {
    std::fclose(errors);
    message.assign(text ? text : "", text_size);
  }
  std::free(text);
  if (code != qh_ERRnone) {
    const auto start = message.find_first_not_of("\n ");
    message = start == std::string::npos ? std::string("Qhull failed")
                                         : message.substr(start, message.find('\n', start) - start);
    throw ConvexHullError("no solid convex hull: " + message);
  }
  return hull;
}

}  // namespace srps::modeling
