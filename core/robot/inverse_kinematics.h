#pragma once
// View -> robot configuration for the mount chain of core/robot/kinematics.h (paper Sec. V:
// C = (x, y, heading, pan, tilt)). Exact and closed-form, unlike the original's numeric pan
// search (docs/original-system.md, Inverse kinematics): the camera pivot position and view
// direction are kept, tilt is the view's latitude, heading + pan its azimuth; pan is chosen as
// close as the PTU allows to the azimuth relative to the current heading (so the base turns as
// little as possible), and the base position follows from the mount geometry. Roll cannot be
// realised and is rejected.

#include <optional>

#include "core/geometry/pose.h"
#include "core/robot/kinematics.h"
#include "core/robot/robot_description.h"

namespace asr {

// Height of the camera pivot above the floor for a tilt (rad): independent of x, y, heading, pan.
double pivotHeight(const CameraMount& mount, double tilt);

// The pivot pose with view direction (azimuth, tilt), no roll, at floor position (x, y) and the
// height the mount gives for that tilt: every such pose is realisable (within the tilt limits).
Pose3 reachablePivotPose(const CameraMount& mount, double x, double y, double azimuth, double tilt);

// The configuration whose forward kinematics (cameraPoses(mount, c).X_WP) equals X_WP, or
// nothing when no configuration realises it: tilt outside the PTU limits, a rolled camera, or a
// pivot height the mount cannot reach (tolerance 1e-6 m / rad). `current_heading` (rad) decides
// how the azimuth is split into heading and pan. Heading is wrapped into (-pi, pi].
std::optional<RobotConfiguration> configurationForView(const CameraMount& mount,
                                                       const PanTiltUnit& ptu, const Pose3& X_WP,
                                                       double current_heading);

}  // namespace asr
