#include "modeling/geometry/ray_caster.hpp"

#include "modeling/geometry/detail/embree_errors.hpp"
#include "modeling/geometry/detail/morton_order.hpp"
#include "modeling/geometry/detail/triangle_closest_point.hpp"

#include <embree3/rtcore.h>

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <cstdio>
#include <limits>
#include <new>
#include <stdexcept>
#include <string>
#include <type_traits>
#include <utility>

// Precision. Embree stores the geometry and traverses in single precision, so which triangle a
// ray meets and where is only known to roughly float epsilon (~1.2e-7) times the magnitude of
// the coordinates involved (mesh and ray origin). Everything this class returns is therefore
// recomputed in double from the caster's own double copy of the vertices: Embree only proposes
// candidate triangles, and the distance, barycentric weights and point of a hit (and all of a
// closest point) come from double arithmetic. Decisions Embree makes in float (is the triangle hit
// at all, is it inside the search radius) get a float-sized safety margin ("slack") so that no
// candidate the double test would accept is culled. What remains float-limited:
//  - which of two triangles sharing an edge is reported when the ray passes within float noise of
//    that edge; such hits are snapped onto the reported triangle so the point is on the surface,
//    and a snapped hit within float noise of the origin counts as the surface the ray starts on;
//  - ROBUST makes Embree's test watertight across shared edges, but a ray passing within float
//    noise of a vertex can still, rarely, slip between all the triangles of its fan (seen for
//    ~0.2% of rays aimed exactly at a vertex from a point on the surface of a unit-scale mesh).
// So geometric detail below ~1e-7 of the coordinate magnitude is not resolved.

namespace srps::modeling {
namespace {

using Eigen::Vector3d;

// Hits closer than this fraction of the scene's bounding-box diagonal count as "at the origin":
// a ray cast from a point on the surface must not see the triangle it starts on.
constexpr double kNearFraction = 1e-9;
// Safety margin for float decisions, relative to the coordinate magnitude: a few ulps of the
// rounding of vertices, origin and Embree's own arithmetic.
constexpr double kFloatSlack = 16.0 * std::numeric_limits<float>::epsilon();
// Below this |cos| between ray and face normal the double plane intersection is ill-conditioned
// and Embree's own barycentrics are the better estimate.
constexpr double kGrazingCosine = 1e-12;
// Barycentric weights this far below zero mean the double ray misses the triangle Embree reported:
// a float false positive that really belongs to a neighbour (double rounding stays far below it).
constexpr double kOutsideWeight = 1e-9;

constexpr float kFloatInfinity = std::numeric_limits<float>::infinity();
// Coordinates Embree can trace from (see kMaxMeshCoordinate).
constexpr double kFloatRange = kMaxMeshCoordinate;

// Narrowing a double beyond float range is undefined behaviour; saturate instead.
float toFloat(double value) {
  constexpr double kMax = std::numeric_limits<float>::max();
  if (value > kMax) return kFloatInfinity;
  if (value < -kMax) return -kFloatInfinity;
  return static_cast<float>(value);
}

// A float not smaller than `value`, so a float search bound never cuts below a double one.
float toFloatUp(double value) {
  float result = toFloat(value);
  if (static_cast<double>(result) < value) result = std::nextafter(result, kFloatInfinity);
  return result;
}

}  // namespace

// ---- Implementation ----------------------------------------------------------------------------

struct RayCaster::Impl {
  // Embree objects are reference counted through C calls; these make a throwing constructor safe.
  struct ReleaseDevice {
    void operator()(RTCDevice device) const { rtcReleaseDevice(device); }
  };
  struct ReleaseScene {
    void operator()(RTCScene scene) const { rtcReleaseScene(scene); }
  };
  struct ReleaseGeometry {
    void operator()(RTCGeometry geometry) const { rtcReleaseGeometry(geometry); }
  };
  using DeviceHandle = std::unique_ptr<RTCDeviceTy, ReleaseDevice>;
  using SceneHandle = std::unique_ptr<RTCSceneTy, ReleaseScene>;
  using GeometryHandle = std::unique_ptr<RTCGeometryTy, ReleaseGeometry>;

  // A candidate redone in double. `snapped` says the double ray missed the triangle and the hit was
  // moved onto its boundary: it then only stands for a crossing somewhere within float noise.
  struct Refined {
    RayHit hit;
    bool snapped;
  };

  // An Embree candidate: the triangle and Embree's float barycentrics of vertices 1 and 2.
  struct Candidate {
    unsigned triangle;
    float u;
    float v;
  };

  // What a filter callback needs. Embree hands the callback the RTCIntersectContext pointer we
  // passed in, so the context is the first member of a standard-layout struct and can be cast back.
  struct RayQuery {
    RTCIntersectContext context;
    const Impl* impl;
    const Vector3d* origin;
    const Vector3d* direction;  // unit length
    double maxDistance;
    double slack;
    std::vector<Candidate>* collected;  // null when only the nearest hit is wanted
    bool outOfMemory;
  };
  static_assert(std::is_standard_layout_v<RayQuery>);
  static_assert(offsetof(RayQuery, context) == 0);

  struct PointQuery {
    const Impl* impl;
    Vector3d query;
    double slack;
    double bestDistance;
    int bestTriangle;
    Vector3d bestWeights;
  };

  // A query ray in double (unit direction) next to its float twin for Embree.
  struct PreparedRay {
    Vector3d origin;
    Vector3d direction;
    double maxDistance;
    double slack;
    RTCRayHit rayHit;
  };

  explicit Impl(const Mesh& mesh);
  Impl(const Impl&) = delete;
  Impl& operator=(const Impl&) = delete;

  bool prepare(const Vector3d& origin, const Vector3d& direction, double maxDistance,
               PreparedRay& ray) const;
  Refined refine(unsigned triangle, const Vector3d& origin, const Vector3d& direction, float u,
                 float v) const;
  // Within (nearDistance_, maxDistance]. A snapped hit within float noise of the origin is the
  // surface the ray starts on seen through a neighbouring triangle, so it needs the wider margin.
  bool acceptable(const Refined& refined, double maxDistance, double slack) const {
    const double distance = refined.hit.distance;
    return distance <= maxDistance &&
           distance > (refined.snapped ? std::max(nearDistance_, slack) : nearDistance_);
  }
  double boundaryDistance(const RayHit& hit) const;
  double slackFor(const Vector3d& point) const {
    return kFloatSlack * (magnitude_ + point.cwiseAbs().maxCoeff());
  }

  std::optional<RayHit> firstHit(const Vector3d& origin, const Vector3d& direction,
                                 double maxDistance) const;
  std::vector<RayHit> allHits(const Vector3d& origin, const Vector3d& direction,
                              double maxDistance) const;
  std::optional<ClosestPoint> closestPoint(const Vector3d& query, double maxDistance,
                                           int nearTriangle) const;

  static void filterNearest(const RTCFilterFunctionNArguments* args);
  static void filterCollect(const RTCFilterFunctionNArguments* args);
  static bool visitTriangle(RTCPointQueryFunctionArguments* args);

  struct RadiusQuery {
    const Impl* impl;
    Vector3d query;
    double radius;
    std::vector<ClosestPoint>* found;
  };
  static bool collectTriangle(RTCPointQueryFunctionArguments* args);
  std::vector<ClosestPoint> pointsWithin(const Vector3d& query, double radius) const;

  // The double-precision corners of every triangle, side by side: the closest-point callback runs
  // hundreds of times per query and one contiguous record beats an index plus three vertex loads.
  struct Corners {
    Vector3d a;
    Vector3d b;
    Vector3d c;
  };
  std::vector<Corners> corners_;
  // A disk in the plane of each face holding the face (its centroid, unit normal and the farthest
  // corner's distance): the closest-point search's lower bound on the distance to the face.
  // Seen from a fingertip centre one radius above a finely tessellated surface, a hundred faces'
  // boxes come within the best distance, which is always about r; the disk bound, h² + (|v| −
  // radius)² with h the height over the plane and v the offset along it, leaves the few under
  // the centre.
  struct Disk {
    Vector3d centre;
    Vector3d normal;  // zero for a degenerate face: the bound is then the ball's
    double radius;
  };
  std::vector<Disk> disks_;
  double diskMargin_ = 0.0;  // rounding allowance of the bound
  // The caster numbers the faces along a Morton curve through their centroids, so that faces near
  // each other in space are near each other in corners_: a closest-point query reads a hundred or
  // so faces around the query, which then share cache lines (in mesh order they are scattered
  // over megabytes). Everything leaving the caster speaks mesh numbers.
  std::vector<unsigned> meshTriangle_;    // caster number -> mesh number
  std::vector<unsigned> casterTriangle_;  // mesh number -> caster number
  int meshNumber(int triangle) const {
    return static_cast<int>(meshTriangle_[static_cast<std::size_t>(triangle)]);
  }
  // Float copies handed to Embree as shared buffers; they must outlive the scene.
  std::vector<float> vertexBuffer_;
  std::vector<unsigned> indexBuffer_;
  DeviceHandle device_;  // declared before scene_, so released after it
  SceneHandle scene_;    // null for an empty mesh: every query then misses
  double nearDistance_ = 0.0;
  double magnitude_ = 0.0;
};

RayCaster::Impl::Impl(const Mesh& mesh) {
  if (mesh.triangles.empty()) return;
  if (mesh.triangles.size() > std::numeric_limits<unsigned>::max() / 3 ||
      mesh.vertices.size() > std::numeric_limits<unsigned>::max()) {
    throw std::invalid_argument("RayCaster: mesh too large for 32-bit Embree indices");
  }

  if (const std::string problem = meshDataProblem(mesh); !problem.empty())
    throw std::invalid_argument("RayCaster: " + problem);
  Vector3d lower = Vector3d::Constant(std::numeric_limits<double>::infinity());
  Vector3d upper = -lower;
  for (std::size_t t = 0; t < mesh.triangles.size(); ++t)
    for (int k = 0; k < 3; ++k) {
      lower = lower.cwiseMin(mesh.corner(t, k));
      upper = upper.cwiseMax(mesh.corner(t, k));
    }
  meshTriangle_ = detail::mortonOrder(mesh, lower, upper);
  casterTriangle_.resize(mesh.triangles.size());
  indexBuffer_.reserve(mesh.triangles.size() * 3);
  corners_.reserve(mesh.triangles.size());
  for (std::size_t i = 0; i < meshTriangle_.size(); ++i) {
    const std::size_t t = meshTriangle_[i];
    casterTriangle_[t] = static_cast<unsigned>(i);
    for (int k = 0; k < 3; ++k) indexBuffer_.push_back(static_cast<unsigned>(mesh.triangles[t][k]));
    corners_.push_back({mesh.corner(t, 0), mesh.corner(t, 1), mesh.corner(t, 2)});
    const Corners& f = corners_.back();
    const Vector3d centre = (f.a + f.b + f.c) / 3.0;
    const Vector3d area = (f.b - f.a).cross(f.c - f.a);
    const double longestSquared =
        std::max({(f.b - f.a).squaredNorm(), (f.c - f.a).squaredNorm(), (f.c - f.b).squaredNorm()});
    const Vector3d normal = area.norm() > detail::kDegenerateTriangleRatio * longestSquared
                                ? Vector3d(area.normalized())
                                : Vector3d::Zero();
    const double radius =
        std::sqrt(std::max({(f.a - centre).squaredNorm(), (f.b - centre).squaredNorm(),
                            (f.c - centre).squaredNorm()}));
    disks_.push_back({centre, normal, radius});
  }
  const double extent = (upper - lower).norm();
  nearDistance_ = kNearFraction * extent;
  magnitude_ = std::max({extent, lower.cwiseAbs().maxCoeff(), upper.cwiseAbs().maxCoeff()});
  // Far above the double rounding of the disks (~1e-16 of the magnitude), far below any
  // geometric detail.
  diskMargin_ = 1e-12 * magnitude_;

  // One spare float: Embree reads each vertex with a 16-byte load, so the last one needs padding.
  vertexBuffer_.assign(mesh.vertices.size() * 3 + 1, 0.0f);
  for (std::size_t i = 0; i < mesh.vertices.size(); ++i) {
    for (int k = 0; k < 3; ++k) {
      vertexBuffer_[3 * i + static_cast<std::size_t>(k)] = toFloat(mesh.vertices[i][k]);
    }
  }

  device_.reset(rtcNewDevice(nullptr));
  if (!device_) detail::throwEmbreeError("create a device", rtcGetDeviceError(nullptr), nullptr);
  RTCDevice device = device_.get();
  rtcSetDeviceErrorFunction(device, &detail::recordEmbreeError, nullptr);
  detail::checkEmbree(device, "install the error handler");
  if (rtcGetDeviceProperty(device, RTC_DEVICE_PROPERTY_FILTER_FUNCTION_SUPPORTED) == 0) {
    throw std::runtime_error(
        "RayCaster: this Embree build lacks filter functions, which allHits needs");
  }

  scene_.reset(rtcNewScene(device));
  detail::checkEmbree(device, "create a scene");
  RTCScene scene = scene_.get();
  // ROBUST keeps the triangle test watertight: a ray through a shared edge hits at least one of
  // the two triangles, which allHits relies on to never lose a crossing. The context filter flag
  // lets a per-call filter run without paying for a geometry filter on every plain firstHit.
  rtcSetSceneFlags(scene, RTC_SCENE_FLAG_ROBUST | RTC_SCENE_FLAG_CONTEXT_FILTER_FUNCTION);
  rtcSetSceneBuildQuality(scene, RTC_BUILD_QUALITY_HIGH);
  detail::checkEmbree(device, "configure the scene");

  const GeometryHandle geometryHandle(rtcNewGeometry(device, RTC_GEOMETRY_TYPE_TRIANGLE));
  detail::checkEmbree(device, "create the triangle geometry");
  RTCGeometry geometry = geometryHandle.get();
  rtcSetGeometryBuildQuality(geometry, RTC_BUILD_QUALITY_HIGH);
  rtcSetSharedGeometryBuffer(geometry, RTC_BUFFER_TYPE_VERTEX, 0, RTC_FORMAT_FLOAT3,
                             vertexBuffer_.data(), 0, 3 * sizeof(float), mesh.vertices.size());
  rtcSetSharedGeometryBuffer(geometry, RTC_BUFFER_TYPE_INDEX, 0, RTC_FORMAT_UINT3,
                             indexBuffer_.data(), 0, 3 * sizeof(unsigned), mesh.triangles.size());
  rtcCommitGeometry(geometry);
  // Geometry id 0 and primitive ids equal to caster triangle numbers: nothing else is attached.
  rtcAttachGeometry(scene, geometry);
  detail::checkEmbree(device, "set up the triangle geometry");
  rtcCommitScene(scene);
  detail::checkEmbree(device, "build the BVH");
}

bool RayCaster::Impl::prepare(const Vector3d& origin, const Vector3d& direction, double maxDistance,
                              PreparedRay& ray) const {
  // An origin Embree cannot represent in float cannot be traced.
  if (!scene_ || !(maxDistance > 0.0) || !origin.allFinite() ||
      origin.cwiseAbs().maxCoeff() > kFloatRange) {
    return false;
  }
  const double length = direction.norm();
  if (!(length > 0.0) || !std::isfinite(length)) return false;
  ray.origin = origin;
  ray.direction = direction / length;
  ray.maxDistance = maxDistance;
  ray.slack = slackFor(origin);

  // Embree gets tnear = 0 but from an origin moved back by the float slack, and a far bound
  // widened by it: a surface within float noise of the true origin (in particular the triangle the
  // ray starts on) then always reaches the double-precision test, which alone applies the real
  // bounds (nearDistance_, maxDistance]. A float tnear of 1e-9 * extent would be meaningless: it is
  // far below the float error of the hit distance itself.
  const double slack = ray.slack;
  const Vector3d start = origin - slack * ray.direction;
  RTCRay& r = ray.rayHit.ray;
  r.org_x = toFloat(start.x());
  r.org_y = toFloat(start.y());
  r.org_z = toFloat(start.z());
  r.dir_x = static_cast<float>(ray.direction.x());
  r.dir_y = static_cast<float>(ray.direction.y());
  r.dir_z = static_cast<float>(ray.direction.z());
  r.tnear = 0.0f;
  r.tfar = std::isinf(maxDistance) ? kFloatInfinity
                                   : toFloatUp((maxDistance + 2.0 * slack) * (1.0 + kFloatSlack));
  r.time = 0.0f;
  r.mask = ~0u;
  r.id = 0;
  r.flags = 0;
  ray.rayHit.hit.geomID = RTC_INVALID_GEOMETRY_ID;
  ray.rayHit.hit.primID = RTC_INVALID_GEOMETRY_ID;
  ray.rayHit.hit.instID[0] = RTC_INVALID_GEOMETRY_ID;
  return true;
}

RayCaster::Impl::Refined RayCaster::Impl::refine(unsigned triangle, const Vector3d& origin,
                                                 const Vector3d& direction, float u,
                                                 float v) const {
  const auto& [a, b, c] = corners_[triangle];

  // Embree's u, v weight vertices 1 and 2; vertex 0 gets the rest.
  Vector3d weights(1.0 - double(u) - double(v), double(u), double(v));
  // Redo the ray/plane intersection in double (Moeller-Trumbore) unless the ray grazes the plane.
  const Vector3d ab = b - a;
  const Vector3d ac = c - a;
  const Vector3d p = direction.cross(ac);
  const double det = ab.dot(p);
  if (std::abs(det) > kGrazingCosine * ab.cross(ac).norm()) {
    const Vector3d s = origin - a;
    const Vector3d q = s.cross(ab);
    const double wb = s.dot(p) / det;
    const double wc = direction.dot(q) / det;
    weights = Vector3d(1.0 - wb - wc, wb, wc);
  }
  // Float noise can put the double hit just outside this triangle (really on its neighbour); snap
  // it onto the triangle so the reported point is on the surface and the weights are convex.
  const bool snapped = !(weights.minCoeff() >= -kOutsideWeight);
  if (weights.minCoeff() < 0.0 || !weights.allFinite()) {
    weights = weights.cwiseMax(0.0);
    const double sum = weights.sum();
    weights =
        (sum > 0.0 && std::isfinite(sum)) ? Vector3d(weights / sum) : Vector3d::Constant(1.0 / 3.0);
  }

  RayHit hit;
  hit.triangle = static_cast<int>(triangle);
  hit.barycentric = weights;
  hit.point = weights[0] * a + weights[1] * b + weights[2] * c;
  hit.distance = (hit.point - origin).dot(direction);
  return {hit, snapped};
}

double RayCaster::Impl::boundaryDistance(const RayHit& hit) const {
  const auto& [a, b, c] = corners_[static_cast<std::size_t>(hit.triangle)];
  const double doubledArea = (b - a).cross(c - a).norm();
  // Weight k times the height over the edge opposite corner k is the distance to that edge.
  const double opposite[3] = {(c - b).norm(), (c - a).norm(), (b - a).norm()};
  double nearest = std::numeric_limits<double>::infinity();
  for (int k = 0; k < 3; ++k) {
    const double height = opposite[k] > 0.0 ? doubledArea / opposite[k] : 0.0;
    nearest = std::min(nearest, hit.barycentric[k] * height);
  }
  return nearest;
}

void RayCaster::Impl::filterNearest(const RTCFilterFunctionNArguments* args) {
  const auto* query = reinterpret_cast<const RayQuery*>(args->context);
  for (unsigned i = 0; i < args->N; ++i) {
    if (args->valid[i] == 0) continue;
    const Refined refined = query->impl->refine(
        RTCHitN_primID(args->hit, args->N, i), *query->origin, *query->direction,
        RTCHitN_u(args->hit, args->N, i), RTCHitN_v(args->hit, args->N, i));
    if (!query->impl->acceptable(refined, query->maxDistance, query->slack)) args->valid[i] = 0;
  }
}

void RayCaster::Impl::filterCollect(const RTCFilterFunctionNArguments* args) {
  auto* query = reinterpret_cast<RayQuery*>(args->context);
  for (unsigned i = 0; i < args->N; ++i) {
    if (args->valid[i] == 0) continue;
    try {
      query->collected->push_back({RTCHitN_primID(args->hit, args->N, i),
                                   RTCHitN_u(args->hit, args->N, i),
                                   RTCHitN_v(args->hit, args->N, i)});
    } catch (const std::bad_alloc&) {
      query->outOfMemory = true;  // never let an exception cross Embree's C frames
    }
    // Rejecting every hit keeps tfar where it is, so traversal visits every crossing once per
    // BVH reference of its triangle.
    args->valid[i] = 0;
  }
}

std::optional<RayHit> RayCaster::Impl::firstHit(const Vector3d& origin, const Vector3d& direction,
                                                double maxDistance) const {
  PreparedRay ray{};
  if (!prepare(origin, direction, maxDistance, ray)) return std::nullopt;
  const RTCRayHit initial = ray.rayHit;

  // Fast path: a plain traversal with no callbacks. Its nearest candidate is the answer unless it
  // lies at or behind the origin (a ray leaving the surface), in which case the filtered pass
  // below skips such candidates while Embree keeps searching.
  RTCIntersectContext context;
  rtcInitIntersectContext(&context);
  rtcIntersect1(scene_.get(), &context, &ray.rayHit);
  detail::checkEmbreeQuery("intersect a ray");
  if (ray.rayHit.hit.geomID == RTC_INVALID_GEOMETRY_ID) return std::nullopt;
  Refined nearest =
      refine(ray.rayHit.hit.primID, ray.origin, ray.direction, ray.rayHit.hit.u, ray.rayHit.hit.v);
  if (nearest.hit.distance > maxDistance) return std::nullopt;
  if (acceptable(nearest, maxDistance, ray.slack)) {
    nearest.hit.triangle = meshNumber(nearest.hit.triangle);
    return nearest.hit;
  }

  RayQuery query{};
  rtcInitIntersectContext(&query.context);
  query.context.filter = &Impl::filterNearest;
  query.impl = this;
  query.origin = &ray.origin;
  query.direction = &ray.direction;
  query.maxDistance = maxDistance;
  query.slack = ray.slack;
  ray.rayHit = initial;
  rtcIntersect1(scene_.get(), &query.context, &ray.rayHit);
  detail::checkEmbreeQuery("intersect a ray");
  if (ray.rayHit.hit.geomID == RTC_INVALID_GEOMETRY_ID) return std::nullopt;
  nearest =
      refine(ray.rayHit.hit.primID, ray.origin, ray.direction, ray.rayHit.hit.u, ray.rayHit.hit.v);
  if (!acceptable(nearest, maxDistance, ray.slack)) return std::nullopt;
  nearest.hit.triangle = meshNumber(nearest.hit.triangle);
  return nearest.hit;
}

std::vector<RayHit> RayCaster::Impl::allHits(const Vector3d& origin, const Vector3d& direction,
                                             double maxDistance) const {
  std::vector<RayHit> hits;
  PreparedRay ray{};
  if (!prepare(origin, direction, maxDistance, ray)) return hits;

  std::vector<Candidate> candidates;
  candidates.reserve(16);
  RayQuery query{};
  rtcInitIntersectContext(&query.context);
  query.context.filter = &Impl::filterCollect;
  query.impl = this;
  query.origin = &ray.origin;
  query.direction = &ray.direction;
  query.maxDistance = maxDistance;
  query.slack = ray.slack;
  query.collected = &candidates;
  rtcIntersect1(scene_.get(), &query.context, &ray.rayHit);
  detail::checkEmbreeQuery("intersect a ray");
  if (query.outOfMemory) throw std::bad_alloc();

  // The high-quality builder uses spatial splits, so a triangle referenced from several BVH
  // leaves reaches the filter once per reference.
  std::sort(candidates.begin(), candidates.end(),
            [](const Candidate& l, const Candidate& r) { return l.triangle < r.triangle; });
  candidates.erase(
      std::unique(candidates.begin(), candidates.end(),
                  [](const Candidate& l, const Candidate& r) { return l.triangle == r.triangle; }),
      candidates.end());

  hits.reserve(candidates.size());
  for (const Candidate& candidate : candidates) {
    const Refined refined =
        refine(candidate.triangle, ray.origin, ray.direction, candidate.u, candidate.v);
    if (acceptable(refined, maxDistance, ray.slack)) hits.push_back(refined.hit);
  }
  std::sort(hits.begin(), hits.end(), [this](const RayHit& l, const RayHit& r) {
    return l.distance < r.distance ||
           (l.distance == r.distance && meshNumber(l.triangle) < meshNumber(r.triangle));
  });

  // A ray through an edge or a corner meets every triangle around it at the same point, yet
  // crosses the surface once. Such hits are at the same distance (to within the float noise that
  // decides which neighbour Embree reports) and each is on its own triangle's boundary; hits at
  // the same distance inside two triangles are two sheets of surface and both stay.
  const double tolerance = ray.slack;
  std::vector<RayHit> merged;
  merged.reserve(hits.size());
  double groupStart = 0.0;
  bool groupOnBoundary = false;
  for (const RayHit& hit : hits) {
    const bool onBoundary = boundaryDistance(hit) <= tolerance;
    if (!merged.empty() && hit.distance - groupStart <= tolerance && onBoundary &&
        groupOnBoundary) {
      continue;
    }
    merged.push_back(hit);
    groupStart = hit.distance;
    groupOnBoundary = onBoundary;
  }
  for (RayHit& hit : merged) hit.triangle = meshNumber(hit.triangle);
  return merged;
}

bool RayCaster::Impl::visitTriangle(RTCPointQueryFunctionArguments* args) {
  auto* state = static_cast<PointQuery*>(args->userPtr);
  const Impl& impl = *state->impl;
  const Vector3d& x = state->query;
  // Most faces Embree offers lie farther than the best so far; their disks rule them out before
  // the corners are read and the region walk is done.
  const Disk& disk = impl.disks_[args->primID];
  const Vector3d offset = x - disk.centre;
  const double height = disk.normal.dot(offset);
  const double along =
      std::max(0.0, (offset - height * disk.normal).norm() - disk.radius - impl.diskMargin_);
  const double above = std::max(0.0, std::abs(height) - impl.diskMargin_);
  if (above * above + along * along >= state->bestDistance * state->bestDistance) return false;
  const auto& [a, b, c] = impl.corners_[args->primID];
  const Vector3d weights = detail::closestTriangleWeights(x, a, b, c);
  const double distance = (weights[0] * a + weights[1] * b + weights[2] * c - x).norm();
  if (!(distance < state->bestDistance)) return false;
  state->bestDistance = distance;
  state->bestTriangle = static_cast<int>(args->primID);
  state->bestWeights = weights;
  // Shrink the search sphere, kept a float slack wider than the double distance because Embree
  // culls boxes of float vertices around a float query point. Embree forbids growing it.
  const float radius = toFloatUp(distance + state->slack);
  if (radius < args->query->radius) {
    args->query->radius = radius;
    return true;
  }
  return false;
}

std::optional<ClosestPoint> RayCaster::Impl::closestPoint(const Vector3d& query, double maxDistance,
                                                          int nearTriangle) const {
  if (!scene_ || !(maxDistance >= 0.0) || !query.allFinite() ||
      query.cwiseAbs().maxCoeff() > kFloatRange) {
    return std::nullopt;
  }
  // The bound is the best distance from the start, so the per-triangle box test already drops the
  // faces beyond it (Embree only culls whole nodes); the next double above keeps a face exactly
  // at max_distance, which the final test accepts.
  PointQuery state{this,
                   query,
                   slackFor(query),
                   std::nextafter(maxDistance, std::numeric_limits<double>::infinity()),
                   -1,
                   Vector3d::Zero()};
  // Embree does not visit the faces nearest first, so the best distance shrinks face by face; a
  // face known to be near makes it small from the start and the search a local one.
  if (nearTriangle >= 0 && static_cast<std::size_t>(nearTriangle) < corners_.size()) {
    nearTriangle = static_cast<int>(casterTriangle_[static_cast<std::size_t>(nearTriangle)]);
    const auto& [a, b, c] = corners_[static_cast<std::size_t>(nearTriangle)];
    const Vector3d weights = detail::closestTriangleWeights(query, a, b, c);
    const double distance = (weights[0] * a + weights[1] * b + weights[2] * c - query).norm();
    if (distance < state.bestDistance) {
      state.bestDistance = distance;
      state.bestTriangle = nearTriangle;
      state.bestWeights = weights;
    }
  }

  RTCPointQuery embreeQuery;
  embreeQuery.x = toFloat(query.x());
  embreeQuery.y = toFloat(query.y());
  embreeQuery.z = toFloat(query.z());
  embreeQuery.time = 0.0f;
  embreeQuery.radius =
      std::isinf(state.bestDistance) ? kFloatInfinity : toFloatUp(state.bestDistance + state.slack);
  RTCPointQueryContext context;
  rtcInitPointQueryContext(&context);
  rtcPointQuery(scene_.get(), &embreeQuery, &context, &Impl::visitTriangle, &state);
  detail::checkEmbreeQuery("run a closest-point query");

  if (state.bestTriangle < 0 || state.bestDistance > maxDistance) return std::nullopt;
  const auto& [a, b, c] = corners_[static_cast<std::size_t>(state.bestTriangle)];
  ClosestPoint result;
  result.distance = state.bestDistance;
  result.triangle = meshNumber(state.bestTriangle);
  result.barycentric = state.bestWeights;
  result.point = state.bestWeights[0] * a + state.bestWeights[1] * b + state.bestWeights[2] * c;
  return result;
}

bool RayCaster::Impl::collectTriangle(RTCPointQueryFunctionArguments* args) {
  auto* state = static_cast<RadiusQuery*>(args->userPtr);
  const auto& [a, b, c] = state->impl->corners_[args->primID];
  const Vector3d weights = detail::closestTriangleWeights(state->query, a, b, c);
  const Vector3d point = weights[0] * a + weights[1] * b + weights[2] * c;
  const double distance = (point - state->query).norm();
  if (distance <= state->radius) {
    // Spatial splits may offer a triangle more than once.
    for (const ClosestPoint& seen : *state->found)
      if (seen.triangle == static_cast<int>(args->primID)) return false;
    state->found->push_back({distance, static_cast<int>(args->primID), weights, point});
  }
  return false;  // the search sphere never shrinks: every triangle within the radius counts
}

std::vector<ClosestPoint> RayCaster::Impl::pointsWithin(const Vector3d& query,
                                                        double radius) const {
  std::vector<ClosestPoint> found;
  if (!scene_ || !(radius >= 0.0) || !std::isfinite(radius) || !query.allFinite() ||
      query.cwiseAbs().maxCoeff() > kFloatRange) {
    return found;
  }
  RadiusQuery state{this, query, radius, &found};
  RTCPointQuery embreeQuery;
  embreeQuery.x = toFloat(query.x());
  embreeQuery.y = toFloat(query.y());
  embreeQuery.z = toFloat(query.z());
  embreeQuery.time = 0.0f;
  embreeQuery.radius = toFloatUp(radius + slackFor(query));
  RTCPointQueryContext context;
  rtcInitPointQueryContext(&context);
  rtcPointQuery(scene_.get(), &embreeQuery, &context, &Impl::collectTriangle, &state);
  detail::checkEmbreeQuery("run a radius query");
  for (ClosestPoint& point : found) point.triangle = meshNumber(point.triangle);
  std::sort(found.begin(), found.end(), [](const ClosestPoint& l, const ClosestPoint& r) {
    return l.distance < r.distance || (l.distance == r.distance && l.triangle < r.triangle);
  });
  return found;
}

// ---- Public interface --------------------------------------------------------------------------

RayCaster::RayCaster(const Mesh& mesh) : impl_(std::make_unique<Impl>(mesh)) {}
RayCaster::~RayCaster() = default;
RayCaster::RayCaster(RayCaster&&) noexcept = default;
RayCaster& RayCaster::operator=(RayCaster&&) noexcept = default;

// A moved-from caster has no Impl and behaves like one built from an empty mesh.
std::optional<RayHit> RayCaster::firstHit(const Eigen::Vector3d& origin,
                                          const Eigen::Vector3d& direction,
                                          double max_distance) const {
  if (!impl_) return std::nullopt;
  return impl_->firstHit(origin, direction, max_distance);
}

std::vector<RayHit> RayCaster::allHits(const Eigen::Vector3d& origin,
                                       const Eigen::Vector3d& direction,
                                       double max_distance) const {
  if (!impl_) return {};
  return impl_->allHits(origin, direction, max_distance);
}

std::optional<ClosestPoint> RayCaster::closestPoint(const Eigen::Vector3d& query,
                                                    double max_distance, int near_triangle) const {
  if (!impl_) return std::nullopt;
  return impl_->closestPoint(query, max_distance, near_triangle);
}

std::vector<ClosestPoint> RayCaster::pointsWithin(const Eigen::Vector3d& query,
                                                  double radius) const {
  if (!impl_) return {};
  return impl_->pointsWithin(query, radius);
}

}  // namespace srps::modeling
