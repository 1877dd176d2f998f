#pragma once
// Normalisation of rotationally symmetric objects (cups, plates) before learning or recognition
// (docs/original-system.md, Rotation-invariant objects). Such objects are symmetric about their own
// Y axis, so their spin about Y is not observable; votes stay consistent only if every observation
// fixes it the same way.

#include <vector>

#include "core/geometry/pose.h"
#include "core/ism/ism_model.h"

namespace asr::ism {

// The pose X_WO with its spin about its own Y axis replaced by a canonical one: the Y axis (and
// the position) stay unchanged, and the X axis is the one that coincides with the X axis of the
// reference frame X_WR once the object's Y axis is turned onto the reference Y axis along the
// shortest arc. X_WR is the map frame (identity) or the pose of a chosen reference object.
// The recorded story_1 data already holds normalised poses (map frame), so importers do not
// apply this; simulated observations of symmetric objects must.
Pose3 normalizeRotationInvariant(const Pose3& X_WO, const Pose3& X_WR = Pose3::Identity());

// The same, in the map frame, for every observation (or every pose of every track) whose type
// index is in `types`; the others are left as they are. Idempotent up to rounding.
void normalizeRotationInvariant(std::vector<Observation>& objects, const std::vector<int>& types);
void normalizeRotationInvariant(Demonstration& demo, const std::vector<int>& types);

}  // namespace asr::ism
