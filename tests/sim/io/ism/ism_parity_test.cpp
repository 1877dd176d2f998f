// Parity with the original ISM library: every recognition call recorded in
// tests/data/libism-golden (story_1 models and recordings, SimpleRater, no self-vote check)
// must give the same best confidence to 4 decimals and the same number of root results.

#include <gtest/gtest.h>

#include <algorithm>
#include <cctype>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <map>
#include <sstream>
#include <string>
#include <vector>

#include "core/geometry/angles.h"
#include "core/ism/recognizer.h"
#include "sim/io/ism/ism_sqlite.h"

namespace asr::sim {
namespace {

const std::string kRecordings = ASR_TEST_DATA_DIR "/asr-recordings/story_1/story_1.sqlite";
const std::string kGolden = ASR_TEST_DATA_DIR "/libism-golden";

struct GoldenCall {
  std::string variant;
  int set = 0;
  int n_in = 0;
  std::vector<std::string> removed;
  std::string best_conf;
  int n_results_scene = 0;
  int n_voters = 0;
  int n_voted_poses = 0;
};

struct GoldenFile {
  std::map<std::string, std::string> params;  // from the "# key=value ..." first line
  std::vector<GoldenCall> calls;
};

std::vector<std::string> split(const std::string& s, char sep) {
  std::vector<std::string> out;
  std::stringstream in(s);
  for (std::string item; std::getline(in, item, sep);) out.push_back(item);
  return out;
}

GoldenFile readGolden(const std::string& path) {
  std::ifstream in(path);
  if (!in) throw std::runtime_error("cannot read " + path);
  GoldenFile g;
  std::string line;
  std::getline(in, line);
  for (const std::string& field : split(line, ' ')) {
    const auto eq = field.find('=');
    if (eq != std::string::npos) g.params[field.substr(0, eq)] = field.substr(eq + 1);
  }
  std::getline(in, line);  // column names
  while (std::getline(in, line)) {
    if (line.empty() || line.rfind("SUMMARY", 0) == 0) continue;
    const std::vector<std::string> f = split(line, ',');
    if (f.size() < 10) throw std::runtime_error("bad line in " + path + ": " + line);
    GoldenCall c;
    c.variant = f[0];
    c.set = std::stoi(f[1]);
    c.n_in = std::stoi(f[2]);
    if (f[3] != "-") c.removed = split(f[3], '+');
    c.best_conf = f[4];
    c.n_results_scene = std::stoi(f[5]);
    c.n_voters = std::stoi(f[8]);
    c.n_voted_poses = std::stoi(f[9]);
    g.calls.push_back(c);
  }
  return g;
}

std::string fixed4(double v) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.4f", v);
  return buf;
}

// Every way of taking the objects of the `removed` types out of `set` (one object per entry).
std::vector<std::vector<ism::Observation>> removalChoices(const std::vector<ism::Observation>& set,
                                                          const std::vector<std::string>& removed,
                                                          const ism::SceneModelSet& models) {
  if (removed.empty()) return {set};
  std::vector<std::vector<ism::Observation>> out;
  const std::vector<std::string> rest(removed.begin() + 1, removed.end());
  for (std::size_t i = 0; i < set.size(); ++i) {
    if (models.type_names[set[i].type] != removed.front()) continue;
    std::vector<ism::Observation> fewer = set;
    fewer.erase(fewer.begin() + static_cast<long>(i));
    for (auto& choice : removalChoices(fewer, rest, models)) {
      const bool seen = std::any_of(out.begin(), out.end(), [&](const auto& c) {
        return std::equal(c.begin(), c.end(), choice.begin(), choice.end(),
                          [](const auto& a, const auto& b) {
                            return a.type == b.type && a.instance == b.instance;
                          });
      });
      if (!seen) out.push_back(std::move(choice));
    }
  }
  return out;
}

class IsmParityTest : public ::testing::TestWithParam<std::string> {};

TEST_P(IsmParityTest, BestConfidenceMatchesOriginalLibraryOnEveryCall) {
  const std::string golden_path = kGolden + "/" + GetParam();
  const GoldenFile golden = readGolden(golden_path);
  const std::string scene = golden.params.at("pattern");
  ASSERT_EQ(golden.params.at("rater"), "Simple");
  ASSERT_EQ(golden.params.at("selfVoteCheck"), "0");

  ism::SceneModelSet models = loadIsmModels(kRecordings, scene);
  ASSERT_EQ(models.scenes.size(), 1u);
  EXPECT_EQ(std::to_string(models.scenes[0].isms.size()), golden.params.at("loaded_isms"));
  std::size_t n_votes = 0;
  for (const ism::Ism& ism : models.scenes[0].isms) n_votes += ism.votes.size();
  EXPECT_EQ(std::to_string(n_votes), golden.params.at("loaded_votes"));

  const std::vector<ism::Demonstration> demos =
      loadRecordings(kRecordings, models.type_names, models.instance_ids);
  const ism::Demonstration* demo = nullptr;
  for (const ism::Demonstration& d : demos) {
    if (d.scene_name == scene) demo = &d;
  }
  ASSERT_NE(demo, nullptr) << "no recording of " << scene;
  EXPECT_EQ(std::to_string(demo->length()), golden.params.at("recorded_sets"));

  ism::RecognitionParams params;
  params.sensitivity = std::stod(golden.params.at("bin_size"));
  params.max_angle_deviation = degToRad(std::stod(golden.params.at("maxProjectionAngleDeviation")));
  params.rater = ism::RaterType::Simple;
  params.self_vote_check = false;
  const ism::Recognizer recognizer(models, params);

  int conf_mismatches = 0;
  int count_mismatches = 0;
  for (const GoldenCall& call : golden.calls) {
    ASSERT_LT(call.set, demo->length());
    std::vector<ism::Observation> set;
    for (const ism::Track& track : demo->tracks) {
      if (track.poses[call.set])
        set.push_back({track.type, track.instance, *track.poses[call.set], 1.0});
    }
    // `removed` names types only; where a type has several instances (Spuelkorb_3 holds two
    // PlateDeep) every choice is tried: best_conf must match for each, n_results_scene for one
    const std::vector<std::vector<ism::Observation>> inputs =
        removalChoices(set, call.removed, models);
    ASSERT_FALSE(inputs.empty()) << call.variant << " set " << call.set
                                 << ": removed types not in the set";
    const std::string label = scene + " " + call.variant + " set " + std::to_string(call.set);
    bool count_matched = false;
    std::ostringstream counts;
    for (const std::vector<ism::Observation>& input : inputs) {
      ASSERT_EQ(static_cast<int>(input.size()), call.n_in) << label;
      ism::RecognitionStats stats;
      const std::vector<ism::SceneInstance> results = recognizer.recognize(input, &stats);
      const double best = results.empty() ? 0.0 : results.front().confidence;
      if (fixed4(best) != call.best_conf) {
        ++conf_mismatches;
        ADD_FAILURE() << label << ": best_conf " << fixed4(best) << ", original " << call.best_conf;
      }
      count_matched |= static_cast<int>(results.size()) == call.n_results_scene;
      counts << " " << results.size() << " (voters " << stats.voters << ", voted poses "
             << stats.voted_poses << ")";
    }
    if (!count_matched) {
      ++count_mismatches;
      ADD_FAILURE() << label << ": root results" << counts.str() << ", original "
                    << call.n_results_scene << " (voters " << call.n_voters << ", voted poses "
                    << call.n_voted_poses << ")";
    }
  }
  std::printf("[ parity ] %s: %zu calls, best_conf mismatches %d, n_results_scene mismatches %d\n",
              scene.c_str(), golden.calls.size(), conf_mismatches, count_mismatches);
  EXPECT_EQ(conf_mismatches, 0);
  EXPECT_EQ(count_mismatches, 0);
}

INSTANTIATE_TEST_SUITE_P(Story1, IsmParityTest,
                         ::testing::Values("story_1-gedeck.csv", "story_1-Gedeck_Schrank_2.csv",
                                           "story_1-Spuelkorb_3.csv"),
                         [](const auto& info) {
                           std::string n = info.param.substr(8, info.param.size() - 12);
                           for (char& ch : n) {
                             if (!std::isalnum(static_cast<unsigned char>(ch))) ch = '_';
                           }
                           return n;
                         });

}  // namespace
}  // namespace asr::sim
