#include "core/nbv/random_problem.h"

#include <cmath>
#include <random>
#include <stdexcept>
#include <string>

#include "core/common/random.h"
#include "core/geometry/angles.h"

namespace asr::nbv {
namespace {

// The engine with the draws of core/common/random.h: identical on every standard library.
class Rng {
 public:
  explicit Rng(std::uint64_t seed) : engine_(seed) {}
  double uniform(double lo, double hi) { return asr::uniform(engine_, lo, hi); }
  // A point uniform in the square [lo, hi)^2, or the box [lo, hi) per axis, components drawn
  // last first. Draws never share one call's arguments: C++ leaves their order unspecified
  // (GCC evaluates them right to left, clang left to right), and the problem must not depend on
  // the compiler. Last first is the order all earlier results were computed in (GCC's).
  Eigen::Vector2d inSquare(double lo, double hi) {
    const double y = uniform(lo, hi);
    const double x = uniform(lo, hi);
    return {x, y};
  }
  Eigen::Vector3d inBox(const Eigen::Vector3d& lo, const Eigen::Vector3d& hi) {
    const double z = uniform(lo.z(), hi.z());
    const double y = uniform(lo.y(), hi.y());
    const double x = uniform(lo.x(), hi.x());
    return {x, y, z};
  }
  int integer(int lo, int hi) { return uniformInt(engine_, lo, hi); }  // [lo, hi]

 private:
  std::mt19937_64 engine_;
};

}  // namespace

RandomProblemSpec c2LikeSpec() { return {}; }

NbvProblem randomProblem(const RandomProblemSpec& s, std::uint64_t seed) {
  if (s.objects < 1 || s.poses < s.objects || s.min_lines < 1 || s.max_lines < s.min_lines ||
      !(s.room > 3) || s.tables < 1 || !(s.map_resolution > 0) || !(s.cluster_spread >= 0))
    throw std::invalid_argument("invalid random NBV problem spec");
  Rng rng(seed);
  NbvProblem pb;
  const int cells = static_cast<int>(std::lround(s.room / s.map_resolution));
  pb.map = OccupancyGrid(Eigen::Vector2d::Zero(), s.map_resolution, cells, cells, CellState::Free);
  const double wall = 0.1;
  pb.map.fillBox({0, 0}, {s.room, wall}, CellState::Occupied);
  pb.map.fillBox({0, s.room - wall}, {s.room, s.room}, CellState::Occupied);
  pb.map.fillBox({0, 0}, {wall, s.room}, CellState::Occupied);
  pb.map.fillBox({s.room - wall, 0}, {s.room, s.room}, CellState::Occupied);

  std::vector<Eigen::Vector3d> table_centres;
  for (int t = 0; t < s.tables; ++t) {
    const Eigen::Vector2d c = rng.inSquare(1.5, s.room - 1.5);
    const Eigen::Vector2d half = rng.inSquare(0.3, 0.6);
    pb.map.fillBox(c - half, c + half, CellState::Occupied);
    table_centres.emplace_back(c.x(), c.y(), rng.uniform(0.7, 0.9));
  }

  for (int o = 0; o < s.objects; ++o) {
    PoseType type;
    type.name = "object_" + std::to_string(o);
    type.detection_runtime_s = 3.0;
    const int lines = rng.integer(s.min_lines, s.max_lines);
    // A fan around the object's +x, tilted up: where a detector sees the object from.
    for (int l = 0; l < lines; ++l) {
      const double yaw = rng.uniform(-kPi / 3, kPi / 3), up = rng.uniform(0.0, kPi / 4);
      type.lines_O.emplace_back(std::cos(up) * std::cos(yaw), std::cos(up) * std::sin(yaw),
                                std::sin(up));
    }
    const int t = pb.poses.addType(type);
    const Eigen::Vector3d table = table_centres[o % table_centres.size()];
    const Eigen::Vector2d shift = rng.inSquare(-0.5, 0.5);
    const Eigen::Vector3d centre = table + Eigen::Vector3d(shift.x(), shift.y(), 0.05);
    const double facing = rng.uniform(-kPi, kPi);
    const int count = s.poses / s.objects + (o < s.poses % s.objects ? 1 : 0);
    for (int i = 0; i < count; ++i) {
      const Eigen::Vector3d x = centre + rng.inBox({-1, -1, -0.2}, {1, 1, 0.2}) * s.cluster_spread;
      const double yaw = facing + rng.uniform(-0.5, 0.5);
      pb.poses.addPose(t, "1", makePlanarPose(x.x(), x.y(), yaw, x.z()));
    }
  }
  // The robot starts somewhere free, away from the walls.
  const OccupancyGrid inflated = pb.map.inflated(pb.params.robot_radius);
  for (int attempt = 0; attempt < 1000; ++attempt) {
    const Eigen::Vector2d xy = rng.inSquare(1.0, s.room - 1.0);
    if (inflated.stateAt(xy) == CellState::Free) {
      pb.current = RobotConfiguration{xy.x(), xy.y(), rng.uniform(-kPi, kPi), 0.0, 0.0};
      return pb;
    }
  }
  throw std::runtime_error("random NBV problem: no free start position");
}

}  // namespace asr::nbv
