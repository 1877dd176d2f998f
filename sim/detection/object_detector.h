#pragma once
// The simulated object detector's visibility rule (docs/simulator.md, "Detection";
// docs/original-system.md, Simulated detection, with its inconsistencies resolved). One camera sees
// an object when
//  1. all 8 corners of the object's bounding box are inside that camera's frustum (which
//     includes ncp <= depth <= fcp), or the share detection.min_inside_fraction of them,
//  2. it is seen from a favourable side: the angle between the line of sight from the object's
//     centre to the camera and one of its type's lines of sight (rotated into the world) is at
//     most the favourable angle (types without lines of sight are seen from everywhere), and
//  3. it is not occluded: of `occlusion_points` test points of the object, at least
//     `min_visible_fraction` are reached by a Bullet ray from the camera without hitting
//     anything but the object itself.
// The stereo mode then combines the cameras: both (default, the same intersection the NBV
// rating uses), either, left or right. Noise-free truth: sim/detection/detection_noise.h adds
// the errors.

#include <array>
#include <string>
#include <vector>

#include <Eigen/Core>

#include "core/robot/kinematics.h"
#include "core/scenario/scenario.h"
#include "sim/assets/mesh_loader.h"
#include "sim/physics/collision_world.h"

namespace asr::sim {

// Why an object is (not) seen; for a pair the reason of the first camera that fails.
enum class Visibility { Visible, OutsideFrustum, TooNear, TooFar, Unfavourable, Occluded };
const char* toString(Visibility v);

// A true object with what the detector tests, in its object frame O.
struct DetectableObject {
  const PlacedObject* placed = nullptr;
  const ObjectType* type = nullptr;
  std::string owner;  // "type/id", the collision world's name of the body
  int body = -1;      // its CollisionWorld::objectIndex
  std::array<Eigen::Vector3d, 8> corners_O;
  Eigen::Vector3d centre_O = Eigen::Vector3d::Zero();  // of the bounding box
  std::vector<Eigen::Vector3d> samples_O;              // occlusion test points
  // With world.objects_may_overlap: the objects (objectIndex) whose boxes overlap this one's.
  // They do not occlude it: where boxes overlap they are not the objects' shapes.
  std::vector<int> overlapping;
};

class ObjectDetector {
 public:
  // Keeps references to `constellation`, `scenario` and `world`: they must outlive it. Throws
  // std::invalid_argument for bad detection parameters or an unknown object type.
  ObjectDetector(const Scenario& scenario, const Constellation& constellation,
                 const CollisionWorld& world, MeshLibrary& meshes);

  const std::vector<DetectableObject>& objects() const { return objects_; }

  // One camera (pose X_WC, camera convention) and one object.
  Visibility visibilityFrom(const Pose3& X_WC, const DetectableObject& object) const;
  // The stereo pair under the scenario's frustum mode.
  Visibility visibility(const CameraPoses& cameras, const DetectableObject& object) const;
  // Indices into objects() of the visible objects whose type is in `types`, in scenario order.
  std::vector<std::size_t> visibleObjects(const CameraPoses& cameras,
                                          const std::vector<std::string>& types) const;

 private:
  Visibility frustumTest(const Pose3& X_WC, const Pose3& X_WO, const DetectableObject& o) const;

  const CollisionWorld& world_;
  FrustumParams frustum_;
  DetectionSimParams params_;
  std::vector<DetectableObject> objects_;
};

}  // namespace asr::sim
