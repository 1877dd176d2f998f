#pragma once
// Inside sim/physics only: conversions between Eigen (double) and Bullet (btScalar) types.

#include <btBulletCollisionCommon.h>

#include <Eigen/Core>
#include <Eigen/Geometry>

#include "core/geometry/pose.h"

namespace asr::sim {

inline btVector3 toBt(const Eigen::Vector3d& v) {
  return btVector3(btScalar(v.x()), btScalar(v.y()), btScalar(v.z()));
}

inline Eigen::Vector3d fromBt(const btVector3& v) { return Eigen::Vector3d(v.x(), v.y(), v.z()); }

inline Pose3 fromBt(const btTransform& t) {
  const btQuaternion q = t.getRotation();
  Pose3 X = Pose3::Identity();
  X.linear() = Eigen::Quaterniond(q.w(), q.x(), q.y(), q.z()).normalized().toRotationMatrix();
  X.translation() = fromBt(t.getOrigin());
  return X;
}

inline btTransform toBt(const Pose3& X) {
  const Eigen::Quaterniond q(X.rotation());
  btTransform t;
  t.setOrigin(toBt(X.translation()));
  t.setRotation(btQuaternion(btScalar(q.x()), btScalar(q.y()), btScalar(q.z()), btScalar(q.w())));
  return t;
}

}  // namespace asr::sim
