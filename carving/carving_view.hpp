#pragma once

#include "modeling/error.hpp"
#include "perception/camera.hpp"
#include "perception/silhouette.hpp"

#include <vector>

namespace srps::carving {

// Inconsistent carving input: no views, a mask that does not match its camera, a working volume
// that is empty or too large for the octree's key range.
class CarvingError : public Error {
 public:
  using Error::Error;
};

// A camera with its silhouette (same size as the camera's image).
struct CarvingView {
  perception::Camera camera;
  perception::Mask silhouette;
};

// Throws CarvingError unless there is a view and every silhouette is a full mask of its camera's
// image size, naming the first view that is not.
void checkCarvingViews(const std::vector<CarvingView>& views);

}  // namespace srps::carving
