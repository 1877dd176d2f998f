#pragma once
// The drop family's placements (docs/evaluation.md, "Families", drop): a share of the
// constellation's objects dropped with Bullet (sim/physics/drop_world.h) from random poses above
// random furniture tops and kept where they come to rest upright on furniture. The tops are found
// by rays cast down onto the furniture's collision geometry, so that these placements share no
// code with the support surfaces the searches look at. Whether every dropped object is visible
// from some free pose is tested by the caller on the variant's world (variant_runs.cpp).

#include <random>
#include <string>
#include <vector>

#include <Eigen/Core>

#include "core/geometry/angles.h"
#include "core/scenario/scenario.h"
#include "sim/robot/static_world.h"

namespace asr::sim {

constexpr double kDropTiltRad = degToRad(10.0);         // a drop starts tilted by up to this
constexpr double kUprightToleranceRad = degToRad(5.0);  // at rest, its up axis this near vertical
constexpr double kTopNormalRad = degToRad(10.0);        // a top's face at most this from level
constexpr double kMinLift = 0.01, kMaxLift = 0.05;      // m, the drop's height above the top

struct DroppedObjects {
  std::vector<PlacedObject> objects;  // in the constellation's order; empty when `failure` is set
  std::vector<int> dropped;           // indices into `objects` of those dropped, in drop order
  std::string note;                   // "dropped: cup/1 on table_a, ...", for runs.jsonl
  std::string failure;                // why no placement was found
};

// The object's up axis: the axis of its frame nearest the world's vertical as it stands in `o`
// (+z for this project's objects, -y for the original's), signed to point up.
Eigen::Vector3d upAxis(const PlacedObject& o);

// The objects of `c` with droppedCount(share, n) of them, chosen uniformly (the first ones of a
// random permutation, so that a larger share drops the same objects and more), dropped one after
// another in that order onto the furniture of `s`, every draw from `rng`. The others stand where
// `c` has them. Each drop tries up to `max_tries` times: a furniture drawn uniformly, a point
// uniform in the box around its collision shapes (up to the object's height above it), the ray
// down from it meeting a face of that furniture within kTopNormalRad of level; the object above
// that point, upright as it stood but turned by a uniform yaw and tilted by up to kDropTiltRad in
// a uniform direction, its lowest point kMinLift-kMaxLift above the face, overlapping nothing;
// kept when it came to rest within kUprightToleranceRad of upright, touching furniture and not
// the floor. Throws std::invalid_argument for an object of a type `statics` lacks.
DroppedObjects dropObjects(const Scenario& s, const Constellation& c, const StaticWorld& statics,
                           double share, std::mt19937_64& rng, int max_tries = 200);

}  // namespace asr::sim
