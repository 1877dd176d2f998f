#pragma once
// The plots of `asr evaluate` (docs/evaluation.md, "Plots"), drawn with cairo on a VectorCanvas
// (sim/render/vector_canvas.h), so each is a PNG, an SVG and a PDF of one layout:
//  - success rate against magnitude, one line per strategy, with Wilson 95 % interval bars, in
//    two panels (all objects found, all scenes recognised);
//  - the scores (core/evaluation/run_scores.h) against magnitude, one line per strategy, in two
//    panels (efficiency, time over coverage's), medians with their 95 % intervals;
//  - the reliability of the scene presence predictions (core/evaluation/reliability.h): per
//    magnitude a panel, per strategy a line through its non-empty bins at (mean predicted
//    probability, observed frequency), each point's area by its count and labelled with it,
//    beside the diagonal of perfect calibration;
//  - the distribution of views per strategy: at each magnitude a box from the 25th to the 75th
//    percentile, the median across it and whiskers to the 10th and 90th percentiles.

#include <vector>

#include "core/evaluation/batch_summary.h"
#include "core/evaluation/run_record.h"
#include "sim/render/vector_canvas.h"

namespace asr::sim {

VectorCanvas successRatePlot(const evaluation::BatchSummary& summary, const std::string& title);
// Efficiency and time relative to coverage against magnitude, medians with their 95 % intervals.
VectorCanvas scoresPlot(const evaluation::BatchSummary& summary, const std::string& title);
VectorCanvas reliabilityPlot(const evaluation::BatchSummary& summary, const std::string& title);
VectorCanvas viewsPlot(const std::vector<evaluation::RunRecord>& records,
                       const evaluation::BatchSummary& summary, const std::string& title);

}  // namespace asr::sim
