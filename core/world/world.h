#pragma once
// The world a scenario describes, as plain data (metres, radians): the room, its walls and
// furniture, and the object types that may stand in it (docs/scenario-format.md, "world" and
// "object_types"). Where objects stand is not here: that is a constellation (core/scenario).

#include <Eigen/Core>
#include <Eigen/Geometry>
#include <optional>
#include <string>
#include <vector>

#include "core/geometry/pose.h"

namespace asr {

struct Rgba {
  float r = 0.7f, g = 0.7f, b = 0.7f, a = 1.0f;  // linear, each in [0, 1]
};

// ---- world ----------------------------------------------------------------------------------

// An extra wall segment on the floor plan, from `from` to `to` (metres, world xy).
struct WallSegment {
  Eigen::Vector2d from = Eigen::Vector2d::Zero();
  Eigen::Vector2d to = Eigen::Vector2d::Zero();
  double thickness = 0.1;
  double height = 2.5;
};

// Rack: an open frame of thin bars (a dish rack) holding objects above the surface it stands on;
// it supports nothing itself.
enum class FurnitureKind { Box, Table, Shelf, Rack, Mesh };

// One piece of furniture. X_WF places its frame: origin at the centre of its footprint on the
// floor (a rack's: on the surface it stands on), z up. `size` is its bounding box (x, y, z),
// metres.
struct Furniture {
  std::string name;
  FurnitureKind kind = FurnitureKind::Box;
  Pose3 X_WF = Pose3::Identity();
  Eigen::Vector3d size = Eigen::Vector3d::Ones();
  std::vector<double> shelf_levels;  // Shelf only: board heights above the floor, metres
  std::string mesh_path;             // Mesh only: absolute path, resolved against the file
  Rgba color;
};

struct World {
  Eigen::Vector3d room_size = Eigen::Vector3d(10, 10, 2.5);  // room spans [0, x] x [0, y] x [0, z]
  bool boundary_walls = true;                                // walls along the room's four sides
  double wall_thickness = 0.1;
  std::vector<WallSegment> walls;  // extra walls inside the room
  std::vector<Furniture> furniture;
  // Objects may overlap each other (not furniture or walls) in the geometry checks: recorded
  // objects' bounding boxes overlap where the real shapes do not (docs/recordings.md).
  bool objects_may_overlap = false;
};

// ---- object types ---------------------------------------------------------------------------

struct ObjectType {
  std::string name;
  std::string mesh_path;  // absolute path; empty: a box of `size` or `box`
  Rgba color;
  // Extents of the bounding box in the object frame, m. Without `box`, the box stands on the
  // origin (origin at the centre of its bottom face); with `box`, these are box->sizes().
  Eigen::Vector3d size = Eigen::Vector3d::Constant(0.1);
  // The bounding box given by its corners in the object frame, m: for objects whose origin is
  // not at their base (the original's objects have it inside them, docs/recordings.md).
  std::optional<Eigen::AlignedBox3d> box;
  std::vector<Eigen::Vector3d> lines_of_sight;  // unit vectors in the object frame (Sec. VI-B)
  double detection_runtime_s = 3.0;             // recogniser runtime per search of this type

  // The bounding box in the object frame: `box`, or `size` standing on the origin.
  Eigen::AlignedBox3d boxO() const;
};

}  // namespace asr
