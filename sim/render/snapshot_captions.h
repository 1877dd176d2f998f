#pragma once
// The text of the step pictures: captions (step, state, objects searched, utility, inverse cost
// terms, simulated time; docs/rendering.md) and the legends that explain their colours.

#include <string>
#include <vector>

#include "core/asr/step_record.h"
#include "sim/render/text_overlay.h"

namespace asr::sim {

// The step's caption headed "Step N  |  what": its state and time, what was searched, the NBV
// and its costs, predictions, detections and scenes.
std::vector<TextLine> stepCaption(const StepRecord& step, const std::string& what);
std::vector<TextLine> overviewCaption(const StepRecord& step);  // stepCaption(step, "overview")
std::vector<TextLine> overviewLegend();

std::vector<TextLine> topViewCaption(const StepRecord& step);
// One entry per NBV iteration (its colour, hexagon radius and positions), then the markers.
std::vector<TextLine> topViewLegend(const StepRecord& step);

// `which` is "left" or "right".
std::vector<TextLine> cameraCaption(const StepRecord& step, const std::string& which);

// One line for the step's row of the contact sheet: its number and time, what kind of view it
// was, the types searched and the objects detected.
std::string contactSheetLabel(const StepRecord& step);

}  // namespace asr::sim
