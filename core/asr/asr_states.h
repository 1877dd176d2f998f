#pragma once
// One function per state of the ASR machine (core/asr/state_machine.h): each does the state's
// work on the run's context and returns its outcome; where that leads is the table's business.
// The states that need the robot (the first detection, the moves and the detections after them)
// are given the result of the look that lookOf asked the episode for (core/asr/asr_strategy.h).
// docs/asr-loop.md describes every state.

#include "core/asr/loop_context.h"
#include "core/asr/state_machine.h"
#include "core/episode/look.h"

#include <optional>

namespace asr {

// The look a state needs the robot for: the first detection (every type of every scene where the
// robot stands), MOVE_TO_VIEW and the OBJECT_DETECTION after it (the NBV and its object set),
// DIRECT_SEARCH's move and detection (the chosen view, every missing type); nothing for the
// others.
std::optional<Look> lookOf(State state, const LoopContext& ctx);

// Top level (asr_states.cpp).
Outcome initialObjectDetection(LoopContext& ctx, const DetectionResult& detected);
Outcome sceneRecognition(LoopContext& ctx);
Outcome posePrediction(LoopContext& ctx);

// OBJECT_SEARCH (search_states.cpp).
Outcome nbvSetPointCloud(LoopContext& ctx);
Outcome nbvCalculation(LoopContext& ctx);
Outcome moveToView(LoopContext& ctx, const MoveResult& moved);
Outcome searchDetection(LoopContext& ctx, const DetectionResult& detected);
Outcome nbvUpdatePointCloud(LoopContext& ctx);

// DIRECT_SEARCH (direct_search_states.cpp).
Outcome directSearch(LoopContext& ctx);
Outcome directMove(LoopContext& ctx, const MoveResult& moved);
Outcome directDetection(LoopContext& ctx, const DetectionResult& detected);
// Every type of the sought scenes' objects still missing, ascending: what DIRECT_SEARCH detects.
std::vector<TypeId> soughtTypes(const LoopContext& ctx);

// The handler of `state`, one that needs no look (std::logic_error for the others).
Outcome runState(State state, LoopContext& ctx);

}  // namespace asr
