// How a type without a mesh is drawn: the unit box scaled to the type's box and moved to its
// centre, for `size` (standing on the origin) and for `box` (anywhere in the object frame).
#include "sim/render/scene_meshes.h"

#include <gtest/gtest.h>

namespace asr::sim {
namespace {

TEST(SceneMeshesBox, SizeTypesStandOnTheirOrigin) {
  Renderer renderer(8, 8, 1);
  MeshLibrary library;
  SceneMeshes meshes(renderer, library);
  ObjectType t;
  t.size = Eigen::Vector3d(0.2, 0.1, 0.4);
  const SceneMeshes::Drawable d = meshes.objectType(t);
  EXPECT_EQ(d.mesh, meshes.unitBox());
  EXPECT_TRUE(d.scale.isApprox(t.size));
  EXPECT_TRUE(d.X_OM.translation().isApprox(Eigen::Vector3d(0, 0, 0.2)));
  EXPECT_TRUE(d.bounds_O.min().isApprox(Eigen::Vector3d(-0.1, -0.05, 0)));
}

TEST(SceneMeshesBox, BoxTypesAreDrawnWhereTheirBoxIs) {
  Renderer renderer(8, 8, 1);
  MeshLibrary library;
  SceneMeshes meshes(renderer, library);
  ObjectType t;
  t.box = Eigen::AlignedBox3d(Eigen::Vector3d(-0.04, -0.055, -0.04),
                              Eigen::Vector3d(0.04, 0.036, 0.04));
  t.size = t.box->sizes();
  const SceneMeshes::Drawable d = meshes.objectType(t);
  EXPECT_TRUE(d.scale.isApprox(Eigen::Vector3d(0.08, 0.091, 0.08)));
  EXPECT_TRUE(d.X_OM.translation().isApprox(Eigen::Vector3d(0, -0.0095, 0)));
  EXPECT_TRUE(d.X_OM.linear().isIdentity());
  EXPECT_TRUE(d.bounds_O.max().isApprox(Eigen::Vector3d(0.04, 0.036, 0.04)));
}

}  // namespace
}  // namespace asr::sim
