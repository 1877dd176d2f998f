#pragma once
// Furniture inferred from where objects stand (docs/recordings.md, "How the world is inferred"):
// objects are grouped by place (their footprints closer than `place_gap`), each place's objects
// by level (a group stacks on another when its bases are above the other's tops); one level
// becomes a table (or a low block) at the level's height, several levels a shelf with a board
// at each. A table whose objects include some held well above it (their bases `held_height`
// over it) also gets a rack standing on it around the place's objects, up to the held objects'
// tops. Works on the objects' boxes in the world frame, so an object whose origin is inside
// it (the original's, docs/recordings.md) stands on its box's lowest point.

#include <vector>

#include <Eigen/Geometry>

#include "core/world/world.h"

namespace asr {

struct SupportInferenceParams {
  double place_gap = 0.3;         // m; footprints closer than this share a piece of furniture
  double stack_tolerance = 0.01;  // m; a base this far below the tops below still stacks
  double margin = 0.05;           // m; the furniture reaches this far beyond the footprints
  double clearance = 0.002;       // m; a support's top this far below its lowest base
  double floor_height = 0.02;     // m; bases below this stand on the floor: no furniture
  double table_min_height = 0.3;  // m; a lower single level is a block, not a table
  double shelf_headroom = 0.05;   // m; the shelf's top board above its highest object
  double min_footprint = 0.4;     // m; smallest table and shelf side
  // m; an object of a table's level whose base is this far above the table is held by a rack
  // (a dish rack's plates and markers): the place gets a rack around its objects.
  double held_height = 0.05;
  double rack_margin = 0.01;  // m; the rack's bars stand this far outside the objects' boxes
};

// The supports under objects whose boxes in the world frame are `boxes_W`, in the order of the
// places' first objects, named "table_1", "shelf_1", "block_1", "rack_1", ... by kind (a rack
// right after its table). A shelf opens (its
// +x, furniture_geometry.h) along the world axis that points most nearly at the centre of all
// places (towards world -y when it is the only place), where the robot can stand to look in.
std::vector<Furniture> inferSupports(const std::vector<Eigen::AlignedBox3d>& boxes_W,
                                     const SupportInferenceParams& params = {});

// The world-frame axis-aligned box around the corners of `box_O` placed at X_WO.
Eigen::AlignedBox3d worldBox(const Eigen::AlignedBox3d& box_O, const Pose3& X_WO);

}  // namespace asr
