#include "core/evaluation/presence_draw.h"

#include <gtest/gtest.h>

#include <set>

namespace asr::evaluation {
namespace {

PlacedObject object(const std::string& type, const std::string& id, double x) {
  PlacedObject o{type, id, Pose3::Identity()};
  o.X_WO.translation().x() = x;
  return o;
}

Constellation constellation(int number, std::vector<std::string> present,
                            std::vector<PlacedObject> objects) {
  Constellation c;
  c.number = number;
  c.robot_start.x = number;
  c.present_scenes = std::move(present);
  c.objects = std::move(objects);
  return c;
}

std::vector<std::string> names(const std::vector<PlacedObject>& objects) {
  std::vector<std::string> out;
  for (const PlacedObject& o : objects) out.push_back(o.type + "/" + o.id);
  return out;
}

// C1-like: one constellation holds both scenes with disjoint objects, and a lamp of no scene.
TEST(PresenceDraw, RemovesTheObjectsOfAbsentScenesAndKeepsThoseOfNoScene) {
  const std::vector<Constellation> cs{constellation(
      1, {"a", "b"}, {object("cup", "1", 1), object("lamp", "1", 2), object("plate", "1", 3)})};
  const std::vector<SceneObjects> scenes{{"a", {{"cup", "1"}}}, {"b", {{"plate", "1"}}}};
  std::set<std::vector<std::string>> drawn;
  for (std::uint64_t seed = 0; seed < 40; ++seed) {
    std::mt19937_64 rng(seed);
    const PresenceDraw d = drawPresence(cs, 0, scenes, rng);
    ASSERT_TRUE(d.failure.empty()) << d.failure;
    ASSERT_FALSE(d.present.empty());
    EXPECT_EQ(d.start_constellation, 0);
    std::vector<std::string> expected;
    const bool a = d.present.front() == "a", b = d.present.back() == "b";
    if (a) expected.push_back("cup/1");
    expected.push_back("lamp/1");
    if (b) expected.push_back("plate/1");
    EXPECT_EQ(names(d.objects), expected);
    drawn.insert(d.present);
  }
  // {a}, {b} and {a, b} all occur; {} never does.
  EXPECT_EQ(drawn.size(), 3u);
}

// Kitchen-like: each constellation holds one scene, every scene the same cup: two present
// scenes from two constellations would need the one cup twice, so exactly one is present, with
// its own constellation's objects and start.
TEST(PresenceDraw, ScenesSharingObjectsInOtherConstellationsAreNeverPresentTogether) {
  const std::vector<Constellation> cs{
      constellation(1, {"a"}, {object("cup", "1", 1), object("fork", "1", 1)}),
      constellation(2, {"b"}, {object("cup", "1", 2)}),
      constellation(3, {"c"}, {object("cup", "1", 3), object("knife", "1", 3)})};
  const std::vector<SceneObjects> scenes{{"a", {{"cup", "1"}, {"fork", "1"}}},
                                         {"b", {{"cup", "1"}}},
                                         {"c", {{"cup", "1"}, {"knife", "1"}}}};
  std::set<std::string> drawn;
  for (std::uint64_t seed = 0; seed < 40; ++seed) {
    std::mt19937_64 rng(seed);
    const PresenceDraw d = drawPresence(cs, 1, scenes, rng);
    ASSERT_TRUE(d.failure.empty()) << d.failure;
    ASSERT_EQ(d.present.size(), 1u);
    const int k = d.present[0] == "a" ? 0 : d.present[0] == "b" ? 1 : 2;
    EXPECT_EQ(d.start_constellation, k);
    EXPECT_EQ(names(d.objects), names(cs[k].objects));
    EXPECT_EQ(d.objects[0].X_WO.translation().x(), k + 1.0);  // the cup where c_k has it
    drawn.insert(d.present[0]);
  }
  EXPECT_EQ(drawn.size(), 3u);
}

// Two scenes of one arrangement (the kitchen's gedeck and Gedeck_Ende): a constellation holds
// both, so a draw of either holds the other too, since its objects all come from there.
TEST(PresenceDraw, AnotherSceneGivenWholeIsPresentToo) {
  const std::vector<Constellation> cs{
      constellation(1, {"a", "b"}, {object("cup", "1", 1), object("fork", "1", 1)}),
      constellation(2, {"c"}, {object("cup", "1", 2), object("knife", "1", 2)})};
  const std::vector<SceneObjects> scenes{{"a", {{"cup", "1"}, {"fork", "1"}}},
                                         {"b", {{"cup", "1"}, {"fork", "1"}}},
                                         {"c", {{"cup", "1"}, {"knife", "1"}}}};
  std::set<std::vector<std::string>> drawn;
  for (std::uint64_t seed = 0; seed < 40; ++seed) {
    std::mt19937_64 rng(seed);
    const PresenceDraw d = drawPresence(cs, 0, scenes, rng);
    ASSERT_TRUE(d.failure.empty()) << d.failure;
    drawn.insert(d.present);
  }
  EXPECT_EQ(drawn, (std::set<std::vector<std::string>>{{"a", "b"}, {"c"}}));
}

// A present scene the varied constellation does not hold comes from the first that does; objects
// of the varied constellation come first, then the others' in constellation order.
TEST(PresenceDraw, TakesAPresentSceneFromTheFirstConstellationHoldingIt) {
  const std::vector<Constellation> cs{constellation(1, {"b"}, {object("plate", "1", 1)}),
                                      constellation(2, {"a"}, {object("cup", "1", 2)}),
                                      constellation(3, {"b"}, {object("plate", "1", 3)})};
  const std::vector<SceneObjects> scenes{{"a", {{"cup", "1"}}}, {"b", {{"plate", "1"}}}};
  bool both = false;
  for (std::uint64_t seed = 0; seed < 40 && !both; ++seed) {
    std::mt19937_64 rng(seed);
    const PresenceDraw d = drawPresence(cs, 1, scenes, rng);
    ASSERT_TRUE(d.failure.empty()) << d.failure;
    if (d.present.size() != 2) continue;
    both = true;
    EXPECT_EQ(names(d.objects), (std::vector<std::string>{"cup/1", "plate/1"}));
    EXPECT_EQ(d.objects[1].X_WO.translation().x(), 1.0);  // from constellation 1, not 3
    EXPECT_EQ(d.start_constellation, 1);                  // a, the first present, from c_2
  }
  EXPECT_TRUE(both);
}

TEST(PresenceDraw, SameSeedSameDraw) {
  const std::vector<Constellation> cs{
      constellation(1, {"a", "b", "c"}, {object("cup", "1", 1), object("plate", "1", 2)})};
  const std::vector<SceneObjects> scenes{
      {"a", {{"cup", "1"}}}, {"b", {{"plate", "1"}}}, {"c", {{"cup", "1"}}}};
  std::mt19937_64 r1(7), r2(7);
  const PresenceDraw d1 = drawPresence(cs, 0, scenes, r1), d2 = drawPresence(cs, 0, scenes, r2);
  EXPECT_EQ(d1.present, d2.present);
  EXPECT_EQ(names(d1.objects), names(d2.objects));
}

TEST(PresenceDraw, FailsWhenNoConstellationHoldsAnyScene) {
  const std::vector<Constellation> cs{constellation(1, {}, {object("cup", "1", 1)})};
  std::mt19937_64 rng(1);
  const PresenceDraw d = drawPresence(cs, 0, {{"a", {{"cup", "1"}}}}, rng, 10);
  EXPECT_NE(d.failure.find("no draw of present scenes in 10 tries"), std::string::npos)
      << d.failure;
  EXPECT_NE(d.failure.find("no constellation holds scene a"), std::string::npos) << d.failure;
  EXPECT_TRUE(d.objects.empty());
}

}  // namespace
}  // namespace asr::evaluation
