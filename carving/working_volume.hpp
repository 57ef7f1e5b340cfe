#pragma once

#include "carving/carving_view.hpp"
#include "modeling/geometry/mesh.hpp"

#include <vector>

namespace srps::carving {

// The working volume found from the views themselves: the bounding box of the intersection of the
// viewing cones of the silhouettes' bounding rectangles, over the views whose silhouette does not
// touch the image border (only those cones certainly contain the whole object). Computed by a few
// rounds of a coarse conservative test, each in the previous round's box: a cell is dropped when it
// lies wholly outside one of a cone's half-spaces (in front of the camera, inside each edge of the
// rectangle grown by a pixel). The result is enlarged by one coarse cell. Throws CarvingError when
// fewer than two views qualify.
modeling::AlignedBox workingVolumeFromViews(const std::vector<CarvingView>& views);

}  // namespace srps::carving
