#pragma once
// Predictions where objects can be (docs/asr-loop.md, "Predictions on support surfaces"). Objects
// stand on support surfaces; a predicted pose hanging in the air between tables, or sunk into a
// table or a shelf board, cannot be an object, and a cloud of such poses draws views at empty
// floor. Only the map is used, as by the uninformed search: the support surfaces of the world's
// furniture (core/world/support_surfaces.h) and the floor map. Each pose's origin (the bottom of
// its object's box) is placed:
//  - over one or more support surfaces: onto the one nearest in height (x, y kept);
//  - over free floor (nothing there to stand on): onto the nearest point of the nearest surface
//    (at least `inset` inside its edge), when that is at most `max_shift` away horizontally;
//    otherwise the pose is dropped, as it is outside the room;
//  - over anything else (mesh furniture, walls, whose tops core does not know): unchanged.
// Turned poses keep their orientation.

#include <functional>
#include <optional>
#include <vector>

#include <Eigen/Geometry>

#include "core/asr/prediction.h"
#include "core/geometry/occupancy_grid.h"
#include "core/world/support_surfaces.h"

namespace asr {

struct SupportPlacement {
  int lifted = 0;   // moved in height onto a surface under them
  int shifted = 0;  // moved from over free floor onto a nearby surface
  int dropped = 0;  // over free floor with no surface near, or outside the map
};

// The box of a prediction's type when it is given as `box` (ObjectType::box), else nothing.
using PredictionBox =
    std::function<std::optional<Eigen::AlignedBox3d>(const Prediction& prediction)>;

// Places `predictions` as above, removing the dropped ones (the order of the rest is kept). With
// `box_of`, a prediction of a `box` type stands by its box's lowest point in the world (under
// its box's centre) instead of its origin, and moves by the same offset. Throws
// std::invalid_argument for a negative or non-finite max_shift or inset.
SupportPlacement placeOnSupport(std::vector<Prediction>& predictions,
                                const std::vector<SupportSurface>& surfaces,
                                const OccupancyGrid& floor, double max_shift, double inset = 0.05,
                                const PredictionBox& box_of = nullptr);

}  // namespace asr
