// The run's catalogue of identities: ids in name order, names both ways, the scene models'
// indices mapped once; and the OBJECT_SEARCH state that carries them.
#include "core/episode/identity_catalogue.h"

#include <gtest/gtest.h>

#include <memory>
#include <stdexcept>

#include "core/asr/object_search.h"
#include "core/scenario/scenario_catalogue.h"

namespace asr {
namespace {

ObjectType typeNamed(const std::string& name) {
  ObjectType t;
  t.name = name;
  return t;
}

Scenario twoTypes() {
  Scenario s;
  s.object_types = {typeNamed("plate"), typeNamed("cup")};  // not in name order
  Constellation c;
  c.objects = {{"plate", "7", Pose3::Identity()},
               {"cup", "2", Pose3::Identity()},
               {"cup", "1", Pose3::Identity()}};
  s.constellations = {c};
  return s;
}

TEST(IdentityCatalogue, IdsFollowTheNamesAndMapBothWays) {
  const IdentityCatalogue ids = catalogueOf(twoTypes());
  ASSERT_EQ(ids.typeCount(), 2);
  ASSERT_EQ(ids.objectCount(), 3);
  EXPECT_EQ(ids.typeName(TypeId{0}), "cup");
  EXPECT_EQ(ids.typeName(TypeId{1}), "plate");
  EXPECT_EQ(ids.objectName(ObjectId{0}), "cup/1");
  EXPECT_EQ(ids.objectName(ObjectId{1}), "cup/2");
  EXPECT_EQ(ids.objectName(ObjectId{2}), "plate/7");
  const ObjectId plate = *ids.findObject("plate", "7");
  EXPECT_EQ(ids.typeOf(plate), *ids.findType("plate"));
  EXPECT_EQ(ids.instanceName(plate), "7");
  EXPECT_EQ(ids.objectsOf(*ids.findType("cup")), (std::vector<ObjectId>{ObjectId{0}, ObjectId{1}}));
  EXPECT_FALSE(ids.findType("bowl"));
  EXPECT_FALSE(ids.findObject("cup", "3"));
  EXPECT_FALSE(ids.findObject("bowl", "1"));
  EXPECT_THROW(ids.typeName(TypeId{2}), std::out_of_range);
  EXPECT_THROW(ids.objectName(ObjectId{-1}), std::out_of_range);
}

TEST(IdentityCatalogue, MapsTheSceneModelsIndicesOnce) {
  ism::SceneModelSet models;
  models.type_names = {"plate", "cup"};
  models.instance_ids = {"1", "7"};
  const IdentityCatalogue ids = catalogueOf(twoTypes(), models);
  const ObjectId cup1 = *ids.findObject("cup", "1");
  const ObjectId plate7 = *ids.findObject("plate", "7");
  EXPECT_EQ(ids.objectOfModel(1, 0), cup1);
  EXPECT_EQ(ids.objectOfModel(ism::ObjectKey{0, 1}), plate7);
  EXPECT_EQ(*ids.modelKeyOf(cup1), (ism::ObjectKey{1, 0}));
  // cup/2: the models know the type but not the instance id, so no scene contains it.
  EXPECT_FALSE(ids.modelKeyOf(*ids.findObject("cup", "2")));
  EXPECT_THROW(ids.objectOfModel(0, 0), std::out_of_range);  // plate/1: not an object of the run
}

TEST(IdentityCatalogue, HoldsTheObjectsOfTheRunsConstellation) {
  const Scenario s = twoTypes();
  Constellation shifted = s.constellations[0];
  shifted.objects.push_back({"plate", "8", Pose3::Identity()});  // not in the scenario's
  const IdentityCatalogue ids = catalogueOf(s, shifted);
  EXPECT_EQ(ids.objectCount(), 4);
  EXPECT_EQ(ids.objectName(*ids.findObject("plate", "8")), "plate/8");
  EXPECT_FALSE(catalogueOf(s).findObject("plate", "8"));
}

TEST(IdentityCatalogue, RejectsObjectsOfUndeclaredTypes) {
  Scenario s = twoTypes();
  s.constellations[0].objects.push_back({"bowl", "1", Pose3::Identity()});
  EXPECT_THROW(catalogueOf(s), std::invalid_argument);
}

TEST(ObjectSearch, ANewCloudStartsTheSearchOver) {
  ObjectSearch search;
  EXPECT_THROW(search.view(), std::logic_error);
  search.start(nbv::PredictedPoses{});
  search.chooseView(std::make_shared<const nbv::NbvResult>(), {TypeId{1}});
  EXPECT_EQ(search.viewTypes(), std::vector<TypeId>{TypeId{1}});
  EXPECT_NO_THROW(search.view());
  search.retireAtNbvNext();
  EXPECT_TRUE(search.takeRetireAtNbv());
  EXPECT_FALSE(search.takeRetireAtNbv());  // consumed by the update that follows
  search.retireAtNbvNext();
  search.start(nbv::PredictedPoses{});
  EXPECT_FALSE(search.takeRetireAtNbv());
  EXPECT_THROW(search.view(), std::logic_error);
  EXPECT_TRUE(search.viewTypes().empty());
}

TEST(ObjectSearch, AttemptsRunOut) {
  ObjectSearch search;
  search.resetAttempts(2);
  EXPECT_FALSE(search.attemptsExhausted());
  EXPECT_TRUE(search.attemptsExhausted());
  search.resetAttempts(1);
  EXPECT_TRUE(search.attemptsExhausted());
}

}  // namespace
}  // namespace asr
