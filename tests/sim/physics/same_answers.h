#pragma once
// Checks that two collision worlds of `constellation` answer alike, bit for bit: rays and
// segments through the room and at every object, body cylinders over the floor and the object
// penetrations (the box tests are the floor maps' business).

#include <gtest/gtest.h>

#include <random>
#include <string>

#include "core/scenario/scenario.h"
#include "sim/physics/collision_world.h"

namespace asr::sim::testing {

inline void expectSameAnswers(const CollisionWorld& a, const CollisionWorld& b,
                              const Eigen::Vector3d& room, const Constellation& constellation) {
  ASSERT_EQ(a.staticBodyCount(), b.staticBodyCount());
  ASSERT_EQ(a.objectCount(), b.objectCount());
  const auto& objects = constellation.objects;
  for (const auto& o : objects) {
    const std::string name = o.type + "/" + o.id;
    EXPECT_EQ(a.objectIndex(name), b.objectIndex(name)) << name;
  }

  std::mt19937_64 rng(7);
  std::uniform_real_distribution<double> x(0, room.x()), y(0, room.y()), z(0, room.z());
  std::uniform_real_distribution<double> low(-0.3, 0.9);
  int hits = 0, object_hits = 0;
  const int n = 1000 + 100 * static_cast<int>(objects.size());
  for (int i = 0; i < n; ++i) {
    // Every tenth segment ends just above an object's origin, the others anywhere low.
    const Eigen::Vector3d from(x(rng), y(rng), z(rng));
    Eigen::Vector3d to(x(rng), y(rng), low(rng));
    if (i % 10 == 0 && !objects.empty())
      to = objects[(i / 10) % objects.size()].X_WO * Eigen::Vector3d(0, 0, 0.02);
    const auto ra = a.castRay(from, to), rb = b.castRay(from, to);
    ASSERT_EQ(ra.has_value(), rb.has_value()) << "ray " << i;
    if (ra) {
      ++hits;
      object_hits += ra->owner.find('/') != std::string::npos;
      EXPECT_EQ(ra->owner, rb->owner) << "ray " << i;
      EXPECT_EQ(ra->fraction, rb->fraction) << "ray " << i;
      EXPECT_EQ(ra->point_W, rb->point_W) << "ray " << i;
      EXPECT_EQ(ra->normal_W, rb->normal_W) << "ray " << i;
    }
    for (int except = -1; except < a.objectCount(); ++except)
      EXPECT_EQ(a.segmentBlocked(from, to, except), b.segmentBlocked(from, to, except))
          << "segment " << i << " except " << except;
  }
  EXPECT_GT(hits, n / 3);  // the rays did meet the world
  if (!objects.empty()) {
    EXPECT_GT(object_hits, 10);
  }

  for (double px = 0.1; px < room.x(); px += 0.2)
    for (double py = 0.1; py < room.y(); py += 0.2)
      EXPECT_EQ(a.cylinderCollides(px, py, 0.3, 1.4), b.cylinderCollides(px, py, 0.3, 1.4))
          << px << ", " << py;

  const auto pa = a.objectPenetrations(0.0), pb = b.objectPenetrations(0.0);
  ASSERT_EQ(pa.size(), pb.size());
  for (std::size_t i = 0; i < pa.size(); ++i) {
    EXPECT_EQ(pa[i].a, pb[i].a);
    EXPECT_EQ(pa[i].b, pb[i].b);
    EXPECT_EQ(pa[i].depth, pb[i].depth);
  }
}

}  // namespace asr::sim::testing
