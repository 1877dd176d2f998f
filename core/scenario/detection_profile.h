#pragma once
// Detection profiles (docs/simulator.md, "Detection profiles"): named sets of the simulated
// detector's settings, so that a batch states which detector it measured with. `ideal` is the
// defaults of DetectionSimParams: half of a box's corners in the frustum, both cameras, no noise,
// no missed and no false detections. `original` is the original system's simulated recogniser
// (asr_fake_object_recognition, Rating::rateBBandNormal and ErrorSimulation) with its public
// parameters: every corner inside, either camera (its launch file's OR), 10 % of detections
// dropped and 1 cm / 0.02 rad of noise per axis (its cfg's values), its favourable angle ours.

#include <string>
#include <vector>

#include "core/scenario/simulation_parameters.h"
#include "core/world/detector_model.h"

namespace asr {

// "ideal" | "original" (stable: used in files).
const char* toString(DetectionProfile profile);
// Inverse of toString; throws std::invalid_argument naming the accepted names.
DetectionProfile parseDetectionProfile(const std::string& name);
// Every profile's name, in declaration order.
std::vector<std::string> detectionProfileNames();

// The settings of `profile` (its `profile` member set to it).
DetectionSimParams detectionSettings(DetectionProfile profile);

// The keys of the `simulation.detection` section whose values in `d` differ from those of
// d.profile's settings, in the section's order: what a scenario changed of its profile.
std::vector<std::string> keysOffProfile(const DetectionSimParams& d);

// What a strategy may know of the detector these settings make (core/world/detector_model.h).
DetectorModel detectorModelOf(const DetectionSimParams& d);

}  // namespace asr
