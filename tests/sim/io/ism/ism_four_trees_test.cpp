// Loading other scenes' trees beside a scene's own must not change that scene's instances: each
// tree votes only with the input and its own sub-results. This guards the four-tree case
// (story_1's four trees at once, as ASR loads them), which the golden files do not cover: every
// scene's instances with all four trees loaded equal those with its tree alone, bit for bit.
#include <gtest/gtest.h>

#include <algorithm>
#include <filesystem>
#include <string>
#include <tuple>
#include <vector>

#include "core/geometry/angles.h"
#include "core/ism/recognizer.h"
#include "sim/io/ism/ism_sqlite.h"

namespace asr::sim {
namespace {

const std::string kRecordings = ASR_TEST_DATA_DIR "/asr-recordings/story_1/story_1.sqlite";

struct Loaded {
  ism::SceneModelSet models;
  std::vector<ism::Demonstration> demos;
};

Loaded load(const std::string& scene) {
  Loaded l;
  l.models = loadIsmModels(kRecordings, scene);
  l.demos = loadRecordings(kRecordings, l.models.type_names, l.models.instance_ids);
  return l;
}

// Set t of the scene's demonstration without its first `drop` present objects.
std::vector<ism::Observation> inputOf(const Loaded& l, const std::string& scene, int t, int drop) {
  std::vector<ism::Observation> input;
  for (const ism::Demonstration& d : l.demos) {
    if (d.scene_name != scene) continue;
    for (const ism::Track& track : d.tracks) {
      if (!track.poses[t]) continue;
      if (drop > 0) {
        --drop;
        continue;
      }
      input.push_back({track.type, track.instance, *track.poses[t], 1.0});
    }
  }
  return input;
}

// An instance in names, so that instances of differently loaded model sets compare.
struct NamedInstance {
  double confidence;
  std::vector<double> pose;  // x y z and the rotation matrix
  std::vector<std::string> matched, missing;
  auto key() const { return std::tie(confidence, pose, matched, missing); }
};

std::vector<NamedInstance> instancesOf(const ism::SceneModelSet& m,
                                       const std::vector<ism::SceneInstance>& all,
                                       const std::string& scene) {
  std::vector<NamedInstance> out;
  for (const ism::SceneInstance& s : all) {
    if (m.scenes[s.scene].scene_name != scene) continue;
    NamedInstance n{s.confidence, {}, {}, {}};
    for (int i = 0; i < 3; ++i) n.pose.push_back(s.X_WF.translation()[i]);
    for (int i = 0; i < 9; ++i) n.pose.push_back(s.X_WF.linear().data()[i]);
    for (const auto& o : s.matched)
      n.matched.push_back(m.type_names[o.type] + "/" + m.instance_ids[o.instance]);
    for (const auto& k : s.missing)
      n.missing.push_back(m.type_names[k.type] + "/" + m.instance_ids[k.instance]);
    std::sort(n.matched.begin(), n.matched.end());
    std::sort(n.missing.begin(), n.missing.end());
    out.push_back(std::move(n));
  }
  // instances of equal confidence may come in another order when other scenes are interleaved
  std::sort(out.begin(), out.end(),
            [](const NamedInstance& a, const NamedInstance& b) { return a.key() < b.key(); });
  return out;
}

TEST(IsmFourTreesTest, OtherScenesTreesDoNotChangeAScenesInstances) {
  const Loaded all = load("");
  ASSERT_EQ(all.models.scenes.size(), 4u);
  for (const ism::RaterType rater : {ism::RaterType::Simple, ism::RaterType::Apo}) {
    ism::RecognitionParams params;
    params.sensitivity = 0.1;
    params.max_angle_deviation = degToRad(30.0);
    params.rater = rater;
    const ism::Recognizer four(all.models, params);
    const int every = rater == ism::RaterType::Simple ? 25 : 60;  // APO has no early exit
    int compared = 0;
    for (const ism::IsmTree& tree : all.models.scenes) {
      const std::string& scene = tree.scene_name;
      const Loaded one = load(scene);
      const ism::Recognizer alone(one.models, params);
      const int length = std::find_if(one.demos.begin(), one.demos.end(), [&](const auto& d) {
                           return d.scene_name == scene;
                         })->length();
      for (int t = 0; t < length; t += every) {
        for (int drop = 0; drop <= 2; ++drop) {
          const auto a =
              instancesOf(all.models, four.recognize(inputOf(all, scene, t, drop)), scene);
          const auto b =
              instancesOf(one.models, alone.recognize(inputOf(one, scene, t, drop)), scene);
          ASSERT_FALSE(b.empty()) << scene << " set " << t << " drop " << drop;
          ASSERT_EQ(a.size(), b.size()) << scene << " set " << t << " drop " << drop;
          for (std::size_t i = 0; i < a.size(); ++i)
            ASSERT_TRUE(a[i].key() == b[i].key())
                << scene << " set " << t << " drop " << drop << " instance " << i;
          ++compared;
        }
      }
    }
    EXPECT_GT(compared, 20);
  }
}

}  // namespace
}  // namespace asr::sim
