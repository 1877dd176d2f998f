#pragma once
// Scene recognition with trees of ISMs (paper Sec. IV-A, IV-B), reproducing the original
// library's algorithm (docs/original-system.md, section 5): level by level from the deepest ISMs
// up, every object votes for reference poses in a voxel grid, each occupied bin yields the best
// mutually consistent set of votes, and every result of an ISM is an input object of its parent.
// Single-threaded and deterministic.

#include <memory>
#include <vector>

#include "core/geometry/pose.h"
#include "core/ism/ism_model.h"
#include "core/ism/rater.h"
#include "core/ism/recognition_parameters.h"

namespace asr::ism {

// One recognised scene instance (a root result).
struct SceneInstance {
  int scene = -1;                    // index into SceneModelSet::scenes
  Pose3 X_WF = Pose3::Identity();    // pose of the scene reference in the world
  double confidence = 0.0;           // (matched rated weight) / W of the root ISM; 1 when complete
  std::vector<Observation> matched;  // the input objects in this instance (each once)
  std::vector<ObjectKey> missing;    // leaf objects of the scene's tree not matched
};

// The size of the voting work of one call (as the original's voting cache reports it).
struct RecognitionStats {
  int voters = 0;       // input objects plus results of non-root ISMs fed to their parents
  int voted_poses = 0;  // votes cast, over all ISMs
};

// Compiled, immutable recogniser for a set of scene models.
class Recognizer {
 public:
  // Throws std::invalid_argument for invalid parameters or an inconsistent model.
  Recognizer(const SceneModelSet& models, const RecognitionParams& params);
  ~Recognizer();
  Recognizer(Recognizer&&) noexcept;
  Recognizer& operator=(Recognizer&&) noexcept;

  // All root results of all scenes, by descending confidence (stable: ties keep scene order and
  // then grid order). Input orientations are normalised. Type or instance ids that no model uses
  // are ignored.
  // With `stats`, also the size of the voting work.
  std::vector<SceneInstance> recognize(const std::vector<Observation>& input,
                                       RecognitionStats* stats = nullptr) const;

  const RecognitionParams& params() const;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace asr::ism
