#pragma once
// The solid parts of the static world as oriented boxes: room walls and the parts of box, table
// and shelf furniture (mesh furniture is solid through its mesh instead). One definition shared
// by the physics world (collision shapes) and the renderer, so what is drawn is what collides.

#include <string>
#include <vector>

#include "core/geometry/oriented_box.h"
#include "core/world/world.h"

namespace asr {

// The side of a rack's square bars, m.
constexpr double kRackBar = 0.01;

struct SolidPart {
  std::string owner;  // furniture or wall name
  OrientedBox box;
  Rgba color;
};

// Table: a top slab of 4 cm and four legs of 5 cm square, inset by 5 cm. Shelf: two side walls and
// a back of 2 cm, a board of 2 cm at every level and a top. Rack: its twelve edges as bars of
// 1 cm square inside its box. Box: the box itself.
std::vector<SolidPart> furnitureParts(const Furniture& furniture);

// The room's boundary walls (if enabled) and its extra wall segments.
std::vector<SolidPart> wallParts(const World& world);

// Everything static except mesh furniture.
std::vector<SolidPart> staticSolidParts(const World& world);

}  // namespace asr
