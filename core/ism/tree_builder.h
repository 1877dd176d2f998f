#pragma once
// Learning a scene model, a tree of ISMs, from one demonstration (paper Sec. IV-B;
// docs/original-system.md, ISM tree building): the heuristic trainer's agglomerative clustering of
// the tracks with the direction relation heuristic, one sub-ISM per accepted pair, the rest in the
// root ISM.

#include "core/ism/ism_model.h"

namespace asr::ism {

struct LearningParams {
  enum Mode {
    Tree,  // hierarchical clustering into sub-ISMs (the original trainer.launch)
    Flat,  // one single ISM relating every object to one reference (paper Fig. 2, 3)
  };
  Mode mode = Tree;
  double static_break_ratio = 0.01;  // direction breaks allowed per common time step
  double together_ratio = 0.90;      // minimum fraction of time steps two tracks share
  double max_angle_deviation = 0.7853981633974483;  // rad (45°): direction change = one break

  // Throws std::invalid_argument naming the field: ratios in [0, 1], angle in (0, pi].
  void validate() const;
};

// A cluster of the heuristic is accepted only above this confidence (hard-coded in the original).
inline constexpr double kClusterAcceptanceConfidence = 0.7;

// Learns the tree of ISMs for `demo`. The tracks start in demonstration order. While at least 3
// tracks remain, findDirectionRelation picks a pair; if it is accepted (confidence > 0.7) and
// does not hold all tracks, the pair is learnt as ISM "<scene>_sub<k>" (k = 0, 1, ... in creation
// order; members in track order) and its reference track takes the place of the first of the two
// tracks. The remaining tracks form the root ISM "<scene>". Flat mode learns the root from all
// tracks at once. The result holds the root at index 0 and the other ISMs in breadth-first order
// (children in member order), with parent, children, heights and max_height set. Throws
// std::invalid_argument for an empty demonstration, tracks of different lengths, a duplicate
// object or invalid parameters.
IsmTree learnSceneModel(const Demonstration& demo, const LearningParams& params = {});

// Appends `tree` to `models` and returns its scene index. Its ids must refer to models' name
// tables (as demonstrationFromScenario interns them). Throws std::invalid_argument when a scene of
// the same name exists or an id is out of range.
int addSceneModel(SceneModelSet& models, IsmTree tree);

}  // namespace asr::ism
