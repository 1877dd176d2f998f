#pragma once
// The replay page of a run (docs/rendering.md, "Replay"): one self-contained HTML file that a
// browser opens from disk, with no server. The page is assets/replay/replay.html with its script
// assets/replay/replay.js; three.js and its OrbitControls (third_party/three, MIT) ride along as
// base64 data: URLs of the page's import map, and the run as one JSON object (replay_data.h).

#include <filesystem>
#include <string>

#include "sim/assets/mesh_loader.h"
#include "sim/replay/replay_data.h"

namespace asr::sim {

// The page for `data_json` (replayDataJson). Reads the template, the script and three.js from the
// compiled-in folders; throws std::runtime_error naming a file that is missing or a template that
// lacks one of its placeholders.
std::string replayPage(const std::string& title, const std::string& data_json);

// Writes the run's page to `file` atomically (creating its folder).
void writeReplay(const std::filesystem::path& file, const ReplayRun& run, MeshLibrary& meshes);

}  // namespace asr::sim
