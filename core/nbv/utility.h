#pragma once
// The utility measures of the paper's Sec. VI-C for one predicted pose in one view, in the exact
// shape of the original system (docs/original-system.md, NBV utility). `camera` is the view's
// position p (the stereo pivot), `axis` its unit view direction x(V), `x_p` the pose's position.

#include <cstdint>
#include <vector>

#include <Eigen/Core>

#include "core/nbv/nbv_parameters.h"

namespace asr::nbv {

// ua = f(angle(x(V), p->p_F), min(fovx, fovy) / 2): favours poses at the image centre.
double sideUtility(const Eigen::Vector3d& camera, const Eigen::Vector3d& axis,
                   const Eigen::Vector3d& x_p, const FrustumParams& frustum);

// ud = f(|<x(V), p->p_F> - (fcp + ncp)/2|, |fcp - ncp|/2): favours poses half way between the
// clipping planes along the view axis.
double proximityUtility(const Eigen::Vector3d& camera, const Eigen::Vector3d& axis,
                        const Eigen::Vector3d& x_p, const FrustumParams& frustum);

// un = f(min over active lines n of angle(reference, n), threshold), with reference the unit
// ray from x_p to the camera (LineReference::Ray) or -x(V) (OpticalAxis). A pose without lines
// gives 1 (seen from everywhere); one whose lines are all inactive gives 0.
double orientationUtility(const Eigen::Vector3d& camera, const Eigen::Vector3d& axis,
                          const Eigen::Vector3d& x_p, const std::vector<Eigen::Vector3d>& lines_W,
                          const std::vector<std::uint8_t>& active, const NbvParameters& params);

// ua * ud * un, each factor replaced by 1 when its use_* switch is off.
double poseUtility(const Eigen::Vector3d& camera, const Eigen::Vector3d& axis,
                   const Eigen::Vector3d& x_p, const std::vector<Eigen::Vector3d>& lines_W,
                   const std::vector<std::uint8_t>& active, const NbvParameters& params);

}  // namespace asr::nbv
