#include "sim/physics/world_shapes.h"

#include <stdexcept>

#include "core/world/furniture_geometry.h"
#include "sim/physics/bullet_convert.h"
#include "sim/physics/bullet_shapes.h"

namespace asr::sim {
namespace {

// Bullet's GJK ray casts need a non-zero margin; this one lies inside the box, which therefore
// keeps exactly its size.
std::unique_ptr<btCollisionShape> boxShape(const Eigen::Vector3d& size) {
  auto box = std::make_unique<btBoxShape>(toBt(size / 2));
  box->setMargin(0.001f);
  return box;
}

std::unique_ptr<btCollisionShape> convexHull(const TriangleMesh& mesh) {
  auto hull = std::make_unique<btConvexHullShape>();
  for (const auto& p : mesh.positions) hull->addPoint(btVector3(p.x(), p.y(), p.z()), false);
  hull->recalcLocalAabb();
  hull->optimizeConvexHull();
  hull->setMargin(0.001f);
  return hull;
}

std::unique_ptr<btCollisionShape> triangleMeshShape(const TriangleMesh& mesh, BulletShapes& I) {
  auto& v = I.vertex_storage.emplace_back();
  for (const auto& p : mesh.positions) v.insert(v.end(), {p.x(), p.y(), p.z()});
  auto& i = I.index_storage.emplace_back(mesh.indices.begin(), mesh.indices.end());
  auto array = std::make_unique<btTriangleIndexVertexArray>(
      int(mesh.triangleCount()), i.data(), 3 * int(sizeof(int)), int(mesh.positions.size()),
      v.data(), 3 * int(sizeof(float)));
  auto shape = std::make_unique<btBvhTriangleMeshShape>(array.get(), true);
  I.triangle_arrays.push_back(std::move(array));
  return shape;
}

void addStatics(const Scenario& scenario, MeshLibrary& meshes, BulletShapes& I) {
  // The floor: a half space z <= 0.
  I.statics.push_back({"floor", btTransform::getIdentity(),
                       std::make_unique<btStaticPlaneShape>(btVector3(0, 0, 1), 0)});
  for (const auto& part : staticSolidParts(scenario.world))
    I.statics.push_back({part.owner, toBt(part.box.X_WB), boxShape(part.box.size)});
  for (const auto& f : scenario.world.furniture) {
    if (f.kind != FurnitureKind::Mesh) continue;
    I.statics.push_back({f.name, toBt(f.X_WF), triangleMeshShape(meshes.get(f.mesh_path), I)});
  }
}

// Objects are convex hulls of their meshes, or boxes of their type's box (ObjectType::boxO).
void addType(const ObjectType& type, MeshLibrary& meshes, BulletShapes& I) {
  if (I.types.count(type.name)) return;
  BulletShapes::TypeShape shape;
  if (!type.mesh_path.empty()) {
    shape.shape = convexHull(meshes.get(type.mesh_path));
  } else {
    shape.shape = boxShape(type.boxO().sizes());
    shape.centre_O = type.boxO().center();
  }
  I.types.emplace(type.name, std::move(shape));
}

}  // namespace

WorldShapes::WorldShapes(const Scenario& scenario, MeshLibrary& meshes)
    : bullet_(std::make_unique<BulletShapes>()) {
  addStatics(scenario, meshes, *bullet_);
  for (const auto& type : scenario.object_types) addType(type, meshes, *bullet_);
}

WorldShapes::WorldShapes(const Scenario& scenario, const Constellation& constellation,
                         MeshLibrary& meshes)
    : bullet_(std::make_unique<BulletShapes>()) {
  addStatics(scenario, meshes, *bullet_);
  for (const auto& placed : constellation.objects) {
    const ObjectType* type = scenario.findType(placed.type);
    if (type == nullptr) throw std::invalid_argument("unknown object type '" + placed.type + "'");
    addType(*type, meshes, *bullet_);
  }
}

WorldShapes::~WorldShapes() = default;

int WorldShapes::staticBodyCount() const { return static_cast<int>(bullet_->statics.size()); }

bool WorldShapes::hasType(const std::string& name) const { return bullet_->types.count(name) > 0; }

}  // namespace asr::sim
