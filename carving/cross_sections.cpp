#include "carving/cross_sections.hpp"

#include <array>
#include <cstdint>
#include <unordered_map>
#include <vector>

namespace srps::carving {

namespace {

struct Edge {
  int x0, y0, x1, y1;
  bool used = false;
};

// Direction index of a unit step: 0 +x, 1 +y, 2 -x, 3 -y (counter-clockwise order).
int direction(const Edge& e) {
  if (e.x1 > e.x0) return 0;
  if (e.y1 > e.y0) return 1;
  if (e.x1 < e.x0) return 2;
  return 3;
}

}  // namespace

double signedArea(const SectionPolygon& polygon) {
  double twice = 0;
  const auto& p = polygon.points;
  for (std::size_t i = 0; i < p.size(); ++i) {
    const auto& a = p[i];
    const auto& b = p[(i + 1) % p.size()];
    twice += a.x() * b.y() - b.x() * a.y();
  }
  return 0.5 * twice;
}

std::vector<CrossSection> crossSections(const modeling::VoxelGrid& g) {
  std::vector<CrossSection> sections;
  const long stride = g.nx + 1;
  for (int k = 0; k < g.nz; ++k) {
    // Directed boundary edges with the occupied square on their left.
    std::vector<Edge> edges;
    for (int j = 0; j < g.ny; ++j)
      for (int i = 0; i < g.nx; ++i) {
        if (!g.at(i, j, k)) continue;
        if (!g.at(i, j - 1, k)) edges.push_back({i, j, i + 1, j});
        if (!g.at(i + 1, j, k)) edges.push_back({i + 1, j, i + 1, j + 1});
        if (!g.at(i, j + 1, k)) edges.push_back({i + 1, j + 1, i, j + 1});
        if (!g.at(i - 1, j, k)) edges.push_back({i, j + 1, i, j});
      }
    if (edges.empty()) continue;
    std::unordered_multimap<long, std::size_t> starting_at;
    for (std::size_t e = 0; e < edges.size(); ++e)
      starting_at.emplace(edges[e].x0 + stride * edges[e].y0, e);

    CrossSection section;
    section.z = g.origin.z() + (k + 0.5) * g.voxel_size;
    for (std::size_t first = 0; first < edges.size(); ++first) {
      if (edges[first].used) continue;
      std::vector<std::array<int, 2>> loop;
      std::size_t e = first;
      while (!edges[e].used) {
        edges[e].used = true;
        loop.push_back({edges[e].x0, edges[e].y0});
        // Of the edges leaving the end vertex, the sharpest left turn: squares that meet at a
        // corner stay separate.
        const int d = direction(edges[e]);
        std::size_t best = edges.size();
        int best_rank = 4;
        const auto range = starting_at.equal_range(edges[e].x1 + stride * edges[e].y1);
        for (auto it = range.first; it != range.second; ++it) {
          if (edges[it->second].used && it->second != first) continue;
          const int turn =
              (direction(edges[it->second]) - d + 4) % 4;  // 1 left, 0 straight, 3 right
          const int rank = turn == 1 ? 0 : turn == 0 ? 1 : turn == 3 ? 2 : 3;
          if (rank < best_rank) {
            best_rank = rank;
            best = it->second;
          }
        }
        if (best == edges.size()) break;  // cannot happen on a closed boundary
        e = best;
      }
      SectionPolygon polygon;
      for (std::size_t v = 0; v < loop.size(); ++v) {
        const auto& prev = loop[(v + loop.size() - 1) % loop.size()];
        const auto& here = loop[v];
        const auto& next = loop[(v + 1) % loop.size()];
        const long cross = static_cast<long>(here[0] - prev[0]) * (next[1] - here[1]) -
                           static_cast<long>(here[1] - prev[1]) * (next[0] - here[0]);
        if (cross == 0) continue;  // collinear
        polygon.points.emplace_back(g.origin.x() + here[0] * g.voxel_size,
                                    g.origin.y() + here[1] * g.voxel_size);
      }
      polygon.hole = signedArea(polygon) < 0;
      section.polygons.push_back(std::move(polygon));
    }
    sections.push_back(std::move(section));
  }
  return sections;
}

}  // namespace srps::carving
