#pragma once

#include "modeling/geometry/mesh.hpp"

namespace srps::grasping::test {

// A prism on an equilateral triangle (side faces' outward normals 120° apart) as tall as its side
// faces are wide, each square side face dented by an inverted square pyramid of depth
// `pit_depth` whose apex is a concave corner. z runs from 0 up; `inradius` is the distance of the
// side faces from the axis.
modeling::Mesh makePittedPrism(double inradius, double pit_depth);

}  // namespace srps::grasping::test
