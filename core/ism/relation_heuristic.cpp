#include "core/ism/relation_heuristic.h"

#include <algorithm>
#include <cmath>

namespace asr::ism {
namespace {

// Angle (rad) between two vectors; 0 when one of them has no direction.
double angleBetween(const Eigen::Vector3d& a, const Eigen::Vector3d& b) {
  const double cross = a.cross(b).norm();
  const double dot = a.dot(b);
  if (cross == 0.0 && dot == 0.0) return 0.0;
  return std::atan2(cross, dot);
}

}  // namespace

DirectionBreaks directionBreaks(const PoseSequence& a, const PoseSequence& b,
                                double max_angle_deviation) {
  DirectionBreaks out;
  Eigen::Vector3d reference = Eigen::Vector3d::Zero();
  double distance_sum = 0.0;
  const std::size_t n = std::min(a.size(), b.size());
  for (std::size_t t = 0; t < n; ++t) {
    if (!a[t] || !b[t]) continue;
    const Eigen::Vector3d d_W = b[t]->translation() - a[t]->translation();
    const Eigen::Vector3d v_A = a[t]->linear().transpose() * d_W;
    distance_sum += d_W.norm();
    if (out.common > 0 && angleBetween(reference, v_A) > max_angle_deviation) {
      ++out.breaks;
      reference = v_A;
    }
    if (out.common == 0) reference = v_A;
    ++out.common;
  }
  if (out.common > 0) out.mean_distance = distance_sum / out.common;
  return out;
}

std::optional<RelationCluster> findDirectionRelation(const std::vector<MemberTrack>& tracks,
                                                     const DirectionRelationParams& params) {
  std::optional<RelationCluster> best;
  for (std::size_t i = 0; i < tracks.size(); ++i) {
    const PoseSequence& a = tracks[i].poses;
    std::optional<RelationCluster> winner;  // the candidate of this A
    for (std::size_t j = 0; j < tracks.size(); ++j) {
      if (j == i) continue;
      const DirectionBreaks r = directionBreaks(a, tracks[j].poses, params.max_angle_deviation);
      if (r.common == 0 || r.common < static_cast<double>(a.size()) * params.together_ratio)
        continue;
      if (!(r.breaks < r.common * params.static_break_ratio)) continue;
      if (winner && !(r.mean_distance < winner->distance)) continue;
      winner = RelationCluster{static_cast<int>(std::min(i, j)), static_cast<int>(std::max(i, j)),
                               1.0 - static_cast<double>(r.breaks) / r.common, r.mean_distance};
    }
    if (!winner) continue;
    const bool better =
        !best || winner->confidence > best->confidence ||
        (winner->confidence == best->confidence && winner->distance < best->distance);
    if (better) best = winner;
  }
  return best;
}

}  // namespace asr::ism
