#include "grasping/evaluation/detail/l1_three_contacts.hpp"

#include "grasping/evaluation/grasp_quality.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <cstddef>
#include <limits>
#include <numbers>

// Why this works (§5, eq. (7)). Contact i's primitive wrenches are w_ij = A_i f_ij with A_i the
// linear wrench map f ↦ (f, λ (p_i − c) × f) and the f_ij on a circle of fixed normal component,
// so the m points lie on an ellipse in an affine 2-plane of R⁶, in cyclic order: a strictly
// convex polygon P_i. A hyperplane meets P_i in a face of it (nothing, a vertex, an edge or all
// of it), and a facet needs 6 affinely independent points, so every facet of
// conv(P_0 ∪ P_1 ∪ P_2) takes 2+2+2 (an edge of each), 3+2+1 (a whole polygon, an edge, a
// vertex) or 3+3+0 points. Each family is searched in the quotient of R⁶ by the flat that its
// fixed part spans. There the rest of a polygon whose edge or plane is in the flat collapses to
// one ray, and the support test over all 3m points becomes a cone question in R³ (2+2+2) or R²
// (3+2+1), answered with a few multiply-adds per edge of the remaining polygon.
//
// ε is the smallest origin distance of a supporting hyperplane. A candidate is checked against
// every point only when it would lower the current minimum, so only a handful ever are; that
// check is what the result rests on, the quotient tests only decide what is worth checking.
// Where round-off could decide which facet is nearest (points a hair off a hyperplane, which
// the one-call hull would merge), the function declines and the caller falls back to Qhull.

namespace srps::grasping {

namespace {

using Vec2 = Eigen::Vector2d;
using Vec3 = Eigen::Vector3d;

// Directions closer than this (sine of the angle to the span of the others) count as dependent.
// Only round-off level: an ill-conditioned flat still yields, by the backward stability of
// Householder, a hyperplane through its points, and the full check decides whether it supports;
// skipping near-degenerate flats instead loses true facets of near-degenerate grasps.
constexpr double kIndependence = 1e-14;
// A point up to this far (times the wrench scale) beyond a hyperplane still counts as on it.
// It bounds the error of ε: a hyperplane that no point is more than δ beyond lies at most δ
// inside the hull's boundary.
constexpr double kSupportSlack = 1e-12;
// Points this close to a hyperplane but beyond the slack make the facet structure a matter of
// round-off (the one-call hull merges such near-coplanar facets); ε is then left to it.
constexpr double kDoubt = 1e-10;
// A polygon or a wrench space thinner than this (times the wrench scale) is left to the one-call
// hull: too close to flat for the structure, or the full dimension, to be sure of.
constexpr double kThinnest = 1e-9;

inline double cross2(const Vec2& a, const Vec2& b) { return a.x() * b.y() - a.y() * b.x(); }

// Whether rise / √length2 < bound, without the root: most 2+2+2 facets are compared and dropped.
inline bool below(double rise, double length2, double bound) {
  if (!(length2 > 0.0)) return false;
  if (bound == std::numeric_limits<double>::infinity()) return true;
  const double bound2 = bound * bound * length2;
  return bound > 0.0 ? rise < 0.0 || rise * rise < bound2 : rise < 0.0 && rise * rise > bound2;
}

// One contact's primitive wrenches as the polygon they form in their 2-plane.
struct ContactPolygon {
  const std::vector<Wrench>* points = nullptr;
  Wrench centre = Wrench::Zero();  // mean of the vertices: strictly inside a convex polygon
  Wrench axis_u = Wrench::Zero();  // orthonormal basis of the plane, counter-clockwise order
  Wrench axis_v = Wrench::Zero();
  double extent_u = 0.0;  // how far the vertices reach along each axis
  double extent_v = 0.0;
  std::vector<Vec2> flat;  // vertices in (axis_u, axis_v) about the centre
  // Edge k (vertex k to k + 1) as (Δu, Δv, u_k v_{k+1} − v_k u_{k+1}): with a vertex written
  // y = Y + u U + v V in any linear image, y_k × y_{k+1} = Δu (Y×U) + Δv (Y×V) + (last) (U×V).
  std::vector<Vec3> edge_terms;
};

// The polygon of one contact, or nullopt when its points are not a strictly convex polygon in a
// 2-plane listed in cyclic order — the structure every pattern below relies on.
std::optional<ContactPolygon> contactPolygon(const std::vector<Wrench>& points, double scale,
                                             double slack) {
  const std::size_t m = points.size();
  if (m < 3) return std::nullopt;
  ContactPolygon polygon;
  polygon.points = &points;
  for (const Wrench& w : points) polygon.centre += w;
  polygon.centre /= static_cast<double>(m);

  double radius = 0.0;
  std::size_t far = 0;
  for (std::size_t k = 0; k < m; ++k) {
    const double r = (points[k] - polygon.centre).norm();
    if (r > radius) radius = r, far = k;
  }
  // A cone of (almost) no friction shrinks the polygon to a point: its shape is round-off.
  if (!(radius > kThinnest * scale)) return std::nullopt;
  polygon.axis_u = (points[far] - polygon.centre) / radius;

  double width = 0.0;
  for (const Wrench& w : points) {
    const Wrench d = w - polygon.centre;
    const Wrench across = d - d.dot(polygon.axis_u) * polygon.axis_u;
    const double a = across.norm();
    if (a > width) width = a, polygon.axis_v = across;
  }
  if (!(width > 1e-6 * radius)) return std::nullopt;
  polygon.axis_v /= width;
  polygon.extent_u = radius;
  polygon.extent_v = width;

  polygon.flat.resize(m);
  double area = 0.0;
  for (std::size_t k = 0; k < m; ++k) {
    const Wrench d = points[k] - polygon.centre;
    Vec2& f = polygon.flat[k];
    f = {d.dot(polygon.axis_u), d.dot(polygon.axis_v)};
    // Farther off the plane than the support slack, a whole-polygon hyperplane would reject the
    // polygon's own points.
    if ((d - f.x() * polygon.axis_u - f.y() * polygon.axis_v).norm() > 0.25 * slack)
      return std::nullopt;
    if (k > 0) area += cross2(polygon.flat[k - 1], f);
  }
  area += cross2(polygon.flat[m - 1], polygon.flat[0]);
  if (area < 0.0) {
    polygon.axis_v = -polygon.axis_v;
    for (Vec2& f : polygon.flat) f.y() = -f.y();
  }
  // Strictly convex in the given order: every turn to the left, clearly, and once around.
  double turning = 0.0;
  for (std::size_t k = 0; k < m; ++k) {
    const Vec2 e0 = polygon.flat[(k + 1) % m] - polygon.flat[k];
    const Vec2 e1 = polygon.flat[(k + 2) % m] - polygon.flat[(k + 1) % m];
    const double turn = cross2(e0, e1);
    if (!(turn > 1e-9 * e0.norm() * e1.norm())) return std::nullopt;
    turning += std::atan2(turn, e0.dot(e1));
  }
  if (std::abs(turning - 2.0 * std::numbers::pi) > 1.0) return std::nullopt;

  polygon.edge_terms.resize(m);
  for (std::size_t k = 0; k < m; ++k) {
    const Vec2& a = polygon.flat[k];
    const Vec2& b = polygon.flat[(k + 1) % m];
    polygon.edge_terms[k] = {b.x() - a.x(), b.y() - a.y(), cross2(a, b)};
  }
  return polygon;
}

// An orthonormal basis of the complement of K directions in R⁶ (the last 6 − K columns of the
// Householder Q of the directions), or false when they are dependent to round-off. Written out
// for fixed sizes (Eigen's HouseholderQR works on dynamic blocks): it runs m² times per grasp.
template <int K>
bool orthogonalComplement(Eigen::Matrix<double, 6, K> a, Eigen::Matrix<double, 6, 6 - K>& basis) {
  const Eigen::Matrix<double, 1, K> lengths = a.colwise().norm();
  std::array<Wrench, K> reflector;
  std::array<double, K> tau;
  for (int k = 0; k < K; ++k) {
    Wrench& v = reflector[static_cast<std::size_t>(k)];
    v = a.col(k);
    for (int i = 0; i < k; ++i) v[i] = 0.0;
    // alpha is the distance of direction k from the span of the earlier ones.
    const double alpha = v.norm();
    if (!(alpha > kIndependence * lengths[k])) return false;
    v[k] += v[k] >= 0.0 ? alpha : -alpha;
    const double t = 1.0 / (alpha * std::abs(v[k]));  // 2 / |v|²
    tau[static_cast<std::size_t>(k)] = t;
    for (int j = k + 1; j < K; ++j) a.col(j) -= (t * v.dot(a.col(j))) * v;
  }
  basis.setZero();
  basis.template bottomRows<6 - K>().setIdentity();
  for (int k = K - 1; k >= 0; --k) {
    const Wrench& v = reflector[static_cast<std::size_t>(k)];
    const double t = tau[static_cast<std::size_t>(k)];
    for (int j = 0; j < 6 - K; ++j) basis.col(j) -= (t * v.dot(basis.col(j))) * v;
  }
  return true;
}

// About the width of the columns' span in its thinnest direction: the last pivot of a
// column-pivoted Gram–Schmidt, which unlike a Gram matrix keeps widths far below √ε_mach.
template <int N>
double thinnestWidth(Eigen::Matrix<double, 6, N> a) {
  double width = 0.0;
  for (int k = 0; k < 6; ++k) {
    int pivot = k;
    double largest = -1.0;
    for (int j = k; j < N; ++j)
      if (const double n = a.col(j).squaredNorm(); n > largest) largest = n, pivot = j;
    a.col(k).swap(a.col(pivot));
    width = std::sqrt(largest);
    if (!(width > 0.0)) return 0.0;
    const Wrench q = a.col(k) / width;
    for (int j = k + 1; j < N; ++j) a.col(j) -= q.dot(a.col(j)) * q;
  }
  return width;
}

class L1Search {
 public:
  // `slack` decides support; the quotient tests pass anything within the wider `doubt`, so
  // that near-supporting hyperplanes reach the full check and can expose an ambiguous ε.
  L1Search(const std::array<ContactPolygon, 3>& polygons, double slack, double doubt)
      : polygons_(polygons), slack_(slack), doubt_(doubt) {}

  // 3+3+0: two whole polygons span a hyperplane; the third must lie on one side of it.
  void wholeWhole(int a, int b) {
    const ContactPolygon& pa = polygon(a);
    const ContactPolygon& pb = polygon(b);
    const ContactPolygon& pc = polygon(3 - a - b);
    Eigen::Matrix<double, 6, 5> directions;
    directions << pa.axis_u, pa.axis_v, pb.axis_u, pb.axis_v, pb.centre - pa.centre;
    Wrench normal;
    if (!orthogonalComplement<5>(directions, normal)) return;
    double low = 0.0, high = 0.0;
    for (const Wrench& w : *pc.points) {
      const double d = normal.dot(w - pa.centre);
      low = std::min(low, d), high = std::max(high, d);
    }
    // Both sides when c lies in the plane too: the space is then flat and the origin on neither
    // side strictly.
    if (high <= doubt_) consider(normal, normal.dot(pa.centre));
    if (low >= -doubt_) consider(-normal, -normal.dot(pa.centre));
  }

  // 3+2+1: polygon a whole and an edge of b span a 4-flat. Modulo it R⁶ is a plane where a and
  // the edge are the origin, the rest of b is one ray and c an affine image of its polygon; a
  // supporting hyperplane is a line through the origin bounding the cone of those generators,
  // so it passes through one of the two extreme vertices of c.
  void wholeEdgeVertex(int a, int b) {
    const ContactPolygon& pa = polygon(a);
    const ContactPolygon& pb = polygon(b);
    const ContactPolygon& pc = polygon(3 - a - b);
    const std::vector<Wrench>& wb = *pb.points;
    const std::size_t mb = wb.size();
    for (std::size_t k = 0; k < mb; ++k) {
      const Wrench& b0 = wb[k];
      Eigen::Matrix<double, 6, 4> directions;
      directions << pa.axis_u, pa.axis_v, wb[(k + 1) % mb] - b0, b0 - pa.centre;
      Eigen::Matrix<double, 6, 2> basis;
      if (!orthogonalComplement<4>(directions, basis)) continue;
      const Eigen::Matrix<double, 2, 6> project = basis.transpose();
      const Vec2 origin = project * pa.centre;
      const Vec2 ray = project * pb.centre - origin;
      const Vec2 centre = project * pc.centre - origin;
      const Vec2 along_u = project * pc.axis_u;
      const Vec2 along_v = project * pc.axis_v;
      const auto vertex = [&](std::size_t j) {
        return Vec2(centre + pc.flat[j].x() * along_u + pc.flat[j].y() * along_v);
      };
      // Sweep for the most clockwise (low) and counter-clockwise (high) generator; the pairwise
      // comparisons are valid when all generators fit in a half-plane, which the second pass
      // confirms. Index −1 stands for b's ray.
      const bool has_ray = ray.norm() > slack_;
      const std::size_t mc = pc.flat.size();
      Vec2 low = ray, high = ray;
      int low_index = -1, high_index = -1;
      bool started = has_ray;
      for (std::size_t j = 0; j < mc; ++j) {
        const Vec2 y = vertex(j);
        if (!(y.norm() > slack_)) continue;  // on the flat already: it bounds nothing
        if (!started) {
          low = high = y, low_index = high_index = static_cast<int>(j), started = true;
        } else if (cross2(high, y) > 0.0) {
          high = y, high_index = static_cast<int>(j);
        } else if (cross2(low, y) < 0.0) {
          low = y, low_index = static_cast<int>(j);
        }
      }
      // cross2(g, y) / |g| is how far y lies to the left of the line along g.
      const double low_length = low.norm(), high_length = high.norm();
      if (!started || cross2(low, high) < -doubt_ * low_length) continue;
      bool pointed = !has_ray || (cross2(low, ray) >= -doubt_ * low_length &&
                                  cross2(ray, high) >= -doubt_ * high_length);
      for (std::size_t j = 0; j < mc && pointed; ++j) {
        const Vec2 y = vertex(j);
        pointed =
            cross2(low, y) >= -doubt_ * low_length && cross2(y, high) >= -doubt_ * high_length;
      }
      if (!pointed) continue;
      // The outward normal of a bounding line: its generator turned by 90° away from the cone.
      if (high_index >= 0) {
        const Vec2 out = Vec2(-high.y(), high.x()) / high_length;
        consider(basis * out, out.dot(origin));
      }
      if (low_index >= 0) {
        const Vec2 out = Vec2(low.y(), -low.x()) / low_length;
        consider(basis * out, out.dot(origin));
      }
    }
  }

  // 2+2+2: edges of contacts 0 and 1 span a 3-flat. Modulo it R⁶ is R³ where both edges are the
  // origin, the rest of each of those polygons is one ray, and contact 2 is an affine image of its
  // polygon. The plane through the origin and an edge of that image supports polygon 2 by itself
  // (it meets the image's plane in the edge's line), so only the two rays remain to be tested.
  void edgeEdgeEdge() {
    const ContactPolygon& p0 = polygon(0);
    const ContactPolygon& p1 = polygon(1);
    const ContactPolygon& p2 = polygon(2);
    const std::vector<Wrench>& w0 = *p0.points;
    const std::vector<Wrench>& w1 = *p1.points;
    const std::size_t m0 = w0.size(), m1 = w1.size();
    for (std::size_t i = 0; i < m0; ++i) {
      const Wrench& a0 = w0[i];
      const Wrench d0 = w0[(i + 1) % m0] - a0;
      for (std::size_t j = 0; j < m1; ++j) {
        const Wrench& b0 = w1[j];
        Eigen::Matrix<double, 6, 3> directions;
        directions << d0, w1[(j + 1) % m1] - b0, b0 - a0;
        Eigen::Matrix<double, 6, 3> basis;
        if (!orthogonalComplement<3>(directions, basis)) continue;
        const Eigen::Matrix<double, 3, 6> project = basis.transpose();
        const Vec3 origin = project * a0;
        const Vec3 ray0 = project * p0.centre - origin;
        const Vec3 ray1 = project * p1.centre - origin;
        const Vec3 centre = project * p2.centre - origin;
        const Vec3 along_u = project * p2.axis_u;
        const Vec3 along_v = project * p2.axis_v;
        // Outward normals n_k = −s (y_k × y_{k+1}) with s the side of the origin from the image's
        // plane; by the edge terms every test below is a 3-term dot product per edge.
        const Vec3 plane_normal = along_u.cross(along_v);
        const double side = plane_normal.dot(centre);
        // With the origin on that plane polygon 2 lies in every such hyperplane: a 3+2+2 facet,
        // found whole by the 3+2+1 search.
        if (!(std::abs(side) > slack_ * plane_normal.norm())) continue;
        const double s = side > 0.0 ? -1.0 : 1.0;
        Eigen::Matrix3d normals;  // rows: s (Y×U), s (Y×V), s (U×V) with Y the image's centre
        normals.row(0) = s * centre.cross(along_u);
        normals.row(1) = s * centre.cross(along_v);
        normals.row(2) = s * plane_normal;
        const Vec3 test0 = normals * ray0, test1 = normals * ray1, height = normals * origin;
        const Vec3 bound(normals.row(0).norm(), normals.row(1).norm(), normals.row(2).norm());
        for (const Vec3& e : p2.edge_terms) {
          const double t0 = e.dot(test0), t1 = e.dot(test1);
          if (t0 > 0.0 || t1 > 0.0) {
            const double reach = doubt_ * e.cwiseAbs().dot(bound);  // ≥ doubt |n_k|
            if (t0 > reach || t1 > reach) continue;
          }
          const Vec3 out = normals.transpose() * e;
          const double rise = e.dot(height), length2 = out.squaredNorm();
          if (!below(rise, length2, best_.offset)) continue;
          const double length = std::sqrt(length2);
          consider(basis * (out / length), rise / length);
        }
      }
    }
  }

  // The best supporting hyperplane so far: normal·x ≤ offset for every point, the unit normal
  // pointing out, so offset is the origin's distance inside it (negative beyond it).
  struct Hyperplane {
    double offset = std::numeric_limits<double>::infinity();
    Wrench normal = Wrench::Zero();
  };
  const Hyperplane& best() const { return best_; }
  // The lowest offset of a hyperplane that all points are within the doubt of, if below best.
  double rival() const { return rival_; }

 private:
  const ContactPolygon& polygon(int i) const { return polygons_[static_cast<std::size_t>(i)]; }

  // A candidate normal·x ≤ offset (normal of unit length) becomes the best when every point
  // lies on its inner side; only candidates that would lower ε are tested at all. One that
  // misses by no more than the doubt is remembered as a rival.
  void consider(const Wrench& normal, double offset) {
    if (!(offset < best_.offset) || !normal.allFinite()) return;
    double beyond = -std::numeric_limits<double>::infinity();
    for (const ContactPolygon& p : polygons_)
      for (const Wrench& w : *p.points) {
        beyond = std::max(beyond, normal.dot(w) - offset);
        if (beyond > doubt_) return;
      }
    if (beyond <= slack_) {
      best_.offset = offset;
      best_.normal = normal;
    } else {
      rival_ = std::min(rival_, offset);
    }
  }

  const std::array<ContactPolygon, 3>& polygons_;
  double slack_;
  double doubt_;
  Hyperplane best_;
  double rival_ = std::numeric_limits<double>::infinity();
};

}  // namespace

std::optional<EpsilonResult> l1ThreeContactEpsilon(
    const std::vector<std::vector<Wrench>>& primitive) {
  if (primitive.size() != 3) return std::nullopt;
  double scale = 0.0;
  for (const auto& contact : primitive) {
    if (contact.size() < 3) return std::nullopt;
    for (const Wrench& w : contact) {
      if (!w.allFinite()) return std::nullopt;
      scale = std::max(scale, w.norm());
    }
  }
  if (!(scale > 0.0)) return std::nullopt;
  const double slack = kSupportSlack * scale;

  std::array<ContactPolygon, 3> polygons;
  for (std::size_t i = 0; i < 3; ++i) {
    std::optional<ContactPolygon> polygon = contactPolygon(primitive[i], scale, slack);
    if (!polygon) return std::nullopt;
    polygons[i] = std::move(*polygon);
  }

  // The one-call hull reports a flat wrench space as not full-dimensional; leave such input,
  // and input too thin to tell, to it. The affine hull is spanned by the polygons' axes (scaled
  // by their extent) and the differences of their centres.
  Eigen::Matrix<double, 6, 8> spans;
  for (std::size_t i = 0; i < 3; ++i) {
    spans.col(2 * static_cast<Eigen::Index>(i)) = polygons[i].extent_u * polygons[i].axis_u;
    spans.col(2 * static_cast<Eigen::Index>(i) + 1) = polygons[i].extent_v * polygons[i].axis_v;
  }
  spans.col(6) = polygons[1].centre - polygons[0].centre;
  spans.col(7) = polygons[2].centre - polygons[0].centre;
  if (!(thinnestWidth(spans) > kThinnest * scale)) return std::nullopt;

  // The cheap families first: the bound they set spares most 2+2+2 candidates the full check.
  L1Search search(polygons, slack, kDoubt * scale);
  search.wholeWhole(0, 1);
  search.wholeWhole(0, 2);
  search.wholeWhole(1, 2);
  for (int a = 0; a < 3; ++a)
    for (int b = 0; b < 3; ++b)
      if (a != b) search.wholeEdgeVertex(a, b);
  search.edgeEdgeEdge();

  const auto& best = search.best();
  if (!std::isfinite(best.offset)) return std::nullopt;
  // Unless the origin is clearly outside, ε must not hang on round-off: not when a hyperplane
  // that points miss by a hair lies nearer, nor when points lie a hair inside the weakest facet
  // (Qhull may merge either into a facet), nor when ε is a hair from the force-closure threshold.
  if (best.offset > 0.5 * kStrictlyInside) {
    if (best.offset < 2.0 * kStrictlyInside) return std::nullopt;
    if (search.rival() < best.offset - slack) return std::nullopt;
    const double doubt = kDoubt * scale;
    for (const auto& contact : primitive)
      for (const Wrench& w : contact)
        if (const double gap = best.offset - best.normal.dot(w); gap > slack && gap <= doubt)
          return std::nullopt;
  }

  EpsilonResult result;
  result.force_closure = best.offset > kStrictlyInside;
  result.epsilon = result.force_closure ? best.offset : 0.0;
  for (std::size_t i = 0; i < 3; ++i)
    for (const Wrench& w : primitive[i])
      if (std::abs(best.normal.dot(w) - best.offset) <= slack) {
        result.weakest_contacts.push_back(static_cast<int>(i));
        break;
      }
  return result;
}

}  // namespace srps::grasping
