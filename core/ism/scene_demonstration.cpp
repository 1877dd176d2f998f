#include "core/ism/scene_demonstration.h"

#include <stdexcept>

namespace asr::ism {

Demonstration demonstrationFromScenario(const asr::SceneDemonstration& scene,
                                        SceneModelSet& names) {
  const std::string what = "demonstrationFromScenario '" + scene.name + "': ";
  if (scene.trajectories.empty())
    throw std::invalid_argument(what + "no trajectories" +
                                (scene.recording_path.empty()
                                     ? std::string()
                                     : " (it refers to the recording " + scene.recording_path +
                                           "; load that with loadRecordings)"));
  const std::size_t length = scene.trajectories.front().X_WO.size();
  if (length == 0) throw std::invalid_argument(what + "trajectories have no time steps");

  Demonstration demo;
  demo.scene_name = scene.name;
  for (const asr::ObjectTrajectory& trajectory : scene.trajectories) {
    const std::string object = "(type '" + trajectory.type + "', id '" + trajectory.id + "')";
    if (trajectory.X_WO.size() != length)
      throw std::invalid_argument(what + "object " + object + " has " +
                                  std::to_string(trajectory.X_WO.size()) +
                                  " time steps, the first has " + std::to_string(length));
    Track track;
    track.type = internName(names.type_names, trajectory.type);
    track.instance = internName(names.instance_ids, trajectory.id);
    for (const Track& other : demo.tracks)
      if (other.type == track.type && other.instance == track.instance)
        throw std::invalid_argument(what + "object " + object + " appears twice");
    track.poses.assign(trajectory.X_WO.begin(), trajectory.X_WO.end());
    demo.tracks.push_back(std::move(track));
  }
  return demo;
}

}  // namespace asr::ism
