#include "core/asr/asr_parameters.h"

namespace asr {

AsrParameters::AsrParameters(const StateMachineParameters& state_machine,
                             const ism::RecognitionParams& recognition_,
                             const nbv::NbvSettings& nbv_, const Robot& robot)
    : StateMachineParameters(state_machine), recognition(recognition_), nbv(nbv_, robot) {
  throwIfInvalid(StateMachineParameters::validate(), "state machine");
  throwIfInvalid(recognition.validate(), "recognition");
  nbv::requireValid(nbv);
}

void AsrParameters::usePapersLoop() {
  // Sec. VI-A/B: no search past the paper (docs/asr-loop.md, "A search that does not give up").
  direct_search = false;
  widening_steps = 0;
  // Sec. VII: every modelled scene is present; no scene is judged absent.
  absence_probability = 0;
  place_on_support = false;
  occlusion_by_found_objects = false;
  aim_views = false;  // the NBV as Algorithm 1 returns it
  nbv_retries = 0;    // one run of Algorithm 1
  // Sec. VI-B: updateSet(V) on the poses in the frustum; updateSet(V_N) when V_C retires none.
  seen_test = SeenTest::Centre;
  update_fallback = UpdateFallback::Nbv;
  // Algorithm 1: doubled resolution, halved area, until the best moves less than a threshold.
  // The paper gives neither threshold nor floor: 5 cm, the base's goal tolerance (closer
  // positions are one goal to navigation); a floor of 1/128 m only bounds the cost, as the
  // positions double per step (no estimate of C1 or C2 reaches it).
  nbv.spacing_rule = nbv::SpacingRule::Doubling;
  nbv.box_rule = nbv::BoxRule::HalvedArea;
  nbv.stop_rule = nbv::StopRule::PositionChange;
  nbv.position_threshold = 0.05;
  nbv.min_spacing = 1.0 / 128;
  nbv.refine_other_set = false;
  // Algorithm 2: the power set of the target objects, rated by the mean utility times i.
  nbv.object_set_search = nbv::ObjectSetSearch::PowerSet;
  nbv.aggregation = nbv::Aggregation::MeanTimesInverseCost;
  // Sec. VI-C: un and updateSet measure the lines against the view direction x(V).
  nbv.line_reference = nbv::LineReference::OpticalAxis;
  // Algorithm 3 as written; sigma, which the paper does not give, the original's 2 m.
  nbv.cost_terms = nbv::CostTerms::Paper;
  nbv.sigma_base = 2.0;
}

}  // namespace asr
