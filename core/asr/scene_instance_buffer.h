#pragma once
// The buffer of incomplete scene instances (paper Sec. VI-A): SCENE_RECOGNITION replaces its
// content with every instance that misses objects, POSE_PREDICTION takes instances out of it to
// predict from. Taking is either greedy (the paper: the best-rated instance first, ties drawn at
// random, so only the order of processing is set) or by importance resampling (the original
// system, docs/original-system.md, Scene-instance buffer). Randomness only from the generator
// passed in.

#include <random>
#include <vector>

#include "core/ism/recognizer.h"

namespace asr {

class SceneInstanceBuffer {
 public:
  // Replaces the content by `instances` (kept by descending confidence, stable).
  void replace(std::vector<ism::SceneInstance> instances);

  bool empty() const { return instances_.empty(); }
  std::size_t size() const { return instances_.size(); }
  const std::vector<ism::SceneInstance>& instances() const { return instances_; }

  // Removes and returns the best-rated instance; among equally rated ones (within 1e-9) one is
  // drawn uniformly. Throws std::logic_error when empty.
  ism::SceneInstance takeBest(std::mt19937_64& rng);

  // The original's get_point_cloud: of every scene the m best instances take part, m being the
  // smallest per-scene count (equal_results_number); `draws` are drawn from them with
  // replacement, with probability proportional to confidence (uniform if all are 0). Returns the
  // distinct drawn instances, each with how often it was drawn, and removes them from the buffer;
  // the rest stays. Throws std::logic_error when empty, std::invalid_argument for draws < 1.
  struct Drawn {
    ism::SceneInstance instance;
    int times = 0;
  };
  std::vector<Drawn> takeResampled(int draws, std::mt19937_64& rng);

 private:
  std::vector<ism::SceneInstance> instances_;
};

}  // namespace asr
