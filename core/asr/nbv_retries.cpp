#include "core/asr/nbv_retries.h"

namespace asr {

nbv::NbvResult estimateWithRetries(nbv::NbvProblem& problem, const nbv::ViewIndex& index,
                                   int retries, int& retried) {
  nbv::NbvResult estimate = nbv::estimateNbv(problem, index);
  retried = 0;
  while (!estimate.found && problem.params.spacing_rule == nbv::SpacingRule::Doubling &&
         retried < retries && problem.params.start_spacing / 2 >= problem.params.min_spacing) {
    problem.params.start_spacing /= 2;
    estimate = nbv::estimateNbv(problem, index);
    ++retried;
  }
  return estimate;
}

}  // namespace asr
