#include "tests/support/sample_steps.h"

#include <algorithm>
#include <cmath>
#include <memory>
#include <optional>
#include <random>

#include "core/common/random.h"
#include "core/geometry/stereo_frustum.h"
#include "core/nbv/nbv_estimator.h"
#include "core/scenario/scenario_catalogue.h"

namespace asr::sim {
namespace {

struct Missing {
  const PlacedObject* object;
  ObjectId id;
  int type;  // index in the predicted poses
};

nbv::PredictedPoses withoutFound(const nbv::PredictedPoses& poses,
                                 const std::vector<Detection>& found) {
  nbv::PredictedPoses kept;
  for (const nbv::PoseType& t : poses.types()) kept.addType(t);
  for (const nbv::PredictedPose& p : poses.poses()) {
    const bool is_found = std::any_of(
        found.begin(), found.end(), [&](const Detection& d) { return d.object.value == p.object; });
    if (is_found) continue;
    const std::size_t i = kept.addPose(p.type, p.instance_id, p.X_WB, p.object);
    for (std::size_t l = 0; l < p.active.size(); ++l) kept.setActive(i, l, p.active[l] != 0);
  }
  return kept;
}

std::vector<SceneSnapshot> sceneSnapshots(const Scenario& s, const Constellation& c,
                                          const IdentityCatalogue& catalogue,
                                          const std::vector<Detection>& found) {
  std::vector<SceneSnapshot> scenes;
  for (const SceneDemonstration& demo : s.scenes) {
    SceneSnapshot snap;
    snap.name = demo.name;
    int total = 0;
    for (const ObjectTrajectory& t : demo.trajectories) {
      ++total;
      const std::optional<ObjectId> object = catalogue.findObject(t.type, t.id);
      for (const Detection& d : found) {
        if (object && d.object == *object) snap.matched.push_back(d);
      }
    }
    if (total == 0) continue;  // a recorded demonstration: its objects are not listed here
    snap.missing = total - static_cast<int>(snap.matched.size());
    snap.confidence = static_cast<double>(snap.matched.size()) / total;
    snap.complete = snap.missing == 0;
    // The reference sits at the first matched object (the first placed one before any match).
    snap.X_WF = snap.matched.empty() ? c.objects.front().X_WO : snap.matched.front().X_WO;
    scenes.push_back(snap);
  }
  return scenes;
}

}  // namespace

std::vector<StepRecord> sampleSearch(const Scenario& s, const Constellation& c,
                                     const OccupancyGrid& map, const SampleSearchSpec& spec,
                                     std::uint64_t seed) {
  std::mt19937_64 rng(seed);
  const auto shared_params = std::make_shared<const nbv::NbvParameters>(s.parameters.nbv, s.robot);
  const nbv::NbvParameters& params = *shared_params;
  const nbv::ViewIndex index(params);  // one sensor set-up for every step
  const auto catalogue = std::make_shared<const IdentityCatalogue>(catalogueOf(s, c));
  nbv::PredictedPoses poses;
  for (const PlacedObject& placed : c.objects) {
    if (poses.typeIndex(placed.type) >= 0) continue;
    const ObjectType* type = s.findType(placed.type);
    poses.addType({type->name, type->lines_of_sight, type->detection_runtime_s,
                   catalogue->findType(type->name)->value});
  }
  std::vector<Missing> missing;
  for (const PlacedObject& placed : c.objects) {
    const int type = poses.typeIndex(placed.type);
    const ObjectId id = *catalogue->findObject(placed.type, placed.id);
    missing.push_back({&placed, id, type});
    for (int i = 0; i < spec.poses_per_object; ++i) {
      // One draw per statement, y first: a call's arguments are evaluated in an unspecified
      // order (GCC right to left, clang left to right), and the pictures must not depend on
      // the compiler; y first is the order the golden pictures were drawn in.
      const double dy = uniform(rng, -spec.position_jitter, spec.position_jitter);
      const double dx = uniform(rng, -spec.position_jitter, spec.position_jitter);
      const Eigen::Vector3d offset(dx, dy, 0);
      const Pose3 jitter = makePlanarPose(0, 0, uniform(rng, -spec.yaw_jitter, spec.yaw_jitter));
      // Made-up box centres: the jittered object origins (pictures only, nothing rates them
      // against the true boxes).
      Pose3 X_WB = placed.X_WO * jitter;
      X_WB.translation() += offset;
      poses.addPose(type, placed.id, X_WB, id.value);
    }
  }

  std::vector<StepRecord> records;
  std::vector<Detection> found;
  RobotConfiguration current = configurationOf(c.robot_start);
  std::vector<Eigen::Vector2d> path{{current.x, current.y}};
  double time = 0;
  for (int step = 1; step <= spec.max_steps && !missing.empty(); ++step) {
    nbv::NbvProblem problem;
    problem.poses = poses;
    for (const Missing& m : missing) problem.target_types.push_back(m.type);
    std::sort(problem.target_types.begin(), problem.target_types.end());
    problem.target_types.erase(
        std::unique(problem.target_types.begin(), problem.target_types.end()),
        problem.target_types.end());
    problem.current = current;
    problem.map = map;
    problem.params = params;
    nbv::NbvResult result = nbv::estimateNbv(problem, index);
    if (!result.found) break;

    StepRecord r;
    r.catalogue = catalogue;
    r.step = step;
    r.state = "NEXT_BEST_VIEW";
    r.before = current;
    r.cameras_before = cameraPoses(s.robot.mount, current);
    r.nbv_parameters = shared_params;
    r.predictions = std::make_shared<const nbv::PredictedPoses>(poses);
    r.seen_from_nbv = posesSeenFromNbv(poses, result, params);
    for (int t : result.best.types) r.searched_types.push_back(TypeId{poses.types()[t].id});
    r.reached = result.best.configuration;
    r.cameras_reached = cameraPoses(s.robot.mount, r.reached);
    const StereoFrustum seen(r.cameras_reached.X_WP, params.mount.stereo_baseline, params.frustum);
    for (auto it = missing.begin(); it != missing.end();) {
      const bool searched =
          std::binary_search(result.best.types.begin(), result.best.types.end(), it->type);
      if (searched && seen.contains(it->object->X_WO.translation(), params.stereo_mode)) {
        r.detected.push_back({it->id, it->object->X_WO});
        it = missing.erase(it);
      } else {
        ++it;
      }
    }
    found.insert(found.end(), r.detected.begin(), r.detected.end());
    r.found = found;
    path.emplace_back(r.reached.x, r.reached.y);
    r.path_W = path;
    time += std::hypot(r.reached.x - current.x, r.reached.y - current.y) / s.robot.max_linear_speed;
    for (int t : result.best.types) time += poses.types()[t].detection_runtime_s;
    r.sim_time_s = time;
    r.scenes = sceneSnapshots(s, c, *catalogue, found);
    r.nbv = std::make_shared<const nbv::NbvResult>(std::move(result));

    poses.updateSet(r.cameras_reached.X_WP, r.nbv->best.types, params);
    poses = withoutFound(poses, found);
    current = r.reached;
    records.push_back(std::move(r));
  }
  return records;
}

}  // namespace asr::sim
