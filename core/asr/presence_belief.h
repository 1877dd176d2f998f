#pragma once
// Per scene, the belief that it is present, from what the run has looked at and found
// (docs/asr-loop.md, "Presence and absence"). Bayes' rule on two hypotheses per scene s:
// present (its objects stand somewhere on the support surfaces) or absent (none of its own
// objects are in the room). With prior p0 and the likelihoods L1, L0 of the evidence,
//
//   P(s present | evidence) = p0 L1 / (p0 L1 + (1 - p0) L0).
//
// The evidence and its likelihoods:
// - a complete instance of s at the required confidence: s is present (P = 1);
// - an object only s has, found: it cannot be there when s is absent (L0 = 0, P = 1): the
//   detector is assumed to report no object that is not there (false_positive_rate 0);
// - an object s shares with other scenes, found but not in s's best instance: it stands where s
//   would not put it; L1 takes a factor `unmatched_likelihood` per such object, L0 none (the
//   other scenes explain it);
// - the objects of s not found: the scene stands at surface sample k with prior pi_s(k)
//   (scenePlacePrior, core/asr/scene_place_prior.h); every look that held sample k and
//   searched a type of a missing object of s missed it there with probability m, independently
//   per look, so L1 takes q_s = sum_k pi_s(k) prod_looks m (1 where no look held k); L0 = 1.
// The objects of a scene are taken to stand together (one location per scene), so one look at a
// place counts once for the scene, not once per object.

#include <vector>

#include "core/episode/identity_catalogue.h"

namespace asr {

struct PresenceSettings {
  double prior = 0.5;  // p0: a scene's presence before any look
  // m: the chance that a look holding a sample misses a scene standing there. The detector's own
  // miss rate is a lower bound; what the sample test does not model (an object's lines of sight,
  // partial views, objects hiding each other) makes it larger.
  double look_miss = 0.3;
  double unmatched_likelihood = 0.1;  // per shared object found outside the scene's instance
};

// What the belief knows of one scene: its objects (with their types) and where it may stand.
struct SceneEvidenceModel {
  std::vector<ObjectId> objects;
  std::vector<TypeId> types;        // per object
  std::vector<double> place_prior;  // pi_s per surface sample, summing to 1 (empty: no samples)
};

// One scene's state after a recognition: complete at the required confidence, and which of its
// objects its best instance matched.
struct SceneRecognition {
  bool recognised = false;
  std::vector<ObjectId> matched;
};

class PresenceBelief {
 public:
  // Throws std::invalid_argument for settings outside (0, 1) (prior), [0, 1] (look_miss,
  // unmatched_likelihood), or a place prior of another length than `samples`.
  PresenceBelief(std::vector<SceneEvidenceModel> scenes, int samples, PresenceSettings settings);

  // A look held these surface samples (ascending, no repeats) and searched `types`: for every
  // scene with a missing object of those types, each held sample's chance to hide it is
  // multiplied by m.
  void look(const std::vector<int>& samples, const std::vector<TypeId>& types);
  // The objects found so far (every one, any scene) and the latest recognition of each scene.
  void update(const std::vector<ObjectId>& found, const std::vector<SceneRecognition>& scenes);

  int sceneCount() const { return static_cast<int>(scenes_.size()); }
  double presence(int scene) const;  // P(present | evidence), in [0, 1]
  bool recognised(int scene) const { return state_.at(scene).recognised; }
  // Decided: recognised (present), or judged absent at a presence of at most `epsilon`.
  bool decided(int scene, double epsilon) const;
  // The prior mass of scene `scene` at `sample` not yet ruled out: pi_s(k) prod m (0 for a scene
  // found, recognised or without samples). What a look at the sample may still find.
  double unexplained(int scene, int sample) const;
  // Objects of `scene` not found yet.
  std::vector<ObjectId> missing(int scene) const;

 private:
  struct SceneState {
    std::vector<double> miss;  // per sample: prod over the looks that held it of m
    bool recognised = false;
    bool own_object_found = false;  // an object no other scene has
    int unmatched = 0;              // shared objects found outside the best instance
  };

  std::vector<SceneEvidenceModel> scenes_;
  std::vector<std::vector<bool>> exclusive_;  // per scene, per object: no other scene has it
  std::vector<ObjectId> found_;               // ascending
  std::vector<SceneState> state_;
  PresenceSettings settings_;
  int samples_;

  bool isFound(ObjectId object) const;
};

}  // namespace asr
