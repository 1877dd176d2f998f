#pragma once
// The robot's hardware as plain data (metres, radians, seconds): the differential-drive base, the
// pan-tilt unit and the camera mount with its stereo pair (paper Sec. V: a configuration is
// C = (x, y, heading, pan, tilt)). Read from a scenario's `robot:` section
// (docs/scenario-format.md); kinematics, the NBV estimator and the simulated robot all take it
// from here, so each hardware value has one source.

#include <cmath>

#include <Eigen/Core>

#include "core/geometry/frustum.h"

namespace asr {

struct PanTiltUnit {
  double pan_min = -20.0 * M_PI / 180, pan_max = 20.0 * M_PI / 180;      // rad
  double tilt_min = -45.0 * M_PI / 180, tilt_max = 25.0 * M_PI / 180;    // rad
  double pan_speed = 50.0 * M_PI / 180, tilt_speed = 50.0 * M_PI / 180;  // rad/s
};

// Mount chain at pan = tilt = 0: base R -> pan/tilt axes (at `ptu_position_R`) -> camera pivot
// (at `pivot_offset_T` in the tilted frame) -> left/right camera at +-baseline/2 along y.
struct CameraMount {
  Eigen::Vector3d ptu_position_R = Eigen::Vector3d(0.0, 0.0, 1.425);  // pan/tilt axes in R, m
  Eigen::Vector3d pivot_offset_T = Eigen::Vector3d(0.0, 0.0, 0.06);   // camera pivot from axes, m
  double stereo_baseline = 0.153;                                     // m
};

// The mobile base, its pan-tilt unit and its cameras.
struct Robot {
  double radius = 0.35;            // footprint radius, m
  double wheel_base = 0.5;         // distance between the drive wheels, m
  double max_linear_speed = 0.5;   // m/s
  double max_angular_speed = 1.0;  // rad/s
  double max_linear_accel = 0.5;   // m/s^2
  double max_angular_accel = 1.5;  // rad/s^2
  PanTiltUnit ptu;
  CameraMount mount;
  FrustumParams frustum;  // per camera; paper: 30 x 20 deg, 0.4 .. 1.5 m
};

// Where a constellation puts the robot at the start of a run.
struct RobotStart {
  double x = 0.0, y = 0.0, heading = 0.0;  // m, m, rad
  double pan = 0.0, tilt = 0.0;            // rad
};

}  // namespace asr
