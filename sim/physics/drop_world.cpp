#include "sim/physics/drop_world.h"

#include <BulletCollision/NarrowPhaseCollision/btRaycastCallback.h>
#include <btBulletDynamicsCommon.h>

#include <set>
#include <stdexcept>

#include "sim/physics/bullet_convert.h"
#include "sim/physics/bullet_shapes.h"

namespace asr::sim {
namespace {

constexpr double kGravity = 9.81;  // m/s^2
constexpr double kFriction = 0.6;  // wood or plastic on wood
constexpr double kMass = 1.0;      // kg; alone on fixed bodies, its value does not matter

// Collects the owners of the bodies closer than kTouchDistance to one body.
struct Touching : btCollisionWorld::ContactResultCallback {
  const btCollisionObject* self;
  std::set<std::string> owners;
  explicit Touching(const btCollisionObject* body) : self(body) {
    m_closestDistanceThreshold = btScalar(kTouchDistance);
  }
  btScalar addSingleResult(btManifoldPoint& cp, const btCollisionObjectWrapper* a, int, int,
                           const btCollisionObjectWrapper* b, int, int) override {
    if (cp.getDistance() > kTouchDistance) return 0;
    const btCollisionObject* other =
        a->getCollisionObject() == self ? b->getCollisionObject() : a->getCollisionObject();
    owners.insert(*static_cast<const std::string*>(other->getUserPointer()));
    return 0;
  }
};

// Whether any contact is deeper than a tolerance.
struct Overlap : btCollisionWorld::ContactResultCallback {
  double tolerance;
  bool found = false;
  explicit Overlap(double t) : tolerance(t) {}
  btScalar addSingleResult(btManifoldPoint& cp, const btCollisionObjectWrapper*, int, int,
                           const btCollisionObjectWrapper*, int, int) override {
    if (-cp.getDistance() > tolerance) found = true;
    return 0;
  }
};

}  // namespace

struct DropWorld::Impl {
  // Declared first, so destroyed last: the bodies below reference its shapes.
  std::shared_ptr<const WorldShapes> shapes;

  btDefaultCollisionConfiguration config;
  btCollisionDispatcher dispatcher{&config};
  btDbvtBroadphase broadphase;
  btSequentialImpulseConstraintSolver solver;
  btDiscreteDynamicsWorld world{&dispatcher, &broadphase, &solver, &config};

  std::vector<std::unique_ptr<btRigidBody>> bodies;  // fixed, in the order added
  std::vector<std::unique_ptr<std::string>> owners;  // their user pointers

  ~Impl() {
    for (auto& b : bodies) world.removeRigidBody(b.get());
  }

  const BulletShapes::TypeShape& typeShape(const std::string& type) const {
    const auto& types = shapes->bullet().types;
    const auto it = types.find(type);
    if (it == types.end()) throw std::invalid_argument("unknown object type '" + type + "'");
    return it->second;
  }

  // Bullet's API takes shapes as non-const; fixed bodies never change them.
  btRigidBody& addFixed(btCollisionShape* shape, const btTransform& X, std::string owner) {
    btRigidBody::btRigidBodyConstructionInfo info(0.0, nullptr, shape);
    info.m_startWorldTransform = X;
    info.m_friction = kFriction;
    auto body = std::make_unique<btRigidBody>(info);
    owners.push_back(std::make_unique<std::string>(std::move(owner)));
    body->setUserPointer(owners.back().get());
    world.addRigidBody(body.get());
    bodies.push_back(std::move(body));
    return *bodies.back();
  }

  std::optional<DownHit> firstHit(const Eigen::Vector3d& from_W,
                                  const Eigen::Vector3d& to_W) const {
    const btVector3 from = toBt(from_W), to = toBt(to_W);
    btCollisionWorld::ClosestRayResultCallback cb(from, to);
    // GJK is exact on hulls; a mesh's normals as its triangles wind, so that which side of a
    // face a ray meets shows.
    cb.m_flags |= btTriangleRaycastCallback::kF_UseGjkConvexCastRaytest |
                  btTriangleRaycastCallback::kF_KeepUnflippedNormal;
    world.rayTest(from, to, cb);
    if (!cb.hasHit()) return std::nullopt;
    return DownHit{fromBt(cb.m_hitPointWorld), fromBt(cb.m_hitNormalWorld).normalized(),
                   *static_cast<const std::string*>(cb.m_collisionObject->getUserPointer())};
  }

  btTransform shapePose(const PlacedObject& o) const {
    const Eigen::Vector3d& c = typeShape(o.type).centre_O;
    return toBt(c.isZero(0) ? o.X_WO : Pose3(o.X_WO * Eigen::Translation3d(c)));
  }
};

DropWorld::DropWorld(std::shared_ptr<const WorldShapes> shapes,
                     const std::vector<PlacedObject>& standing)
    : impl_(std::make_unique<Impl>()) {
  if (!shapes) throw std::invalid_argument("DropWorld: no shapes");
  auto& I = *impl_;
  I.shapes = std::move(shapes);
  I.world.setGravity(btVector3(0, 0, btScalar(-kGravity)));
  for (const auto& body : I.shapes->bullet().statics)
    I.addFixed(body.shape.get(), body.X_WS, body.owner);
  for (const PlacedObject& o : standing) stand(o);
}

DropWorld::~DropWorld() = default;

Eigen::AlignedBox3d DropWorld::boundsOf(const std::string& owner) const {
  Eigen::AlignedBox3d box;  // empty
  for (const auto& body : impl_->shapes->bullet().statics) {
    if (body.owner != owner) continue;
    btVector3 lo, hi;
    body.shape->getAabb(body.X_WS, lo, hi);
    box.extend(fromBt(lo));
    box.extend(fromBt(hi));
  }
  return box;
}

std::optional<DownHit> DropWorld::castDown(const Eigen::Vector3d& from_W) const {
  return impl_->firstHit(from_W, Eigen::Vector3d(from_W.x(), from_W.y(), -0.01));
}

bool DropWorld::enclosed(const Eigen::Vector3d& p_W) const {
  constexpr double kAboveEverything = 100.0;  // m
  const auto hit = impl_->firstHit(p_W, p_W + Eigen::Vector3d(0, 0, kAboveEverything));
  return hit && hit->normal_W.z() > 0;
}

bool DropWorld::isFree(const PlacedObject& object, double tolerance) const {
  btCollisionObject probe;
  probe.setCollisionShape(impl_->typeShape(object.type).shape.get());
  probe.setWorldTransform(impl_->shapePose(object));
  Overlap overlap(tolerance);
  impl_->world.contactTest(&probe, overlap);
  return !overlap.found;
}

Landing DropWorld::drop(const PlacedObject& object) {
  auto& I = *impl_;
  btCollisionShape* shape = I.typeShape(object.type).shape.get();
  const Eigen::Vector3d& centre_O = I.typeShape(object.type).centre_O;
  // The body's origin is its centre of mass: the centre of the shape's box, not the object's
  // origin (a mesh's is at its base, which would keep it from ever tipping over).
  btVector3 lo, hi;
  shape->getAabb(btTransform::getIdentity(), lo, hi);
  const btVector3 mid = (lo + hi) / 2;
  btCompoundShape compound(false);
  btTransform child = btTransform::getIdentity();
  child.setOrigin(-mid);
  compound.addChildShape(child, shape);
  const Eigen::Vector3d mass_O = centre_O + fromBt(mid);

  btVector3 inertia;
  compound.calculateLocalInertia(btScalar(kMass), inertia);
  btRigidBody::btRigidBodyConstructionInfo info(btScalar(kMass), nullptr, &compound, inertia);
  info.m_startWorldTransform = toBt(Pose3(object.X_WO * Eigen::Translation3d(mass_O)));
  info.m_friction = kFriction;
  btRigidBody body(info);
  body.setActivationState(DISABLE_DEACTIVATION);  // rest is decided below, not by Bullet
  std::string owner = object.type + "/" + object.id;
  body.setUserPointer(&owner);
  I.world.addRigidBody(&body);

  Landing out;
  int still = 0;
  while (out.steps < kMaxDropSteps && still < kRestSteps) {
    I.world.stepSimulation(btScalar(kDropStepS), 0, btScalar(kDropStepS));
    ++out.steps;
    const bool slow = body.getLinearVelocity().length() < kRestSpeed &&
                      body.getAngularVelocity().length() < kRestAngularSpeed;
    still = slow ? still + 1 : 0;
  }
  out.at_rest = still >= kRestSteps;
  out.object = object;
  out.object.X_WO = fromBt(body.getWorldTransform()) * Eigen::Translation3d(-mass_O);
  Touching touching(&body);
  I.world.contactTest(&body, touching);
  out.touching.assign(touching.owners.begin(), touching.owners.end());
  I.world.removeRigidBody(&body);
  return out;
}

void DropWorld::stand(const PlacedObject& object) {
  impl_->addFixed(impl_->typeShape(object.type).shape.get(), impl_->shapePose(object),
                  object.type + "/" + object.id);
}

}  // namespace asr::sim
