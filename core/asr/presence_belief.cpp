#include "core/asr/presence_belief.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>

namespace asr {

PresenceBelief::PresenceBelief(std::vector<SceneEvidenceModel> scenes, int samples,
                               PresenceSettings settings)
    : scenes_(std::move(scenes)), settings_(settings), samples_(samples) {
  const auto inUnit = [](double v) { return std::isfinite(v) && v >= 0 && v <= 1; };
  if (!(settings.prior > 0 && settings.prior < 1))
    throw std::invalid_argument("presence belief: prior must be in (0, 1)");
  if (!inUnit(settings.look_miss) || !inUnit(settings.unmatched_likelihood))
    throw std::invalid_argument(
        "presence belief: look_miss and unmatched_likelihood must be in [0, 1]");
  if (samples < 0) throw std::invalid_argument("presence belief: negative sample count");
  for (const SceneEvidenceModel& s : scenes_) {
    if (s.types.size() != s.objects.size())
      throw std::invalid_argument("presence belief: one type per object");
    if (!s.place_prior.empty() && static_cast<int>(s.place_prior.size()) != samples)
      throw std::invalid_argument("presence belief: a place prior needs one weight per sample");
  }
  for (std::size_t s = 0; s < scenes_.size(); ++s) {
    std::vector<bool> own;
    for (const ObjectId o : scenes_[s].objects) {
      bool shared = false;
      for (std::size_t t = 0; t < scenes_.size(); ++t)
        shared = shared ||
                 (t != s && std::find(scenes_[t].objects.begin(), scenes_[t].objects.end(), o) !=
                                scenes_[t].objects.end());
      own.push_back(!shared);
    }
    exclusive_.push_back(std::move(own));
    state_.push_back({std::vector<double>(scenes_[s].place_prior.size(), 1.0), false, false, 0});
  }
}

bool PresenceBelief::isFound(ObjectId object) const {
  return std::binary_search(found_.begin(), found_.end(), object);
}

void PresenceBelief::look(const std::vector<int>& samples, const std::vector<TypeId>& types) {
  for (std::size_t s = 0; s < scenes_.size(); ++s) {
    SceneState& st = state_[s];
    if (st.miss.empty()) continue;
    bool searched = false;
    for (std::size_t i = 0; i < scenes_[s].objects.size(); ++i)
      searched =
          searched || (!isFound(scenes_[s].objects[i]) &&
                       std::find(types.begin(), types.end(), scenes_[s].types[i]) != types.end());
    if (!searched) continue;
    for (const int k : samples) {
      if (k < 0 || k >= samples_)
        throw std::out_of_range("presence belief: no sample " + std::to_string(k));
      st.miss[static_cast<std::size_t>(k)] *= settings_.look_miss;
    }
  }
}

void PresenceBelief::update(const std::vector<ObjectId>& found,
                            const std::vector<SceneRecognition>& scenes) {
  if (scenes.size() != scenes_.size())
    throw std::invalid_argument("presence belief: one recognition per scene");
  found_ = found;
  std::sort(found_.begin(), found_.end());
  for (std::size_t s = 0; s < scenes_.size(); ++s) {
    SceneState& st = state_[s];
    st.recognised = scenes[s].recognised;
    st.own_object_found = false;
    st.unmatched = 0;
    for (std::size_t i = 0; i < scenes_[s].objects.size(); ++i) {
      const ObjectId o = scenes_[s].objects[i];
      if (!isFound(o)) continue;
      if (exclusive_[s][i]) st.own_object_found = true;
      const auto& matched = scenes[s].matched;
      if (!exclusive_[s][i] && std::find(matched.begin(), matched.end(), o) == matched.end())
        ++st.unmatched;
    }
  }
}

double PresenceBelief::presence(int scene) const {
  const SceneState& st = state_.at(scene);
  if (st.recognised || st.own_object_found) return 1.0;
  double q = st.miss.empty() ? 1.0 : 0.0;  // no samples: nothing can rule the scene out
  for (std::size_t k = 0; k < st.miss.size(); ++k) q += scenes_[scene].place_prior[k] * st.miss[k];
  const double l1 = std::pow(settings_.unmatched_likelihood, st.unmatched) * q;
  const double p0 = settings_.prior;
  return p0 * l1 / (p0 * l1 + (1 - p0));
}

bool PresenceBelief::decided(int scene, double epsilon) const {
  return recognised(scene) || presence(scene) <= epsilon;
}

double PresenceBelief::unexplained(int scene, int sample) const {
  const SceneState& st = state_.at(scene);
  if (st.recognised || st.own_object_found || st.miss.empty()) return 0;
  return scenes_[scene].place_prior.at(sample) * st.miss.at(sample);
}

std::vector<ObjectId> PresenceBelief::missing(int scene) const {
  std::vector<ObjectId> out;
  for (const ObjectId o : scenes_.at(scene).objects)
    if (!isFound(o)) out.push_back(o);
  return out;
}

}  // namespace asr
