#include "sim/figures/orientation_sphere.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include "core/geometry/angles.h"
#include "core/geometry/camera_convention.h"
#include "core/nbv/candidate_sampling.h"
#include "core/robot/inverse_kinematics.h"
#include "sim/render/printf_format.h"
#include "sim/render/shape_vertices.h"
#include "sim/render/snapshot_style.h"
#include "sim/render/text_overlay.h"

namespace asr::sim {
namespace {

constexpr double kSphereRadius = 0.45;    // m
constexpr double kSampleSize = 0.05;      // m, cube per orientation with utility
constexpr double kUselessSize = 0.025;    // m, cube per orientation without
constexpr double kPredictionSize = 0.04;  // m, cube per predicted pose
constexpr double kViewDistance = 1.4;     // m, camera to pivot
const Rgba kNoUtility{0.72f, 0.74f, 0.8f, 1.0f};

// Pale yellow (low reward) over orange to dark red (the best).
Rgba rewardColor(double t) {
  const Rgba lo{1.0f, 0.93f, 0.45f, 1.0f}, mid{0.98f, 0.5f, 0.05f, 1.0f},
      hi{0.55f, 0.0f, 0.05f, 1.0f};
  const auto mix = [](const Rgba& a, const Rgba& b, float u) {
    return Rgba{a.r + u * (b.r - a.r), a.g + u * (b.g - a.g), a.b + u * (b.b - a.b), 1.0f};
  };
  const float u = static_cast<float>(std::clamp(t, 0.0, 1.0));
  return u < 0.5f ? mix(lo, mid, 2 * u) : mix(mid, hi, 2 * u - 1);
}

Vertices greatCircle(const Eigen::Vector3d& c, const Eigen::Vector3d& u, const Eigen::Vector3d& v,
                     double r) {
  Vertices out;
  const int n = 64;
  for (int i = 0; i < n; ++i) {
    const double a0 = 2 * kPi * i / n, a1 = 2 * kPi * (i + 1) / n;
    out.push_back(c + r * (std::cos(a0) * u + std::sin(a0) * v));
    out.push_back(c + r * (std::cos(a1) * u + std::sin(a1) * v));
  }
  return out;
}

// The colour scale of the samples at the image's right edge: a bar from reward 0 (bottom) to the
// best (top), labelled, and the grey of orientations without utility below it.
std::vector<PictureLabel> drawRewardColourBar(Image& image, double best, int font_px) {
  const TextPanelStyle style = lightLabelStyle(font_px);
  const int bar_w = std::max(8, image.width / 60);
  const int bar_h = image.height / 2;
  const std::string top = textf("%.2f best", best);
  int label_w = 0;  // the widest label beside the bar
  for (const std::string& label : {top, std::string("0"), std::string("no utility")})
    label_w = std::max(label_w, measureTextPanel({TextLine(label)}, style).width);
  const int x0 = image.width - bar_w - 4 - label_w - 4;  // room for the labels
  const int y0 = std::max(image.height / 6, 4 * font_px);
  for (int y = 0; y < bar_h; ++y) {
    const Rgba8 c = toRgba8(rewardColor(1.0 - static_cast<double>(y) / (bar_h - 1)));
    for (int x = 0; x < bar_w; ++x) image.set(x0 + x, y0 + y, c);
  }
  const Rgba8 grey = toRgba8(kNoUtility);
  for (int y = 0; y < bar_w; ++y)
    for (int x = 0; x < bar_w; ++x) image.set(x0 + x, y0 + bar_h + bar_w + y, grey);
  const int tx = x0 + bar_w + 4;
  return {{{TextLine("reward")}, x0, y0 - 3 * style.font_px, style},
          {{TextLine(top)}, tx, y0 - style.font_px / 2, style},
          {{TextLine("0")}, tx, y0 + bar_h - style.font_px, style},
          {{TextLine("no utility")}, tx, y0 + bar_h + bar_w - 2, style}};
}

}  // namespace

nbv::NbvProblem stepProblem(const StepRecord& step, const OccupancyGrid& map) {
  nbv::NbvProblem problem;
  // Every type of the cloud is a target, as in NBV_CALCULATION: the object set the NBV chose
  // (step.searched_types) is the estimate's outcome, and an early iteration's best view may
  // hold other types.
  problem.poses = *step.predictions;
  problem.current = step.before;
  problem.map = map;
  problem.params = *step.nbv_parameters;
  problem.occluders = step.occluders;  // the found objects the loop let hide predictions
  return problem;
}

std::vector<RatedOrientation> rateOrientations(const nbv::NbvProblem& problem,
                                               const Eigen::Vector2d& xy, double u_max) {
  std::vector<RatedOrientation> out;
  const auto& p = problem.params;
  for (const nbv::OrientationSample& o : nbv::reachableOrientations(p.sphere_samples, p.ptu)) {
    const Pose3 X_WP = reachablePivotPose(p.mount, xy.x(), xy.y(), o.azimuth, o.tilt);
    const nbv::RatedView v = nbv::rateView(problem, X_WP, u_max);
    out.push_back({o.axis, v.reward, v.utility});
  }
  return out;
}

LabelledImage renderOrientationSphere(Renderer& r, SceneMeshes& m, const StepScene& scene,
                                      const StepRecord& step,
                                      const std::vector<RatedOrientation>& rated,
                                      const OverviewView& base, int width, int height,
                                      int label_font_px) {
  if (!step.nbv || step.nbv->steps.empty() || !step.nbv->steps.front().found) {
    throw std::invalid_argument("renderOrientationSphere: the step has no NBV iteration");
  }
  const nbv::IterationStep& first = step.nbv->steps.front();
  const Pose3& X_WP = first.best.X_WP;
  const Eigen::Vector3d centre = X_WP.translation();
  const Scenario& s = scene.scenario;

  // Look at the pivot from the overview camera's side and a little above it.
  Eigen::Vector3d dir = (base.eye_W - base.target_W).normalized();
  const double aspect = static_cast<double>(width) / height;
  r.beginFrame(RenderCamera::lookAt(centre + kViewDistance * dir, centre - 0.25 * dir, base.fovy,
                                    aspect, 0.05, 4 * s.world.room_size.norm()),
               style::kBackground, width, height);
  drawWorld(r, m, s, scene.constellation);
  drawRobot(r, m, s, first.best.configuration, std::nullopt);

  std::vector<MeshInstance> predictions;
  for (const nbv::PredictedPose& pose : step.predictions->poses()) {
    const ObjectType* type = s.findType(step.predictions->types()[pose.type].name);
    predictions.push_back({pose.X_WB, type != nullptr ? type->color : style::kPath,
                           Eigen::Vector3d::Constant(kPredictionSize)});
  }
  if (!predictions.empty()) r.drawMeshInstances(m.unitBox(), predictions);

  double best = 0;
  for (const RatedOrientation& o : rated) best = std::max(best, o.reward);
  std::vector<MeshInstance> samples;
  for (const RatedOrientation& o : rated) {
    const bool useful = o.utility > 0 && best > 0;
    Pose3 X = Pose3::Identity();
    X.translation() = centre + kSphereRadius * o.axis;
    samples.push_back({X, useful ? rewardColor(o.reward / best) : kNoUtility,
                       Eigen::Vector3d::Constant(useful ? kSampleSize : kUselessSize)});
  }
  if (!samples.empty()) r.drawMeshInstances(m.unitBox(), samples);

  Vertices sphere =
      greatCircle(centre, Eigen::Vector3d::UnitX(), Eigen::Vector3d::UnitY(), kSphereRadius);
  const Eigen::Vector3d meridian_axes[] = {Eigen::Vector3d::UnitX(), Eigen::Vector3d::UnitY()};
  for (const Eigen::Vector3d& u : meridian_axes) {
    const Vertices meridian = greatCircle(centre, u, Eigen::Vector3d::UnitZ(), kSphereRadius);
    sphere.insert(sphere.end(), meridian.begin(), meridian.end());
  }
  r.drawLines(sphere, {0.55f, 0.55f, 0.6f, 1.0f}, 1.0f);
  const Eigen::Vector3d axis = viewDirection(X_WP);
  r.drawLines({centre, centre + 1.5 * kSphereRadius * axis}, style::kNextBestView, 4.0f);
  LabelledImage out{r.endFrame(), {}};
  out.labels = drawRewardColourBar(out.image, best, label_font_px);
  return out;
}

}  // namespace asr::sim
