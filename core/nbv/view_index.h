#pragma once
// The part of the NBV rating that depends on the parameters alone, not on the predicted poses:
// the camera orientations (golden-angle spiral within the PTU's tilt limits), their pivot frames
// and heights, the distance bands, the fitted rating shapes, and a cube map of directions that
// lists, per direction cell and distance band, the orientations whose frustum (or, when only
// utilities matter, whose ua cone) can contain a pose seen in that direction from a position's
// reference point. Built once per parameter set (a few ms) and shared, read-only, by every
// estimation with those parameters: the ASR loop builds it once per run.

#include <algorithm>
#include <vector>

#include <Eigen/Core>

#include "core/nbv/candidate_sampling.h"
#include "core/nbv/nbv_parameters.h"
#include "core/nbv/raised_cosine.h"

namespace asr::nbv {

class ViewIndex {
 public:
  // Throws std::invalid_argument for invalid parameters or when no orientation is reachable.
  explicit ViewIndex(const NbvParameters& params);

  // Whether an estimation with `params` may use this index: every field it was built from
  // (sensor, mount, PTU, orientations, the utility switches and the aggregation) is equal.
  bool compatibleWith(const NbvParameters& params) const;

  struct Frame {
    Eigen::Matrix3d R_WP;  // columns: view axis, left, up
    double z = 0;          // pivot height
    double dz = 0;         // z - referenceHeight()
  };

  const std::vector<OrientationSample>& orientations() const { return orientations_; }
  const Frame& frame(int q) const { return frames_[q]; }
  // tan(fovx / 2) and tan(fovy / 2) of each camera's frustum.
  double tanHalfFovX() const { return tan_half_fovx_; }
  double tanHalfFovY() const { return tan_half_fovy_; }
  // Every position's poses are measured from its reference point at this height.
  double referenceHeight() const { return z_ref_; }
  // Beyond this distance from the reference point no camera of any orientation sees a pose.
  double reach() const { return reach_; }
  // Closer than this no frustum's near plane is reached.
  double nearest() const { return d0_; }
  int bandCount() const { return static_cast<int>(band_lo_.size()); }
  int bandOf(double dist) const {
    int b = 0;
    while (b + 1 < bandCount() && dist >= band_lo_[b + 1]) ++b;
    return b;
  }
  // The cube map cell of a unit direction (inline: it runs once per pose and position).
  int cellOf(const Eigen::Vector3d& d) const {
    const Eigen::Vector3d a = d.cwiseAbs();
    const int axis = a.x() >= a.y() ? (a.x() >= a.z() ? 0 : 2) : (a.y() >= a.z() ? 1 : 2);
    const int face = axis * 2 + (d[axis] < 0 ? 1 : 0);
    const double inv = 1.0 / a[axis];
    constexpr int G = kCubeCells;
    const int iu = std::clamp(static_cast<int>((d[(axis + 1) % 3] * inv + 1) * 0.5 * G), 0, G - 1);
    const int iv = std::clamp(static_cast<int>((d[(axis + 2) % 3] * inv + 1) * 0.5 * G), 0, G - 1);
    return face * G * G + iu * G + iv;
  }
  // The orientations that may see a pose in cell `cell` and band `band`: list items [begin, end).
  const int* listBegin(int cell, int band) const {
    return items_.data() + start_[static_cast<std::size_t>(cell) * bandCount() + band];
  }
  const int* listEnd(int cell, int band) const {
    return items_.data() + start_[static_cast<std::size_t>(cell) * bandCount() + band + 1];
  }
  std::size_t listItems() const { return items_.size(); }

  // True when a pose can be skipped for utility once no active line of sight of it is within
  // lineSkipCosine(band) of the reference point's ray (un = 0 in every orientation).
  bool linesPrefilter() const { return lines_prefilter_; }
  double lineSkipCosine(int band) const { return line_skip_cos_[band]; }
  // The mean aggregation divides by culled pose counts, so every pose in a frustum counts.
  bool countsNeeded() const { return counts_needed_; }

  const RaisedCosineOfCosine& sideShape() const { return side_shape_; }
  const RaisedCosineOfCosine& normalShape() const { return normal_shape_; }
  const RaisedCosineShape& depthShape() const { return depth_shape_; }

  static constexpr int kCubeCells = 32;  // per face side

 private:
  static constexpr int kBlock = 4;  // cells per side of a block sharing one candidate list

  // Per distance band, the region a list must cover: the horizontal half-width tangent of its
  // pyramid (< 0: nothing of the band is seen), its circumscribed cone's half-angle, the angular
  // margin of the apex's offset from the reference point, and the side planes' normalisers.
  struct BandRegions {
    bool need_frustum = false;  // the whole frustum (counts) rather than ua's cone
    std::vector<double> tx, cone, margin, inv_nx;
    double inv_ny = 0;
  };
  // Per cube cell (iu, iv) and band: the bound on the cosine to an orientation's axis and on its
  // side-plane distances; and the widest angle bound of all.
  struct CellBounds {
    std::vector<double> cos_limit, plane_limit;
    double widest_angle = 0;
  };
  BandRegions bandRegions() const;
  CellBounds cellBounds(const BandRegions& regions) const;
  std::vector<std::vector<int>> blockCandidates(double widest_angle) const;
  void buildLists();

  NbvParameters params_;
  std::vector<OrientationSample> orientations_;
  std::vector<Frame> frames_;
  // ua and un as functions of their angles' cosines, ud of the distance from the middle depth
  // (no acos, cos in the inner loop)
  RaisedCosineOfCosine side_shape_, normal_shape_;
  RaisedCosineShape depth_shape_;
  double tan_half_fovx_ = 0, tan_half_fovy_ = 0;
  double z_ref_ = 0, dz_max_ = 0, reach_ = 0, d0_ = 0;
  double camera_offset_ = 0;     // camera centres from the reference point: dz_max + b / 2
  std::vector<double> band_lo_;  // lower distance of each band
  bool counts_needed_ = false;
  bool lines_prefilter_ = false;
  std::vector<double> line_skip_cos_;  // per band
  // CSR over (cell, band): items_[start_[cell * bands + band] .. start_[... + 1]).
  std::vector<int> start_, items_;
};

}  // namespace asr::nbv
