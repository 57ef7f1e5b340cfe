#include "modeling/geometry/detail/polygon_triangulation.hpp"

#include <Eigen/Geometry>

#include <cmath>
#include <cstddef>
#include <limits>
#include <stdexcept>

namespace srps::modeling {
namespace {

using Eigen::Vector2d;
using Eigen::Vector3d;

// Twice the signed area of (a, b, c): positive when the three turn counter-clockwise.
double turn(const Vector2d& a, const Vector2d& b, const Vector2d& c) {
  const Vector2d ab = b - a;
  const Vector2d ac = c - a;
  return ab.x() * ac.y() - ab.y() * ac.x();
}

// Boundary points count as inside: a corner lying on a candidate diagonal must block it, or the
// remaining polygon would touch itself.
bool insideOrOn(const Vector2d& p, const Vector2d& a, const Vector2d& b, const Vector2d& c) {
  return turn(a, b, p) >= 0.0 && turn(b, c, p) >= 0.0 && turn(c, a, p) >= 0.0;
}

void fan(std::span<const int> corners, std::vector<Eigen::Vector3i>& out) {
  for (std::size_t i = 1; i + 1 < corners.size(); ++i) {
    out.emplace_back(corners[0], corners[i], corners[i + 1]);
  }
}

// `points` is the polygon projected so that it winds counter-clockwise. Every clipped triangle
// lists its corners in polygon order, which is what preserves the winding.
void earClip(const std::vector<Vector2d>& points, std::span<const int> corners,
             std::vector<Eigen::Vector3i>& out) {
  const int n = static_cast<int>(corners.size());
  std::vector<int> prev(static_cast<std::size_t>(n));
  std::vector<int> next(static_cast<std::size_t>(n));
  for (int i = 0; i < n; ++i) {
    prev[i] = (i + n - 1) % n;
    next[i] = (i + 1) % n;
  }
  auto cornerTurn = [&](int i) { return turn(points[prev[i]], points[i], points[next[i]]); };
  // Only corners that are not strictly convex can lie inside an ear, so only they are tested.
  std::vector<char> blocking(static_cast<std::size_t>(n));
  for (int i = 0; i < n; ++i) blocking[i] = cornerTurn(i) <= 0.0;

  auto isEar = [&](int i) {
    if (blocking[i]) return false;
    const int a = prev[i];
    const int c = next[i];
    for (int j = next[c]; j != a; j = next[j]) {
      if (!blocking[j]) continue;
      const Vector2d& p = points[j];
      // A corner repeated at the same position (a hole's bridge) does not block.
      if (p == points[a] || p == points[i] || p == points[c]) continue;
      if (insideOrOn(p, points[a], points[i], points[c])) return false;
    }
    return true;
  };

  // Ear tests cost O(n) each. A simple polygon needs few beyond one per ear; the budget and the
  // lap limit stop degenerate or self-intersecting input from taking O(n^3), and what is left
  // of such a polygon then becomes a fan, as good a split as any for it.
  long long tests_left = 16LL * n + 64;
  int failed_laps = 0;
  int remaining = n;
  int i = 0;
  int misses = 0;
  while (remaining > 3) {
    if (tests_left-- <= 0 || failed_laps > 3) {
      for (int j = next[i]; next[j] != i; j = next[j]) {
        out.emplace_back(corners[i], corners[j], corners[next[j]]);
      }
      return;
    }
    if (!isEar(i)) {
      i = next[i];
      if (++misses < remaining) continue;
      // A whole lap without an ear: clip the most convex corner anyway, to keep n - 2 triangles.
      ++failed_laps;
      int best = i;
      double best_turn = -std::numeric_limits<double>::infinity();
      int j = i;
      do {
        const double t = cornerTurn(j);
        if (t > best_turn) {
          best_turn = t;
          best = j;
        }
        j = next[j];
      } while (j != i);
      i = best;
    }
    const int a = prev[i];
    const int c = next[i];
    out.emplace_back(corners[a], corners[i], corners[c]);
    next[a] = c;
    prev[c] = a;
    --remaining;
    misses = 0;
    blocking[a] = cornerTurn(a) <= 0.0;
    blocking[c] = cornerTurn(c) <= 0.0;
    // Clipping can only have made a or c an ear; try a first, and c right after it.
    i = isEar(a) ? a : c;
  }
  out.emplace_back(corners[prev[i]], corners[i], corners[next[i]]);
}

}  // namespace

void triangulatePolygon(std::span<const Vector3d> vertices, std::span<const int> corners,
                        std::vector<Eigen::Vector3i>& out) {
  const std::size_t n = corners.size();
  if (n < 3) throw std::invalid_argument("triangulatePolygon: a polygon needs at least 3 corners");
  if (n == 3) {
    out.emplace_back(corners[0], corners[1], corners[2]);
    return;
  }
  auto at = [&](std::size_t i) -> const Vector3d& {
    return vertices[static_cast<std::size_t>(corners[i % n])];
  };

  // Newell's normal, taken about the first corner so that polygons far from the origin do not
  // lose precision to cancellation.
  const Vector3d origin = at(0);
  Vector3d normal = Vector3d::Zero();
  for (std::size_t i = 1; i + 1 < n; ++i) normal += (at(i) - origin).cross(at(i + 1) - origin);
  if (!(normal.squaredNorm() > 0.0) || !normal.allFinite()) {
    fan(corners, out);  // no plane to work in; any split is as good as another
    return;
  }

  bool convex = true;
  for (std::size_t i = 0; i < n && convex; ++i) {
    const Vector3d& a = at(i + n - 1);
    const Vector3d& b = at(i);
    const Vector3d& c = at(i + 1);
    convex = (b - a).cross(c - b).dot(normal) >= 0.0;
  }
  if (convex) {
    fan(corners, out);
    return;
  }

  // (u, v, normal) is right-handed, so the polygon, counter-clockwise about its Newell normal,
  // is counter-clockwise in (u, v) too.
  const Vector3d w = normal.normalized();
  const Vector3d u = w.unitOrthogonal();
  const Vector3d v = w.cross(u);
  std::vector<Vector2d> points(n);
  for (std::size_t i = 0; i < n; ++i) {
    const Vector3d d = at(i) - origin;
    points[i] = Vector2d(d.dot(u), d.dot(v));
  }
  earClip(points, corners, out);
}

}  // namespace srps::modeling
