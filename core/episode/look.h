#pragma once
// One look of an episode (docs/strategies.md): what a strategy asks for (drive and turn the
// pan-tilt unit to a configuration, then detect some object types there) and what the episode
// hands back. Simulated times are seconds since the episode's start; wall times are the robot's.

#include <cstddef>
#include <optional>
#include <vector>

#include "core/episode/robot_interface.h"

namespace asr {

struct Look {
  // Where to look from; nothing: from where the robot stands (no move at all).
  std::optional<RobotConfiguration> goal;
  std::vector<TypeId> types;  // the detectors to run there, of the episode's catalogue
};

struct LookResult {
  Look look;
  RobotConfiguration before;   // the configuration the look started from
  MoveResult move;             // Reached with no distance when the look had no goal
  bool detected = false;       // the detection ran: the move reached the view
  DetectionResult detection;   // empty unless detected
  RobotConfiguration reached;  // the configuration afterwards
  CameraPoses cameras;         // the camera poses afterwards
  std::size_t path_end = 0;    // the points of the episode's path() driven by then
  double time_after_move_s = 0;
  double time_after_detection_s = 0;  // the time after the move when nothing was detected
  double move_wall_s = 0;             // wall time the robot took to move
  double detection_wall_s = 0;        // wall time the detectors took
};

}  // namespace asr
