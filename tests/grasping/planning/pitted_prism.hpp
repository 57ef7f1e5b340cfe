#pragma once

#include "modeling/geometry/mesh.hpp"

namespace srps::grasping::test {

// A prism on an equilateral triangle (side faces' outward normals 120° apart) as tall as its side
// faces are wide, each square side face dented by an inverted square pyramid of depth
// `pit_depth` whose apex is a concave corner. z runs from 0 up; `inradius` is the distance of the
// side faces from the axis.
modeling::Mesh makePittedPrism(double inradius, double pit_depth);

// The same prism with a long horizontal slot across the middle of each side face instead of the
// pit: an elongated inverted pyramid `slot_depth` deep, its rim 80 % of the face wide and
// 2·`slot_half_height` tall, its apex a concave corner. A fingertip wider than the slot rests on
// its long sides only, pushing up, down and in but never along the slot: three such fingertips
// hold the prism by friction, not by form.
modeling::Mesh makeSlottedPrism(double inradius, double slot_depth, double slot_half_height);

}  // namespace srps::grasping::test
