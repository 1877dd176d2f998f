#include "sim/physics/collision_world.h"

#include <BulletCollision/NarrowPhaseCollision/btRaycastCallback.h>
#include <btBulletCollisionCommon.h>

#include <algorithm>
#include <cmath>
#include <map>
#include <stdexcept>

#include "sim/physics/bullet_convert.h"
#include "sim/physics/bullet_shapes.h"

namespace asr::sim {
namespace {

enum class BodyKind { Static, Object, Probe };

struct Body {
  std::string owner;
  BodyKind kind;
};

// Collects the deepest contact per pair of bodies, ignoring pairs the filter rejects.
struct DeepestContacts : btCollisionWorld::ContactResultCallback {
  std::map<std::pair<const btCollisionObject*, const btCollisionObject*>, double> depth;
  btScalar addSingleResult(btManifoldPoint& cp, const btCollisionObjectWrapper* a, int, int,
                           const btCollisionObjectWrapper* b, int, int) override {
    const double d = -cp.getDistance();
    auto key = std::make_pair(a->getCollisionObject(), b->getCollisionObject());
    if (key.first > key.second) std::swap(key.first, key.second);
    auto& slot = depth[key];
    slot = std::max(slot, d);
    return 0;
  }
};

// Stops at the first hit; used for the shapes tested by Bullet's own ray test.
struct AnyHit : btCollisionWorld::RayResultCallback {
  btScalar addSingleResult(btCollisionWorld::LocalRayResult& r, bool) override {
    m_collisionObject = r.m_collisionObject;
    m_closestHitFraction = 0;
    return 0;
  }
};

// Whether the segment a -> b (in the box's frame) meets the box [-h, h] (slab test).
bool segmentMeetsBox(const btVector3& a, const btVector3& b, const btVector3& h) {
  double enter = 0, leave = 1;
  for (int i = 0; i < 3; ++i) {
    const double d = b[i] - a[i];
    if (std::abs(d) < 1e-12) {
      if (std::abs(a[i]) > h[i]) return false;
      continue;
    }
    double t0 = (-h[i] - a[i]) / d, t1 = (h[i] - a[i]) / d;
    if (t0 > t1) std::swap(t0, t1);
    enter = std::max(enter, t0);
    leave = std::min(leave, t1);
    if (enter > leave) return false;
  }
  return true;
}

// Visits the bodies whose bounds the segment crosses and tests each exactly: boxes and planes
// in closed form, every other shape (hulls, triangle meshes) with Bullet's GJK ray test.
struct SegmentTester : btBroadphaseRayCallback {
  btVector3 from, to;
  btTransform from_t, to_t;
  const btCollisionObject* ignored = nullptr;
  std::vector<const btCollisionObject*> also_ignored;
  bool hit = false;

  SegmentTester(const btVector3& a, const btVector3& b) : from(a), to(b) {
    from_t.setIdentity();
    from_t.setOrigin(a);
    to_t.setIdentity();
    to_t.setOrigin(b);
    btVector3 dir = b - a;
    dir.normalize();
    for (int i = 0; i < 3; ++i) {
      m_rayDirectionInverse[i] = dir[i] == 0 ? btScalar(BT_LARGE_FLOAT) : 1 / dir[i];
      m_signs[i] = m_rayDirectionInverse[i] < 0;
    }
    m_lambda_max = dir.dot(b - a);
  }

  bool process(const btBroadphaseProxy* proxy) override {
    if (hit) return false;
    auto* object = static_cast<btCollisionObject*>(proxy->m_clientObject);
    if (object == ignored) return true;
    for (const btCollisionObject* o : also_ignored)
      if (object == o) return true;
    const btCollisionShape* shape = object->getCollisionShape();
    const btTransform& X = object->getWorldTransform();
    switch (shape->getShapeType()) {
      case BOX_SHAPE_PROXYTYPE: {
        const btTransform inv = X.inverse();
        hit = segmentMeetsBox(inv * from, inv * to,
                              static_cast<const btBoxShape*>(shape)->getHalfExtentsWithMargin());
        break;
      }
      case STATIC_PLANE_PROXYTYPE: {
        const auto* plane = static_cast<const btStaticPlaneShape*>(shape);
        const btVector3 n = X.getBasis() * plane->getPlaneNormal();
        const btScalar c = plane->getPlaneConstant() + n.dot(X.getOrigin());
        hit = std::min(n.dot(from), n.dot(to)) <= c;  // the solid side is below the plane
        break;
      }
      default: {
        AnyHit cb;
        cb.m_flags |= btTriangleRaycastCallback::kF_UseGjkConvexCastRaytest;  // exact
        btCollisionWorld::rayTestSingle(from_t, to_t, object, shape, X, cb);
        hit = cb.hasHit();
      }
    }
    return !hit;
  }
};

}  // namespace

struct CollisionWorld::Impl {
  // Declared first, so destroyed last: the bodies below reference its shapes.
  std::shared_ptr<const WorldShapes> shapes;

  btDefaultCollisionConfiguration config;
  btCollisionDispatcher dispatcher{&config};
  btDbvtBroadphase broadphase;
  btCollisionWorld world{&dispatcher, &broadphase, &config};

  std::vector<std::unique_ptr<btCollisionObject>> objects;
  std::vector<std::unique_ptr<Body>> bodies;
  int static_count = 0, object_count = 0;
  std::vector<const btCollisionObject*> object_bodies;  // the objects, in constellation order

  ~Impl() {
    for (auto& o : objects) world.removeCollisionObject(o.get());
  }

  // Bullet's API takes shapes as non-const; its queries only read them.
  void add(btCollisionShape* shape, const btTransform& X, std::string owner, BodyKind kind) {
    auto object = std::make_unique<btCollisionObject>();
    object->setCollisionShape(shape);
    object->setWorldTransform(X);
    auto body = std::make_unique<Body>(Body{std::move(owner), kind});
    object->setUserPointer(body.get());
    world.addCollisionObject(object.get());
    objects.push_back(std::move(object));
    bodies.push_back(std::move(body));
    (kind == BodyKind::Object ? object_count : static_count)++;
    if (kind == BodyKind::Object) object_bodies.push_back(objects.back().get());
  }

  const Body& body(const btCollisionObject* o) const {
    return *static_cast<const Body*>(o->getUserPointer());
  }
};

CollisionWorld::CollisionWorld(const Scenario& scenario, const Constellation& constellation,
                               MeshLibrary& meshes)
    : CollisionWorld(std::make_shared<const WorldShapes>(scenario, constellation, meshes),
                     constellation) {}

CollisionWorld::CollisionWorld(std::shared_ptr<const WorldShapes> shapes,
                               const Constellation& constellation)
    : impl_(std::make_unique<Impl>()) {
  auto& I = *impl_;
  if (!shapes) throw std::invalid_argument("CollisionWorld: no shapes");
  I.shapes = std::move(shapes);
  const BulletShapes& S = I.shapes->bullet();
  for (const auto& body : S.statics)
    I.add(body.shape.get(), body.X_WS, body.owner, BodyKind::Static);
  for (const auto& placed : constellation.objects) {
    const auto type = S.types.find(placed.type);
    if (type == S.types.end())
      throw std::invalid_argument("unknown object type '" + placed.type + "'");
    const Eigen::Vector3d& c = type->second.centre_O;
    const Pose3 X_WS = c.isZero(0) ? placed.X_WO : placed.X_WO * Eigen::Translation3d(c);
    I.add(type->second.shape.get(), toBt(X_WS), placed.type + "/" + placed.id, BodyKind::Object);
  }
  I.world.updateAabbs();
}

CollisionWorld::~CollisionWorld() = default;

int CollisionWorld::staticBodyCount() const { return impl_->static_count; }
int CollisionWorld::objectCount() const { return impl_->object_count; }

std::optional<RayHit> CollisionWorld::castRay(const Eigen::Vector3d& from_W,
                                              const Eigen::Vector3d& to_W) const {
  const btVector3 from = toBt(from_W), to = toBt(to_W);
  btCollisionWorld::ClosestRayResultCallback cb(from, to);
  // The default subsimplex cast stops a few millimetres short of convex hulls; GJK is exact.
  cb.m_flags |= btTriangleRaycastCallback::kF_UseGjkConvexCastRaytest;
  impl_->world.rayTest(from, to, cb);
  if (!cb.hasHit()) return std::nullopt;
  RayHit hit;
  hit.point_W = fromBt(cb.m_hitPointWorld);
  hit.normal_W = fromBt(cb.m_hitNormalWorld).normalized();
  hit.fraction = cb.m_closestHitFraction;
  hit.owner = impl_->body(cb.m_collisionObject).owner;
  return hit;
}

int CollisionWorld::objectIndex(const std::string& owner) const {
  const auto& bodies = impl_->object_bodies;
  for (std::size_t i = 0; i < bodies.size(); ++i)
    if (impl_->body(bodies[i]).owner == owner) return static_cast<int>(i);
  return -1;
}

bool CollisionWorld::segmentBlocked(const Eigen::Vector3d& from_W, const Eigen::Vector3d& to_W,
                                    int except_object, const std::vector<int>& also_except) const {
  SegmentTester tester(toBt(from_W), toBt(to_W));
  const int n = static_cast<int>(impl_->object_bodies.size());
  if (except_object >= 0 && except_object < n) tester.ignored = impl_->object_bodies[except_object];
  for (const int i : also_except)
    if (i >= 0 && i < n) tester.also_ignored.push_back(impl_->object_bodies[i]);
  impl_->broadphase.rayTest(tester.from, tester.to, tester);
  return tester.hit;
}

bool CollisionWorld::cylinderCollides(double x, double y, double radius, double height,
                                      double tolerance) const {
  constexpr double kFloorClearance = 0.02;
  const double h = std::max(height - kFloorClearance, 1e-3);
  btCylinderShapeZ cylinder{btVector3(btScalar(radius), btScalar(radius), btScalar(h / 2))};
  btCollisionObject probe;
  probe.setCollisionShape(&cylinder);
  probe.setWorldTransform(toBt(Pose3(Eigen::Translation3d(x, y, kFloorClearance + h / 2))));
  DeepestContacts contacts;
  impl_->world.contactTest(&probe, contacts);
  for (const auto& [pair, depth] : contacts.depth)
    if (depth > tolerance) return true;
  return false;
}

bool CollisionWorld::boxCollides(const Eigen::Vector3d& lo, const Eigen::Vector3d& hi,
                                 double tolerance) const {
  btBoxShape box{toBt((hi - lo) / 2)};
  box.setMargin(0.0f);  // the probe is exactly the box
  btCollisionObject probe;
  probe.setCollisionShape(&box);
  probe.setWorldTransform(toBt(Pose3(Eigen::Translation3d((lo + hi) / 2))));
  DeepestContacts contacts;
  impl_->world.contactTest(&probe, contacts);
  for (const auto& [pair, depth] : contacts.depth)
    if (depth > tolerance) return true;
  return false;
}

Eigen::AlignedBox3d CollisionWorld::objectReach(int index) const {
  const auto* proxy =
      static_cast<const btDbvtProxy*>(impl_->object_bodies.at(index)->getBroadphaseHandle());
  const btDbvtVolume& v = proxy->leaf->volume;
  return Eigen::AlignedBox3d(fromBt(v.Mins()), fromBt(v.Maxs()));
}

std::vector<Penetration> CollisionWorld::objectPenetrations(double tolerance,
                                                            bool object_pairs) const {
  auto& I = *impl_;
  DeepestContacts contacts;
  for (const auto& o : I.objects)
    if (I.body(o.get()).kind == BodyKind::Object) I.world.contactTest(o.get(), contacts);
  std::vector<Penetration> out;
  for (const auto& [pair, depth] : contacts.depth) {
    if (depth <= tolerance) continue;
    const Body* a = &I.body(pair.first);
    const Body* b = &I.body(pair.second);
    if (!object_pairs && a->kind == BodyKind::Object && b->kind == BodyKind::Object) continue;
    if (b->owner < a->owner) std::swap(a, b);  // name order, not address order
    if (a->owner == "floor" || b->owner == "floor") {
      // Resting on the floor is fine; sinking into it is not.
      if (depth <= 2 * tolerance) continue;
    }
    out.push_back({a->owner, b->owner, depth});
  }
  std::sort(out.begin(), out.end(), [](const Penetration& p, const Penetration& q) {
    return std::tie(p.a, p.b) < std::tie(q.a, q.b);
  });
  return out;
}

}  // namespace asr::sim
