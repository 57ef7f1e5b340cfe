#include "grasping/evaluation/detail/convex_hull.hpp"

#include <cstdio>
#include <cstring>
#include <memory>

extern "C" {
#include <libqhull_r/qhull_ra.h>
}

namespace srps::grasping {

namespace {

// Qhull writes its diagnostics to a FILE. Each call gets its own in-memory stream, so the
// message can be returned and nothing reaches the user's stdout or stderr.
struct MemoryStream {
  char* buffer = nullptr;
  std::size_t size = 0;
  FILE* file = nullptr;
  MemoryStream() : file(open_memstream(&buffer, &size)) {}
  ~MemoryStream() {
    if (file) std::fclose(file);
    std::free(buffer);
  }
  std::string text() {
    if (!file) return {};
    std::fflush(file);
    return std::string(buffer, size);
  }
};

std::string firstLine(const std::string& text) {
  const auto end = text.find('\n', text.find_first_not_of("\n "));
  return text.substr(0, end == std::string::npos ? text.size() : end);
}

}  // namespace

ConvexHull6 convexHull6(const std::vector<Wrench>& points, bool compute_volume) {
  ConvexHull6 hull;
  if (points.size() < 7) {
    hull.status = ConvexHull6::Status::too_few_points;
    hull.message = "a hull in R^6 needs at least 7 points, got " + std::to_string(points.size());
    return hull;
  }
  std::vector<coordT> coordinates(points.size() * 6);
  for (std::size_t i = 0; i < points.size(); ++i)
    for (int k = 0; k < 6; ++k) coordinates[i * 6 + static_cast<std::size_t>(k)] = points[i][k];

  // Options: the defaults for 6-D input merge facets that are coplanar within round-off
  // ('Qx' exact pre-merge, 'C-0'), so every facet is a true facet of the hull and its hyperplane
  // is accurate — what ε, the distance to the nearest facet, needs. No 'QJ': joggling would
  // perturb the input and ε with it. 'Pp' keeps precision warnings out of the error stream;
  // 'FA' (only when asked for) computes the volume.
  char options[32];
  std::strcpy(options, compute_volume ? "qhull Pp FA" : "qhull Pp");
  MemoryStream errors;
  qhT qh_storage;
  qhT* qh = &qh_storage;
  qh_zero(qh, errors.file);
  const int code = qh_new_qhull(qh, 6, static_cast<int>(points.size()), coordinates.data(), False,
                                options, nullptr, errors.file);
  if (code == qh_ERRnone) {
    hull.status = ConvexHull6::Status::ok;
    facetT* facet;
    FORALLfacets {
      HullFacet f;
      for (int k = 0; k < 6; ++k) f.normal[k] = facet->normal[k];
      f.offset = facet->offset;
      vertexT *vertex, **vertexp;
      FOREACHvertex_(facet->vertices) f.vertices.push_back(qh_pointid(qh, vertex->point));
      hull.facets.push_back(std::move(f));
    }
    if (compute_volume) hull.volume = qh->totvol;
  } else {
    hull.status = code == qh_ERRsingular ? ConvexHull6::Status::flat
                  : code == qh_ERRprec || code == qh_ERRtopology || code == qh_ERRwide
                      ? ConvexHull6::Status::precision_error
                      : ConvexHull6::Status::failed;
    hull.message = firstLine(errors.text());
  }
  qh_freeqhull(qh, !qh_ALL);
  int curlong = 0, totlong = 0;
  qh_memfreeshort(qh, &curlong, &totlong);
  return hull;
}

}  // namespace srps::grasping
