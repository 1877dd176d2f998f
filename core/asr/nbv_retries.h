#pragma once
// NBV_CALCULATION's estimate (docs/asr-loop.md, "What each state does"). Algorithm 1's first grid
// is coarse (0.5 m): a small patch of good positions, e.g. between a table and the inflated
// obstacles around it, can fall between its points. Before giving up, the estimate is repeated
// with the start spacing halved (ours; the paper runs Algorithm 1 once).

#include "core/nbv/nbv_estimator.h"

namespace asr {

// Algorithm 1 on `problem`, and while no view rates, again with problem.params.start_spacing
// halved, at most `retries` times and never below min_spacing (Doubling rule only). The problem
// keeps the start spacing of the last run; `retried` counts the runs after the first.
nbv::NbvResult estimateWithRetries(nbv::NbvProblem& problem, const nbv::ViewIndex& index,
                                   int retries, int& retried);

}  // namespace asr
