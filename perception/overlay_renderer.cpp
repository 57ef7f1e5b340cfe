#include "perception/overlay_renderer.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <numeric>
#include <stdexcept>
#include <string>

namespace srps::perception {

namespace {

using Vec2 = Eigen::Vector2d;
using Vec3 = Eigen::Vector3d;

// Split deep enough that a triangle filling a distorted image still follows the lens's curvature
// (4^6 pieces), shallow enough that a degenerate input cannot explode.
constexpr int kMaxSubdivision = 6;
// Same item, neighbouring pixels whose depths differ by more than this share: one surface passes
// in front of another (a self-occluding silhouette), outlined like an edge against the photo.
constexpr double kDepthJump = 0.03;
// Between different items a pixel is on the nearer one's outline when it is this much nearer.
constexpr double kItemDepthGap = 0.005;

// The pinhole-plus-distortion projection of Camera::project, for points already in the camera
// frame, with the guard the polynomial model needs: beyond the radius where r·(1 + k1 r² + …)
// stops growing, the model folds back and would put far-off points into the image.
class Projector {
 public:
  explicit Projector(const Camera& camera)
      : fx_(camera.K(0, 0)),
        fy_(camera.K(1, 1)),
        skew_(camera.K(0, 1)),
        cx_(camera.K(0, 2)),
        cy_(camera.K(1, 2)),
        k1_(camera.distortion[0]),
        k2_(camera.distortion[1]),
        p1_(camera.distortion[2]),
        p2_(camera.distortion[3]),
        k3_(camera.distortion[4]) {
    distorted_ = camera.distortion.cwiseAbs().maxCoeff() > 0;
    if (distorted_) {
      for (double r = 0; r < 20; r += 1e-3) {
        const double r2 = r * r;
        if (1 + r2 * (3 * k1_ + r2 * (5 * k2_ + r2 * 7 * k3_)) <= 0) {
          r2_limit_ = r2;
          break;
        }
      }
    }
  }

  bool distorted() const { return distorted_; }

  // False when the point cannot be imaged (behind the near plane or beyond the lens model).
  bool project(const Vec3& p, double near, Vec2& pixel) const {
    if (!(p.z() >= near)) return false;
    const double x = p.x() / p.z(), y = p.y() / p.z();
    double xd = x, yd = y;
    if (distorted_) {
      const double r2 = x * x + y * y;
      if (!(r2 < r2_limit_)) return false;
      const double radial = 1 + r2 * (k1_ + r2 * (k2_ + r2 * k3_));
      xd = x * radial + 2 * p1_ * x * y + p2_ * (r2 + 2 * x * x);
      yd = y * radial + p1_ * (r2 + 2 * y * y) + 2 * p2_ * x * y;
    }
    pixel = Vec2(fx_ * xd + skew_ * yd + cx_, fy_ * yd + cy_);
    return std::isfinite(pixel.x()) && std::isfinite(pixel.y());
  }

 private:
  double fx_, fy_, skew_, cx_, cy_, k1_, k2_, p1_, p2_, k3_;
  bool distorted_ = false;
  double r2_limit_ = std::numeric_limits<double>::infinity();
};

// Per-pixel fragments of one layer: inverse depth (0 where empty), item and face.
struct Layer {
  std::vector<float> inv_z;
  std::vector<int> item;
  std::vector<int> face;
  void reset(std::size_t n) {
    inv_z.assign(n, 0.0f);
    item.assign(n, -1);
    face.assign(n, -1);
  }
};

struct PreparedItem {
  std::vector<Vec3> points;  // camera frame
  std::vector<Vec2> pixels;
  std::vector<std::uint8_t> ok;  // projectable
  std::vector<Vec3> normals;     // unit face normals, camera frame (zero when degenerate)
  std::vector<float> intensity;  // flat shading per face
  std::vector<std::array<std::uint8_t, 3>> shaded;  // the item's colour so shaded, B G R
  double centre_z = 0;
};

struct Box {
  int x0, y0, x1, y1;  // inclusive; empty when x0 > x1
  void add(int x, int y) {
    x0 = std::min(x0, x);
    y0 = std::min(y0, y);
    x1 = std::max(x1, x);
    y1 = std::max(y1, y);
  }
};

double edgeFunction(const Vec2& a, const Vec2& b, double px, double py) {
  return (b.x() - a.x()) * (py - a.y()) - (b.y() - a.y()) * (px - a.x());
}

// Whether a fragment exactly on edge a→b belongs to this triangle (top-left rule for the
// orientation with positive edgeFunction inside, image y pointing down).
bool ownsEdge(const Vec2& a, const Vec2& b) {
  const double dx = b.x() - a.x(), dy = b.y() - a.y();
  return dy < 0 || (dy == 0 && dx > 0);
}

// Calls fragment(x, y, inv_z) for every pixel centre inside the triangle, inv_z interpolated
// linearly in the image (exact for a pinhole; the subdivision keeps it close under distortion).
template <typename Fragment>
void rasterise(Vec2 p0, Vec2 p1, Vec2 p2, double w0, double w1, double w2, int width, int height,
               Box& touched, Fragment&& fragment) {
  // Most triangles of a detailed mesh cover no pixel centre at all: test the box first.
  const double min_x = std::max(0.0, std::ceil(std::min({p0.x(), p1.x(), p2.x()})));
  const double max_x = std::min(width - 1.0, std::floor(std::max({p0.x(), p1.x(), p2.x()})));
  const double min_y = std::max(0.0, std::ceil(std::min({p0.y(), p1.y(), p2.y()})));
  const double max_y = std::min(height - 1.0, std::floor(std::max({p0.y(), p1.y(), p2.y()})));
  if (!(min_x <= max_x) || !(min_y <= max_y)) return;
  const int x0 = static_cast<int>(min_x), x1 = static_cast<int>(max_x);
  const int y0 = static_cast<int>(min_y), y1 = static_cast<int>(max_y);
  double area = edgeFunction(p0, p1, p2.x(), p2.y());
  if (!(std::abs(area) > 1e-12)) return;
  if (area < 0) {
    std::swap(p1, p2);
    std::swap(w1, w2);
    area = -area;
  }
  const bool own0 = ownsEdge(p1, p2), own1 = ownsEdge(p2, p0), own2 = ownsEdge(p0, p1);
  // Edge functions step linearly along a row.
  const double dx0 = -(p2.y() - p1.y()), dx1 = -(p0.y() - p2.y()), dx2 = -(p1.y() - p0.y());
  const double inv_area = 1.0 / area;
  for (int y = y0; y <= y1; ++y) {
    const double f0 = edgeFunction(p1, p2, x0, y), f1 = edgeFunction(p2, p0, x0, y),
                 f2 = edgeFunction(p0, p1, x0, y);
    // The row's span from the three half-planes, widened by a pixel each side; the exact test
    // below decides every pixel, so the span only saves work on large triangles.
    double lo = x0, hi = x1;
    bool empty = false;
    const auto limit = [&](double f, double d) {
      if (d > 0) {
        lo = std::max(lo, x0 - f / d);
      } else if (d < 0) {
        hi = std::min(hi, x0 - f / d);
      } else if (f < 0) {
        empty = true;
      }
    };
    limit(f0, dx0);
    limit(f1, dx1);
    limit(f2, dx2);
    if (empty || !(lo <= x1 + 1.0) || !(hi >= x0 - 1.0) || hi < lo - 1) continue;
    const int xs = std::max(x0, static_cast<int>(std::floor(lo)) - 1);
    const int xe = std::min(x1, static_cast<int>(std::ceil(hi)) + 1);
    for (int x = xs; x <= xe; ++x) {
      const double k = x - x0;
      const double e0 = f0 + k * dx0, e1 = f1 + k * dx1, e2 = f2 + k * dx2;
      if (e0 < 0 || e1 < 0 || e2 < 0) continue;
      if ((e0 == 0 && !own0) || (e1 == 0 && !own1) || (e2 == 0 && !own2)) continue;
      const double w = (e0 * w0 + e1 * w1 + e2 * w2) * inv_area;
      touched.add(x, y);
      fragment(x, y, static_cast<float>(w));
    }
  }
}

std::uint8_t scaled(std::uint8_t c, double s) {
  return static_cast<std::uint8_t>(std::clamp(c * s + 0.5, 0.0, 255.0));  // round half up
}

class Renderer {
 public:
  Renderer(const Camera& camera, const RenderOptions& options, int width, int height)
      : projector_(camera), options_(options), width_(width), height_(height) {}

  void prepare(const OverlayItem& item, const Eigen::Isometry3d& camera_T_world,
               PreparedItem& out) const {
    const modeling::Mesh& mesh = *item.mesh;
    const Eigen::Isometry3d camera_T_mesh = camera_T_world * item.world_T_mesh;
    out.points.resize(mesh.vertices.size());
    out.pixels.resize(mesh.vertices.size());
    out.ok.resize(mesh.vertices.size());
    Vec3 lo = Vec3::Constant(std::numeric_limits<double>::infinity()), hi = -lo;
    for (std::size_t i = 0; i < mesh.vertices.size(); ++i) {
      out.points[i] = camera_T_mesh * mesh.vertices[i];
      out.ok[i] = projector_.project(out.points[i], options_.near, out.pixels[i]) ? 1 : 0;
      lo = lo.cwiseMin(out.points[i]);
      hi = hi.cwiseMax(out.points[i]);
    }
    out.centre_z = mesh.vertices.empty() ? 0 : (lo.z() + hi.z()) / 2;
    out.normals.resize(mesh.triangles.size());
    out.intensity.resize(mesh.triangles.size());
    out.shaded.resize(mesh.triangles.size());
    for (std::size_t f = 0; f < mesh.triangles.size(); ++f) {
      const auto& t = mesh.triangles[f];
      const Vec3& a = out.points[t[0]];
      const Vec3& b = out.points[t[1]];
      const Vec3& c = out.points[t[2]];
      const Vec3 n = (b - a).cross(c - a);
      const double length = n.norm();
      out.normals[f] = length > 0 ? Vec3(n / length) : Vec3::Zero();
      const Vec3 centre = (a + b + c) / 3;
      const double distance = centre.norm();
      const double facing = distance > 0 ? std::abs(out.normals[f].dot(centre) / distance) : 1.0;
      out.intensity[f] = static_cast<float>(options_.ambient + (1 - options_.ambient) * facing);
      out.shaded[f] = {scaled(item.colour.b, out.intensity[f]),
                       scaled(item.colour.g, out.intensity[f]),
                       scaled(item.colour.r, out.intensity[f])};
    }
  }

  // Every face of the item through `fragment(x, y, inv_z, face)`.
  template <typename Fragment>
  void drawItem(const modeling::Mesh& mesh, const PreparedItem& prepared, Box& touched,
                Fragment&& fragment) const {
    for (std::size_t f = 0; f < mesh.triangles.size(); ++f) {
      const auto& t = mesh.triangles[f];
      const int face = static_cast<int>(f);
      auto emit = [&](int x, int y, float w) { fragment(x, y, w, face); };
      if (prepared.ok[t[0]] && prepared.ok[t[1]] && prepared.ok[t[2]]) {
        const Vec2& a = prepared.pixels[t[0]];
        const Vec2& b = prepared.pixels[t[1]];
        const Vec2& c = prepared.pixels[t[2]];
        if (std::max({a.x(), b.x(), c.x()}) < -1 || std::min({a.x(), b.x(), c.x()}) > width_ ||
            std::max({a.y(), b.y(), c.y()}) < -1 || std::min({a.y(), b.y(), c.y()}) > height_) {
          if (!projector_.distorted()) continue;
        }
        const Vec3& pa = prepared.points[t[0]];
        const Vec3& pb = prepared.points[t[1]];
        const Vec3& pc = prepared.points[t[2]];
        if (!projector_.distorted() || longestEdge(a, b, c) <= options_.min_curved_edge_px ||
            (!edgeNeedsSplit(pa, pb) && !edgeNeedsSplit(pb, pc) && !edgeNeedsSplit(pc, pa))) {
          rasterise(a, b, c, 1 / prepared.points[t[0]].z(), 1 / prepared.points[t[1]].z(),
                    1 / prepared.points[t[2]].z(), width_, height_, touched, emit);
          continue;
        }
      }
      drawClipped(prepared.points[t[0]], prepared.points[t[1]], prepared.points[t[2]], touched,
                  emit);
    }
  }

 private:
  // Whether an edge must be split: an end cannot be imaged, or, under distortion, the image of
  // its midpoint lies more than max_curve_error_px across the straight chord (a pinhole maps lines
  // to lines, so any bow is the lens's). A function of the edge alone, with its ends taken in a
  // fixed order, so that the two triangles sharing an edge split it alike and leave no crack.
  bool edgeNeedsSplit(Vec3 a, Vec3 b) const {
    if (std::lexicographical_compare(b.data(), b.data() + 3, a.data(), a.data() + 3))
      std::swap(a, b);
    const double near = options_.near * (1 - 1e-12);
    Vec2 pa, pb, mid;
    if (!projector_.project(a, near, pa) || !projector_.project(b, near, pb)) return true;
    if (!projector_.distorted()) return false;
    const Vec2 chord = pb - pa;
    const double length = chord.norm();
    if (!(length > options_.min_curved_edge_px)) return false;
    if (!projector_.project((a + b) / 2, near, mid)) return true;
    const Vec2 offset = mid - pa;
    return !(std::abs(chord.x() * offset.y() - chord.y() * offset.x()) / length <=
             options_.max_curve_error_px);
  }

  static double longestEdge(const Vec2& a, const Vec2& b, const Vec2& c) {
    return std::sqrt(
        std::max({(a - b).squaredNorm(), (b - c).squaredNorm(), (c - a).squaredNorm()}));
  }

  // Sutherland–Hodgman against the near plane, then a fan of triangles.
  template <typename Emit>
  void drawClipped(const Vec3& a, const Vec3& b, const Vec3& c, Box& touched, Emit& emit) const {
    const double near = options_.near;
    const std::array<Vec3, 3> in{a, b, c};
    std::array<Vec3, 4> poly;
    int n = 0;
    for (int i = 0; i < 3; ++i) {
      const Vec3& p = in[i];
      const Vec3& q = in[(i + 1) % 3];
      const bool p_in = p.z() >= near, q_in = q.z() >= near;
      if (p_in) poly[n++] = p;
      if (p_in != q_in) {
        const double s = (near - p.z()) / (q.z() - p.z());
        Vec3 cut = p + s * (q - p);
        cut.z() = near;
        poly[n++] = cut;
      }
    }
    for (int i = 1; i + 1 < n; ++i) subdivide(poly[0], poly[i], poly[i + 1], 0, touched, emit);
  }

  template <typename Emit>
  void subdivide(const Vec3& a, const Vec3& b, const Vec3& c, int level, Box& touched,
                 Emit& emit) const {
    const std::array<Vec3, 3> v{a, b, c};
    std::array<bool, 3> split{false, false, false};  // edge k runs from v[k] to v[k + 1]
    int splits = 0;
    if (level < kMaxSubdivision)
      for (int k = 0; k < 3; ++k) splits += (split[k] = edgeNeedsSplit(v[k], v[(k + 1) % 3]));
    if (splits == 0) {
      Vec2 pa, pb, pc;
      const double near = options_.near * (1 - 1e-12);
      if (!projector_.project(a, near, pa) || !projector_.project(b, near, pb) ||
          !projector_.project(c, near, pc))
        return;
      if (std::max({pa.x(), pb.x(), pc.x()}) < -1 || std::min({pa.x(), pb.x(), pc.x()}) > width_ ||
          std::max({pa.y(), pb.y(), pc.y()}) < -1 || std::min({pa.y(), pb.y(), pc.y()}) > height_)
        return;
      rasterise(pa, pb, pc, 1 / a.z(), 1 / b.z(), 1 / c.z(), width_, height_, touched, emit);
      return;
    }
    const int next = level + 1;
    if (splits == 3) {
      const Vec3 ab = (a + b) / 2, bc = (b + c) / 2, ca = (c + a) / 2;
      subdivide(a, ab, ca, next, touched, emit);
      subdivide(ab, b, bc, next, touched, emit);
      subdivide(ca, bc, c, next, touched, emit);
      subdivide(ab, bc, ca, next, touched, emit);
      return;
    }
    // Rotate so that edge 0 (v0 v1) is split and, with two splits, edge 1 (v1 v2) too.
    int r = 0;
    if (splits == 1) {
      while (!split[r]) ++r;
    } else {
      while (!(split[r] && split[(r + 1) % 3])) ++r;
    }
    const Vec3& p0 = v[r];
    const Vec3& p1 = v[(r + 1) % 3];
    const Vec3& p2 = v[(r + 2) % 3];
    const Vec3 m01 = (p0 + p1) / 2;
    if (splits == 1) {
      subdivide(p0, m01, p2, next, touched, emit);
      subdivide(m01, p1, p2, next, touched, emit);
      return;
    }
    const Vec3 m12 = (p1 + p2) / 2;
    subdivide(m01, p1, m12, next, touched, emit);
    subdivide(p0, m01, m12, next, touched, emit);
    subdivide(p0, m12, p2, next, touched, emit);
  }

  Projector projector_;
  RenderOptions options_;
  int width_, height_;
};

void writeShaded(std::uint8_t* bgr, const Rgb& colour, float intensity) {
  bgr[0] = scaled(colour.b, intensity);
  bgr[1] = scaled(colour.g, intensity);
  bgr[2] = scaled(colour.r, intensity);
}

// Pixels of a layer on a silhouette (next to nothing, or to another item behind) or on a crease
// or self-occlusion edge of an item that asks for outlines. A pixel is marked only when it is the
// nearer of the pair, so that the line lies on the object that makes the edge.
void markOutlines(const Layer& layer, const std::vector<const PreparedItem*>& prepared,
                  const std::vector<OverlayItem>& items, double cos_crease, const Box& box,
                  int width, int height, std::vector<std::uint8_t>& marks) {
  const int dx[4] = {1, -1, 0, 0}, dy[4] = {0, 0, 1, -1};
  for (int y = box.y0; y <= box.y1; ++y) {
    for (int x = box.x0; x <= box.x1; ++x) {
      const std::size_t p = static_cast<std::size_t>(y) * width + x;
      const int item = layer.item[p];
      if (item < 0 || !items[static_cast<std::size_t>(item)].outline) continue;
      bool edge = false;
      for (int k = 0; k < 4 && !edge; ++k) {
        const int qx = x + dx[k], qy = y + dy[k];
        if (qx < 0 || qy < 0 || qx >= width || qy >= height) continue;
        const std::size_t q = static_cast<std::size_t>(qy) * width + qx;
        if (layer.item[q] != item) {
          // Coincident or interpenetrating surfaces of two items (a link inside its joint) meet
          // at nearly equal depth: no line there, or z-fighting would draw noise.
          edge = layer.item[q] < 0 || layer.inv_z[p] > layer.inv_z[q] * (1 + kItemDepthGap);
          continue;
        }
        if (layer.face[q] == layer.face[p]) continue;
        const auto& normals = prepared[static_cast<std::size_t>(item)]->normals;
        const double cosine = normals[static_cast<std::size_t>(layer.face[p])].dot(
            normals[static_cast<std::size_t>(layer.face[q])]);
        const double zp = 1.0 / layer.inv_z[p], zq = 1.0 / layer.inv_z[q];
        edge = cosine < cos_crease || (zq - zp > kDepthJump * zp);
      }
      if (edge) marks[p] = 1;
    }
  }
}

// Scratch memory kept between calls on a thread: fresh multi-megabyte buffers per frame would cost
// more in page faults than the drawing itself. Contents never carry over (layers are cleared).
struct Workspace {
  Layer opaque, layer;
  std::vector<std::uint8_t> marks;
  std::vector<float> nearest;
  std::vector<PreparedItem> prepared;
  void fit(std::size_t pixels, std::size_t items) {
    if (layer.inv_z.size() != pixels) {
      layer.reset(pixels);
      marks.assign(pixels, 0);
    }
    if (prepared.size() < items) prepared.resize(items);
  }
};

Workspace& workspace() {
  thread_local Workspace ws;
  return ws;
}

}  // namespace

RenderResult renderOverlay(const ColorImage& background, const Camera& camera,
                           const std::vector<OverlayItem>& items, const RenderOptions& options) {
  RenderResult result;
  renderOverlay(background, camera, items, result, options);
  return result;
}

void renderOverlay(const ColorImage& background, const Camera& camera,
                   const std::vector<OverlayItem>& items, RenderResult& result,
                   const RenderOptions& options) {
  if (background.empty() ||
      background.bgr.size() != static_cast<std::size_t>(background.width) * background.height * 3)
    throw std::invalid_argument("renderOverlay: background image has inconsistent size " +
                                std::to_string(background.width) + "x" +
                                std::to_string(background.height));
  for (std::size_t i = 0; i < items.size(); ++i) {
    if (!items[i].mesh)
      throw std::invalid_argument("renderOverlay: item " + std::to_string(i) + " has no mesh");
    if (!(items[i].alpha >= 0 && items[i].alpha <= 1))
      throw std::invalid_argument("renderOverlay: item " + std::to_string(i) + " has alpha " +
                                  std::to_string(items[i].alpha) + " outside [0, 1]");
    if (!items[i].world_T_mesh.matrix().allFinite())
      throw std::invalid_argument("renderOverlay: item " + std::to_string(i) +
                                  " has a non-finite pose");
    const modeling::Mesh& mesh = *items[i].mesh;
    if (const std::string problem = modeling::meshDataProblem(mesh); !problem.empty())
      throw std::invalid_argument("renderOverlay: item " + std::to_string(i) + ": " + problem);
  }
  if (camera.width > 0 && (camera.width != background.width || camera.height != background.height))
    throw std::invalid_argument("renderOverlay: the camera is calibrated for " +
                                std::to_string(camera.width) + "x" + std::to_string(camera.height) +
                                " but the image is " + std::to_string(background.width) + "x" +
                                std::to_string(background.height));
  if (!(options.near > 0))
    throw std::invalid_argument("renderOverlay: the near plane must be in front of the camera");

  const int width = background.width, height = background.height;
  const std::size_t n = static_cast<std::size_t>(width) * height;
  Workspace& ws = workspace();
  ws.fit(n, items.size());
  result.image = background;
  const Renderer renderer(camera, options, width, height);
  const Eigen::Isometry3d camera_T_world = camera.cameraTWorld();
  const double cos_crease = std::cos(options.crease_degrees * M_PI / 180.0);

  std::vector<PreparedItem>& prepared = ws.prepared;
  std::vector<const PreparedItem*> prepared_ptr(items.size());
  for (std::size_t i = 0; i < items.size(); ++i) {
    if (items[i].alpha > 0) renderer.prepare(items[i], camera_T_world, prepared[i]);
    prepared_ptr[i] = &prepared[i];
  }

  // Opaque items share one z-buffer.
  Layer& opaque = ws.opaque;
  opaque.reset(n);
  Box opaque_box{width, height, -1, -1};
  for (std::size_t i = 0; i < items.size(); ++i) {
    if (items[i].alpha < 1) continue;
    const int id = static_cast<int>(i);
    renderer.drawItem(*items[i].mesh, prepared[i], opaque_box,
                      [&](int x, int y, float w, int face) {
                        const std::size_t p = static_cast<std::size_t>(y) * width + x;
                        if (!(w > opaque.inv_z[p])) return;
                        opaque.inv_z[p] = w;
                        opaque.item[p] = id;
                        opaque.face[p] = face;
                      });
  }
  // Colour once per pixel after the depth test has settled (overdraw costs no shading).
  for (int y = opaque_box.y0; y <= opaque_box.y1; ++y)
    for (int x = opaque_box.x0; x <= opaque_box.x1; ++x) {
      const std::size_t p = static_cast<std::size_t>(y) * width + x;
      if (opaque.item[p] < 0) continue;
      const auto& bgr = prepared[static_cast<std::size_t>(opaque.item[p])]
                            .shaded[static_cast<std::size_t>(opaque.face[p])];
      std::copy(bgr.begin(), bgr.end(), result.image.pixel(x, y));
    }
  std::vector<std::uint8_t>& marks = ws.marks;  // all zero between uses
  if (opaque_box.x0 <= opaque_box.x1) {
    markOutlines(opaque, prepared_ptr, items, cos_crease, opaque_box, width, height, marks);
    for (int y = opaque_box.y0; y <= opaque_box.y1; ++y)
      for (int x = opaque_box.x0; x <= opaque_box.x1; ++x) {
        const std::size_t p = static_cast<std::size_t>(y) * width + x;
        if (!marks[p]) continue;
        marks[p] = 0;
        writeShaded(result.image.pixel(x, y),
                    items[static_cast<std::size_t>(opaque.item[p])].colour,
                    static_cast<float>(options.outline_darkness));
      }
  }
  std::vector<float>& nearest = ws.nearest;
  nearest.assign(opaque.inv_z.begin(), opaque.inv_z.end());
  result.item.assign(opaque.item.begin(), opaque.item.end());

  // Transparent items, farthest first, each as its own nearest surface over what is behind it.
  std::vector<std::size_t> order;
  for (std::size_t i = 0; i < items.size(); ++i)
    if (items[i].alpha > 0 && items[i].alpha < 1) order.push_back(i);
  std::stable_sort(order.begin(), order.end(), [&](std::size_t a, std::size_t b) {
    return prepared[a].centre_z > prepared[b].centre_z;
  });
  Layer& layer = ws.layer;  // empty between uses: each item clears what it drew
  for (std::size_t i : order) {
    const int id = static_cast<int>(i);
    Box box{width, height, -1, -1};
    renderer.drawItem(*items[i].mesh, prepared[i], box, [&](int x, int y, float w, int face) {
      const std::size_t p = static_cast<std::size_t>(y) * width + x;
      if (!(w > layer.inv_z[p]) || !(w > opaque.inv_z[p])) return;
      layer.inv_z[p] = w;
      layer.item[p] = id;
      layer.face[p] = face;
    });
    if (box.x0 > box.x1) continue;
    if (items[i].outline)
      markOutlines(layer, prepared_ptr, items, cos_crease, box, width, height, marks);
    const double alpha = items[i].alpha;
    const Rgb colour = items[i].colour;
    const Rgb dark{scaled(colour.r, options.outline_darkness),
                   scaled(colour.g, options.outline_darkness),
                   scaled(colour.b, options.outline_darkness)};
    for (int y = box.y0; y <= box.y1; ++y) {
      for (int x = box.x0; x <= box.x1; ++x) {
        const std::size_t p = static_cast<std::size_t>(y) * width + x;
        if (layer.item[p] < 0) continue;
        std::uint8_t* bgr = result.image.pixel(x, y);
        if (marks[p]) {
          writeShaded(bgr, dark, 1.0f);
        } else {
          const float s = prepared[i].intensity[static_cast<std::size_t>(layer.face[p])];
          const double shaded[3] = {colour.b * s, colour.g * s, colour.r * s};
          for (int c = 0; c < 3; ++c)
            bgr[c] = static_cast<std::uint8_t>(std::clamp(
                (1 - alpha) * bgr[c] + alpha * std::min(shaded[c], 255.0) + 0.5, 0.0, 255.0));
        }
        if (layer.inv_z[p] > nearest[p]) {
          nearest[p] = layer.inv_z[p];
          result.item[p] = id;
        }
        marks[p] = 0;
        layer.inv_z[p] = 0;
        layer.item[p] = -1;
        layer.face[p] = -1;
      }
    }
  }

  result.depth.resize(n);
  for (std::size_t p = 0; p < n; ++p)
    result.depth[p] = nearest[p] > 0 ? 1.0f / nearest[p] : std::numeric_limits<float>::infinity();
}

}  // namespace srps::perception
