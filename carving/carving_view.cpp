#include "carving/carving_view.hpp"

#include <string>

namespace srps::carving {

void checkCarvingViews(const std::vector<CarvingView>& views) {
  if (views.empty()) throw CarvingError("carving needs at least one view");
  for (std::size_t v = 0; v < views.size(); ++v) {
    const auto& view = views[v];
    if (view.silhouette.empty() ||
        view.silhouette.pixels.size() !=
            static_cast<std::size_t>(view.silhouette.width) * view.silhouette.height)
      throw CarvingError("view " + std::to_string(v) + ": empty or inconsistent silhouette mask");
    if (view.camera.width != view.silhouette.width || view.camera.height != view.silhouette.height)
      throw CarvingError("view " + std::to_string(v) + ": the silhouette is " +
                         std::to_string(view.silhouette.width) + "x" +
                         std::to_string(view.silhouette.height) + " but the camera is " +
                         std::to_string(view.camera.width) + "x" +
                         std::to_string(view.camera.height));
  }
}

}  // namespace srps::carving
