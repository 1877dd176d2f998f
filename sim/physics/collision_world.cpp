#include "sim/physics/collision_world.h"

#include <BulletCollision/NarrowPhaseCollision/btRaycastCallback.h>
#include <btBulletCollisionCommon.h>

#include <algorithm>
#include <cmath>
#include <map>

#include "core/scenario/furniture_geometry.h"

namespace asr::sim {
namespace {

btVector3 toBt(const Eigen::Vector3d& v) {
  return btVector3(btScalar(v.x()), btScalar(v.y()), btScalar(v.z()));
}
Eigen::Vector3d fromBt(const btVector3& v) { return Eigen::Vector3d(v.x(), v.y(), v.z()); }

btTransform toBt(const Pose3& X) {
  const Eigen::Quaterniond q(X.rotation());
  btTransform t;
  t.setOrigin(toBt(X.translation()));
  t.setRotation(btQuaternion(btScalar(q.x()), btScalar(q.y()), btScalar(q.z()), btScalar(q.w())));
  return t;
}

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
  btDefaultCollisionConfiguration config;
  btCollisionDispatcher dispatcher{&config};
  btDbvtBroadphase broadphase;
  btCollisionWorld world{&dispatcher, &broadphase, &config};

  std::vector<std::unique_ptr<btCollisionShape>> shapes;
  std::vector<std::unique_ptr<btCollisionObject>> objects;
  std::vector<std::unique_ptr<Body>> bodies;
  std::vector<std::unique_ptr<btTriangleIndexVertexArray>> triangle_arrays;
  std::vector<std::vector<float>> vertex_storage;
  std::vector<std::vector<int>> index_storage;
  int static_count = 0, object_count = 0;
  std::vector<const btCollisionObject*> object_bodies;  // the objects, in constellation order

  ~Impl() {
    for (auto& o : objects) world.removeCollisionObject(o.get());
  }

  void add(std::unique_ptr<btCollisionShape> shape, const btTransform& X, std::string owner,
           BodyKind kind) {
    auto object = std::make_unique<btCollisionObject>();
    object->setCollisionShape(shape.get());
    object->setWorldTransform(X);
    auto body = std::make_unique<Body>(Body{std::move(owner), kind});
    object->setUserPointer(body.get());
    world.addCollisionObject(object.get());
    shapes.push_back(std::move(shape));
    objects.push_back(std::move(object));
    bodies.push_back(std::move(body));
    (kind == BodyKind::Object ? object_count : static_count)++;
    if (kind == BodyKind::Object) object_bodies.push_back(objects.back().get());
  }

  std::unique_ptr<btCollisionShape> triangleMeshShape(const TriangleMesh& mesh) {
    auto& v = vertex_storage.emplace_back();
    for (const auto& p : mesh.positions) v.insert(v.end(), {p.x(), p.y(), p.z()});
    auto& i = index_storage.emplace_back(mesh.indices.begin(), mesh.indices.end());
    auto array = std::make_unique<btTriangleIndexVertexArray>(
        int(mesh.triangleCount()), i.data(), 3 * int(sizeof(int)), int(mesh.positions.size()),
        v.data(), 3 * int(sizeof(float)));
    auto shape = std::make_unique<btBvhTriangleMeshShape>(array.get(), true);
    triangle_arrays.push_back(std::move(array));
    return shape;
  }

  static std::unique_ptr<btCollisionShape> convexHull(const TriangleMesh& mesh) {
    auto hull = std::make_unique<btConvexHullShape>();
    for (const auto& p : mesh.positions) hull->addPoint(btVector3(p.x(), p.y(), p.z()), false);
    hull->recalcLocalAabb();
    hull->optimizeConvexHull();
    hull->setMargin(0.001f);
    return hull;
  }

  const Body& body(const btCollisionObject* o) const {
    return *static_cast<const Body*>(o->getUserPointer());
  }
};

CollisionWorld::CollisionWorld(const Scenario& scenario, const Constellation& constellation,
                               MeshLibrary& meshes)
    : impl_(std::make_unique<Impl>()) {
  auto& I = *impl_;
  // The floor: a half space z <= 0.
  I.add(std::make_unique<btStaticPlaneShape>(btVector3(0, 0, 1), 0), btTransform::getIdentity(),
        "floor", BodyKind::Static);

  for (const auto& part : staticSolidParts(scenario.world)) {
    auto box = std::make_unique<btBoxShape>(toBt(part.box.size / 2));
    box->setMargin(0.001f);  // GJK ray casts need a non-zero margin; it lies inside the box
    I.add(std::move(box), toBt(part.box.X_WB), part.owner, BodyKind::Static);
  }
  for (const auto& f : scenario.world.furniture) {
    if (f.kind != FurnitureKind::Mesh) continue;
    I.add(I.triangleMeshShape(meshes.get(f.mesh_path)), toBt(f.X_WF), f.name, BodyKind::Static);
  }

  for (const auto& placed : constellation.objects) {
    const ObjectType* type = scenario.findType(placed.type);
    if (type == nullptr) throw std::invalid_argument("unknown object type '" + placed.type + "'");
    std::unique_ptr<btCollisionShape> shape;
    Pose3 X_WS = placed.X_WO;  // shape frame
    if (!type->mesh_path.empty()) {
      shape = Impl::convexHull(meshes.get(type->mesh_path));
    } else {
      auto box = std::make_unique<btBoxShape>(toBt(type->size / 2));
      box->setMargin(0.001f);  // a small margin inside the box keeps it exactly its size
      shape = std::move(box);
      X_WS = placed.X_WO * Eigen::Translation3d(0, 0, type->size.z() / 2);
    }
    I.add(std::move(shape), toBt(X_WS), placed.type + "/" + placed.id, BodyKind::Object);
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
                                    int except_object) const {
  SegmentTester tester(toBt(from_W), toBt(to_W));
  if (except_object >= 0 && except_object < static_cast<int>(impl_->object_bodies.size()))
    tester.ignored = impl_->object_bodies[except_object];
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

std::vector<Penetration> CollisionWorld::objectPenetrations(double tolerance) const {
  auto& I = *impl_;
  DeepestContacts contacts;
  for (const auto& o : I.objects)
    if (I.body(o.get()).kind == BodyKind::Object) I.world.contactTest(o.get(), contacts);
  std::vector<Penetration> out;
  for (const auto& [pair, depth] : contacts.depth) {
    if (depth <= tolerance) continue;
    const Body* a = &I.body(pair.first);
    const Body* b = &I.body(pair.second);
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
