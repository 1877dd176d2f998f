#pragma once
// Small recordings in the original's sqlite format (docs/recordings.md), written by the tests
// themselves through the sqlite library: recorded_patterns, recorded_sets, recorded_objects and
// recorded_poses with the original's columns.

#include <string>
#include <vector>

#include <Eigen/Geometry>

namespace asr::testing {

struct RecordedPose {
  std::string type;
  std::string id;
  Eigen::Vector3d position;
  Eigen::Quaterniond orientation = Eigen::Quaterniond::Identity();
};

struct RecordedPattern {
  std::string name;
  std::vector<std::vector<RecordedPose>> sets;  // one list of poses per recorded set
};

// Writes `patterns` to a new sqlite file at `path` (replacing it); fails the test on an error.
void writeRecording(const std::string& path, const std::vector<RecordedPattern>& patterns);

// A quaternion that turns the object's y axis to world -z (the original's objects: -y up),
// turned by `yaw` about the world vertical afterwards.
Eigen::Quaterniond minusYUp(double yaw = 0.0);

}  // namespace asr::testing
