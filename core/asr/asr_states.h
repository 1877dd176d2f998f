#pragma once
// One function per state of the ASR machine (core/asr/state_machine.h): each does the state's
// work on the run's context and returns its outcome; where that leads is the table's business.
// docs/asr-loop.md describes every state.

#include "core/asr/loop_context.h"
#include "core/asr/state_machine.h"

namespace asr {

// Top level (asr_states.cpp).
Outcome initialObjectDetection(LoopContext& ctx);
Outcome sceneRecognition(LoopContext& ctx);
Outcome posePrediction(LoopContext& ctx);

// OBJECT_SEARCH (search_states.cpp).
Outcome nbvSetPointCloud(LoopContext& ctx);
Outcome nbvCalculation(LoopContext& ctx);
Outcome moveToView(LoopContext& ctx);
Outcome searchDetection(LoopContext& ctx);
Outcome nbvUpdatePointCloud(LoopContext& ctx);

// DIRECT_SEARCH (direct_search_states.cpp).
Outcome directSearch(LoopContext& ctx);
Outcome directMove(LoopContext& ctx);
Outcome directDetection(LoopContext& ctx);

// The handler of `state`.
Outcome runState(State state, LoopContext& ctx);

}  // namespace asr
