#pragma once

#include "modeling/geometry/mesh.hpp"
#include "perception/camera.hpp"
#include "perception/image.hpp"

#include <Eigen/Geometry>

#include <cstdint>
#include <limits>
#include <vector>

namespace srps::perception {

struct Rgb {
  std::uint8_t r = 0, g = 0, b = 0;
};

// One mesh to draw. The mesh is not copied: it must outlive the render call.
struct OverlayItem {
  const modeling::Mesh* mesh = nullptr;
  Eigen::Isometry3d world_T_mesh = Eigen::Isometry3d::Identity();
  Rgb colour{200, 200, 200};
  double alpha = 1.0;   // 1 opaque; below 1 the photo shows through the item's nearest surface
  bool outline = true;  // silhouette and crease edges drawn darker
};

struct RenderOptions {
  double near = 1e-3;          // metres in front of the camera; geometry nearer is clipped away
  double ambient = 0.3;        // share of the colour a face seen edge-on keeps
  double crease_degrees = 35;  // faces meeting at more than this angle draw an edge between them
  double outline_darkness = 0.35;  // outline colour = item colour × this
  // With lens distortion a straight edge images as a curve: a triangle is split (in the camera
  // frame) until the image of each edge's midpoint lies within this distance of the straight
  // chord between its ends. Edges shorter than min_curved_edge_px are taken as straight.
  double max_curve_error_px = 0.2;
  double min_curved_edge_px = 6;
};

struct RenderResult {
  ColorImage image;
  // Per pixel (row-major): the index in `items` of the nearest item drawn there, or −1, and its
  // depth (camera z, metres; +inf where nothing is drawn).
  std::vector<int> item;
  std::vector<float> depth;
};

// Draws the items over `background` (which fixes the image size; a camera with a size must match)
// through `camera`, lens distortion included, with a z-buffer. Software rasteriser: pixel centres
// at integer coordinates, top-left fill rule, flat shading by the face normal against the view
// ray, both sides of a face drawn. Opaque items first; then transparent ones from the farthest to
// the nearest (by their centre's depth), each blended where its nearest surface is in front of
// the opaque depth. Deterministic: the same input gives the same bytes. Throws
// std::invalid_argument naming the item on a null mesh, a triangle index out of range, a
// non-finite vertex or pose, an alpha outside [0, 1], or a background of another size.
RenderResult renderOverlay(const ColorImage& background, const Camera& camera,
                           const std::vector<OverlayItem>& items,
                           const RenderOptions& options = {});

// The same into `result`, reusing its buffers (for rendering many frames).
void renderOverlay(const ColorImage& background, const Camera& camera,
                   const std::vector<OverlayItem>& items, RenderResult& result,
                   const RenderOptions& options = {});

}  // namespace srps::perception
