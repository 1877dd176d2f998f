// The loop's parts on their own: the instance buffer, the prediction cloud and its discard rule,
// the viewport memory.
#include <gtest/gtest.h>

#include <cmath>

#include "core/asr/prediction_cloud.h"
#include "core/asr/scene_instance_buffer.h"
#include "core/asr/seen_lines.h"
#include "core/asr/viewport_memory.h"
#include "core/geometry/angles.h"
#include "core/geometry/camera_convention.h"
#include "core/scenario/scenario_catalogue.h"

namespace asr {
namespace {

ism::SceneInstance instance(int scene, double confidence, double x = 0) {
  ism::SceneInstance i;
  i.scene = scene;
  i.confidence = confidence;
  i.X_WF = makePlanarPose(x, 0, 0);
  i.missing = {{0, 0}};
  return i;
}

TEST(SceneInstanceBuffer, TakesTheBestFirst) {
  SceneInstanceBuffer b;
  b.replace({instance(0, 0.25), instance(1, 0.75), instance(0, 0.5)});
  std::mt19937_64 rng(1);
  EXPECT_DOUBLE_EQ(b.takeBest(rng).confidence, 0.75);
  EXPECT_DOUBLE_EQ(b.takeBest(rng).confidence, 0.5);
  EXPECT_DOUBLE_EQ(b.takeBest(rng).confidence, 0.25);
  EXPECT_TRUE(b.empty());
  EXPECT_THROW(b.takeBest(rng), std::logic_error);
}

TEST(SceneInstanceBuffer, BreaksTiesAtRandomButReproducibly) {
  std::set<double> firsts;
  for (std::uint64_t seed = 1; seed <= 20; ++seed) {
    SceneInstanceBuffer a, b;
    a.replace({instance(0, 0.5, 1), instance(1, 0.5, 2), instance(0, 0.25, 3)});
    b = a;
    std::mt19937_64 r1(seed), r2(seed);
    const double xa = a.takeBest(r1).X_WF.translation().x();
    EXPECT_EQ(xa, b.takeBest(r2).X_WF.translation().x());
    EXPECT_NE(xa, 3.0);  // never the worse one
    firsts.insert(xa);
  }
  EXPECT_EQ(firsts.size(), 2u);  // both tied instances come first for some seed
}

TEST(SceneInstanceBuffer, ResamplesEqualNumbersPerScene) {
  SceneInstanceBuffer b;
  // Scene 0 has three instances, scene 1 one: only the best of scene 0 and scene 1's take part.
  b.replace({instance(0, 0.9, 1), instance(0, 0.8, 2), instance(0, 0.7, 3), instance(1, 0.1, 4)});
  std::mt19937_64 rng(3);
  const auto drawn = b.takeResampled(20, rng);
  int total = 0;
  for (const auto& d : drawn) {
    total += d.times;
    const double x = d.instance.X_WF.translation().x();
    EXPECT_TRUE(x == 1 || x == 4) << x;
  }
  EXPECT_EQ(total, 20);
  EXPECT_EQ(b.size(), 4u - drawn.size());
}

nbv::PredictedPoses twoObjectCloud() {
  nbv::PredictedPoses c;
  std::vector<Eigen::Vector3d> lines;
  for (int i = 0; i < 10; ++i) lines.emplace_back(std::cos(i * 0.6), std::sin(i * 0.6), 0.0);
  // Catalogue ids as makePredictionCloud gives them: types a = 0, b = 1; objects a/1 = 0, b/1 = 1.
  const int a = c.addType({"a", lines, 3.0, 0});
  const int b = c.addType({"b", lines, 3.0, 1});
  c.addPose(a, "1", makePlanarPose(1, 1, 0, 0.75), 0);
  c.addPose(b, "1", makePlanarPose(2, 1, 0, 0.75), 1);
  return c;
}

// The indices of the retired lines of pose `i`.
std::vector<int> retiredLines(const nbv::PredictedPoses& c, std::size_t i) {
  std::vector<int> out;
  for (std::size_t k = 0; k < c.poses()[i].active.size(); ++k)
    if (!c.poses()[i].active[k]) out.push_back(static_cast<int>(k));
  return out;
}

// Seen from (1, 0, 1.3), pose a at (1, 1, 0.75) lies on the view axis, so both the ray and the
// axis reference are -(0, 1, -0.55) / |..| = (0, -0.876, 0.482); line k = (cos 0.6k, sin 0.6k, 0)
// has the dot product -0.876 sin(0.6k) with it, above cos 45 deg = 0.707 only for k = 7 (0.764)
// and k = 8 (0.873); k = 9 gives 0.677.
const std::vector<int> kLinesSeenFromFront{7, 8};

TEST(PredictionCloud, DropsObjectsAtTheDeactivationRatio) {
  nbv::PredictedPoses c = twoObjectCloud();
  for (int l = 0; l < 8; ++l) c.setActive(0, l, false);  // a: 8 of 10 retired
  for (int l = 0; l < 7; ++l) c.setActive(1, l, false);  // b: 7 of 10 retired
  const auto removed = dropExhaustedObjects(c, 0.8);
  ASSERT_EQ(removed, std::vector<ObjectId>{ObjectId{0}});
  ASSERT_EQ(c.size(), 1u);
  EXPECT_EQ(c.types()[c.poses()[0].type].name, "b");
  EXPECT_EQ(c.poses()[0].activeCount(), 3);  // flags survive the rebuild
  EXPECT_TRUE(dropExhaustedObjects(c, 0.8).empty());
}

TEST(PredictionCloud, LeavesOutFoundObjectsAndCarriesTheCatalogueIds) {
  Scenario s;
  ObjectType a;
  a.name = "a";
  a.lines_of_sight = {{1, 0, 0}};
  a.size = Eigen::Vector3d(0.1, 0.1, 0.4);
  s.object_types = {a};
  Constellation c;
  c.objects = {{"a", "1", Pose3::Identity()}, {"a", "2", Pose3::Identity()}};
  s.constellations = {c};
  ism::SceneModelSet models;
  models.type_names = {"a", "ghost"};
  models.instance_ids = {"1", "2"};
  const IdentityCatalogue catalogue = catalogueOf(s, models);
  const ObjectId a1 = *catalogue.findObject("a", "1"), a2 = *catalogue.findObject("a", "2");
  const std::vector<ism::PredictedPose> preds{{0, 0, makePlanarPose(1, 0, 0)},
                                              {0, 1, makePlanarPose(2, 0, 0)}};
  const auto cloud =
      makePredictionCloud(predictionsOf(preds, catalogue), catalogue, {{a1, Pose3::Identity()}});
  ASSERT_EQ(cloud.size(), 1u);
  EXPECT_EQ(cloud.poses()[0].instance_id, "2");
  EXPECT_EQ(cloud.poses()[0].object, a2.value);
  EXPECT_EQ(typeIdOf(cloud, cloud.poses()[0].type), *catalogue.findType("a"));
  EXPECT_EQ(cloud.poses()[0].lines_W.size(), 1u);
  // Placed at the centre of the box, half its height above the object's origin.
  EXPECT_DOUBLE_EQ(cloud.poses()[0].X_WB.translation().z(), 0.2);
  // An object the catalogue was not made with (the models' "ghost" type): the predictors'
  // boundary rejects it.
  EXPECT_THROW(predictionsOf({{1, 0, Pose3::Identity()}}, catalogue), std::out_of_range);
}

TEST(ViewportMemory, FiltersTypesSearchedAtAnEqualView) {
  ViewportMemory m;
  const TypeId a{0}, b{1}, c{2};
  const Pose3 v = lookAt({1, 1, 1.4}, {2, 1, 0.8});
  m.add(v, {a, b});
  const std::vector<TypeId> ab{a, b, c};
  EXPECT_EQ(m.unsearchedTypes(v, ab, 0.225, degToRad(15)), std::vector<TypeId>{c});
  // 0.2 m away and 10 deg turned: still the same view.
  const Pose3 near = lookAt({1, 1.2, 1.4}, {2, 1.3, 0.8});
  EXPECT_EQ(m.unsearchedTypes(near, ab, 0.225, degToRad(15)), std::vector<TypeId>{c});
  // 0.3 m away or 30 deg turned: another view.
  EXPECT_EQ(m.unsearchedTypes(lookAt({1, 1.3, 1.4}, {2, 1.3, 0.8}), ab, 0.225, degToRad(15)), ab);
  EXPECT_EQ(m.unsearchedTypes(lookAt({1, 1, 1.4}, {2, 1.6, 0.8}), ab, 0.225, degToRad(15)), ab);
}

TEST(ViewportMemory, ReplaysStoredViewsOnANewCloud) {
  nbv::PredictedPoses c = twoObjectCloud();
  nbv::NbvParameters p;
  ViewportMemory m;
  // A view of pose a from 1 m in front (-y), searching a only.
  m.add(lookAt({1, 0.0, 1.3}, {1, 1, 0.75}), {TypeId{0}});
  const std::vector<Eigen::Vector3d> sizes(2, Eigen::Vector3d::Constant(0.1));
  EXPECT_EQ(m.replayOn(c, sizes, SeenTest::WholeBox, p, {}), 2);
  EXPECT_EQ(retiredLines(c, 0), kLinesSeenFromFront);
  EXPECT_EQ(c.poses()[1].activeCount(), 10);
  EXPECT_EQ(typeIndices(c, {TypeId{1}, TypeId{7}}), std::vector<int>{1});
}

// A plate found between the camera and pose a (core/nbv/occlusion.h): the replayed view, the
// current view (whole boxes) and updateSet on centres all keep a's lines; a plate beside the
// line of sight changes nothing.
TEST(SeenLines, PosesHiddenBehindAFoundObjectKeepTheirLines) {
  nbv::NbvParameters p;
  const Pose3 view = lookAt({1, 0.0, 1.3}, {1, 1, 0.75});
  const std::vector<Eigen::Vector3d> sizes(2, Eigen::Vector3d::Constant(0.1));
  OrientedBox plate;
  plate.X_WB = Pose3(Eigen::Translation3d(1, 0.7, 0.85));  // on the segment to pose a
  plate.size = Eigen::Vector3d(0.3, 0.02, 0.3);
  OrientedBox beside = plate;
  beside.X_WB = Pose3(Eigen::Translation3d(1.6, 0.7, 0.85));

  nbv::PredictedPoses replayed = twoObjectCloud();
  ViewportMemory m;
  m.add(view, {TypeId{0}});
  EXPECT_EQ(m.replayOn(replayed, sizes, SeenTest::WholeBox, p, {plate}), 0);
  EXPECT_EQ(replayed.poses()[0].activeCount(), 10);
  EXPECT_EQ(m.replayOn(replayed, sizes, SeenTest::WholeBox, p, {beside}), 2);

  nbv::PredictedPoses current = twoObjectCloud();
  EXPECT_EQ(retireLinesSeenFrom(current, view, {}, sizes, p, {plate}), 0);
  EXPECT_EQ(current.updateSet(view, {}, p, {plate}).deactivated, 0);
  EXPECT_GT(current.updateSet(view, {}, p, {}).deactivated, 0);
}

TEST(SeenLines, RetireOnlyWhereTheWholeBoxWasInView) {
  nbv::NbvParameters p;
  const Pose3 view = lookAt({1, 0.0, 1.3}, {1, 1, 0.75});  // pose a in the middle, 1.14 m away
  nbv::PredictedPoses small = twoObjectCloud();
  EXPECT_EQ(
      retireLinesSeenFrom(small, view, {}, std::vector<Eigen::Vector3d>(2, {0.1, 0.1, 0.1}), p, {}),
      2);
  EXPECT_EQ(retiredLines(small, 0), kLinesSeenFromFront);
  EXPECT_EQ(small.poses()[1].activeCount(), 10);  // pose b is 1 m to the side
  // A box 0.5 m high does not fit into the 20 deg high frustum at 1.14 m: nothing is retired,
  // although nbv's updateSet, testing the centre only, retires lines.
  nbv::PredictedPoses tall = twoObjectCloud();
  EXPECT_EQ(
      retireLinesSeenFrom(tall, view, {}, std::vector<Eigen::Vector3d>(2, {0.1, 0.1, 0.5}), p, {}),
      0);
  EXPECT_GT(tall.updateSet(view, {}, p).deactivated, 0);
  // Only the searched types.
  nbv::PredictedPoses other = twoObjectCloud();
  EXPECT_EQ(retireLinesSeenFrom(other, view, {1}, std::vector<Eigen::Vector3d>(2, {0.1, 0.1, 0.1}),
                                p, {}),
            0);
}

// The paper's updateSet (Sec. VI-B, seen_test centre) counts a pose as seen when its centre is
// in the frustums: the tall box that no view holds whole loses the lines the view looked along,
// at the current view and in the replay of a stored one alike.
TEST(SeenLines, CentreTestRetiresWhereTheWholeBoxIsNotInView) {
  nbv::NbvParameters p;
  const Pose3 view = lookAt({1, 0.0, 1.3}, {1, 1, 0.75});
  const std::vector<Eigen::Vector3d> tall(2, {0.1, 0.1, 0.5});
  nbv::PredictedPoses boxes = twoObjectCloud();
  EXPECT_EQ(retireLinesSeen(boxes, view, {}, tall, SeenTest::WholeBox, p, {}), 0);
  nbv::PredictedPoses centres = twoObjectCloud();
  EXPECT_EQ(retireLinesSeen(centres, view, {}, tall, SeenTest::Centre, p, {}), 2);
  EXPECT_EQ(retiredLines(centres, 0), kLinesSeenFromFront);
  nbv::PredictedPoses replayed = twoObjectCloud();
  ViewportMemory m;
  m.add(view, {TypeId{0}});
  EXPECT_EQ(m.replayOn(replayed, tall, SeenTest::WholeBox, p, {}), 0);
  EXPECT_EQ(m.replayOn(replayed, tall, SeenTest::Centre, p, {}), 2);
}

// Sec. VI-B: "If lines exist, but none can be invalidated, updateSet(V_N) is called for the NBV
// V_N instead." The robot stopped looking past pose a (at the wall behind it) and retired nothing
// there; the paper's fallback retires a's lines at the NBV in front of it, ours tries the current
// view again on the centres and retires nothing. A current view that retires lines needs no
// fallback.
TEST(SeenLines, UpdateFallbackRetiresAtTheNbvWhenTheCurrentViewRetiresNothing) {
  nbv::NbvParameters p;
  const Pose3 nbv_view = lookAt({1, 0.0, 1.3}, {1, 1, 0.75});
  const Pose3 missed = lookAt({1, 0.0, 1.3}, {-1, 1, 0.75});  // 63 deg to the left of a
  const std::vector<Eigen::Vector3d> sizes(2, {0.1, 0.1, 0.1});
  std::string where;
  nbv::PredictedPoses paper = twoObjectCloud();
  EXPECT_EQ(retireAfterSearch(paper, missed, nbv_view, {0}, sizes, SeenTest::Centre,
                              UpdateFallback::Nbv, p, {}, where),
            2);
  EXPECT_EQ(where, "the NBV");
  EXPECT_EQ(retiredLines(paper, 0), kLinesSeenFromFront);
  nbv::PredictedPoses ours = twoObjectCloud();
  EXPECT_EQ(retireAfterSearch(ours, missed, nbv_view, {0}, sizes, SeenTest::WholeBox,
                              UpdateFallback::CurrentViewCentres, p, {}, where),
            0);
  EXPECT_EQ(where, "the current view (box centres)");
  nbv::PredictedPoses seen = twoObjectCloud();
  EXPECT_EQ(retireAfterSearch(seen, nbv_view, missed, {0}, sizes, SeenTest::Centre,
                              UpdateFallback::Nbv, p, {}, where),
            2);
  EXPECT_EQ(where, "the current view");
}

}  // namespace
}  // namespace asr
