#include "sim/render/step_overview.h"

#include <algorithm>
#include <cmath>
#include <map>

#include "core/geometry/stereo_frustum.h"
#include "sim/render/shape_vertices.h"
#include "sim/render/snapshot_style.h"

namespace asr::sim {
namespace {

constexpr double kPredictionScale = 0.5;    // predicted poses drawn at half size
constexpr double kLineOfSightLength = 0.1;  // m
constexpr double kDetectionMargin = 0.03;   // m, detection boxes around the object
constexpr double kReferenceMarker = 0.05;   // m, cube at a scene's reference
constexpr double kReferenceLift = 0.3;      // m, the marker above the reference
constexpr double kObjectLift = 0.15;        // m, relation lines end above each object

Rgba greyed(const Rgba& c) {
  const float grey = 0.55f;
  const float k = style::kOutsideSaturation;
  return {grey + k * (c.r - grey), grey + k * (c.g - grey), grey + k * (c.b - grey), 1.0f};
}

void drawPredictions(Renderer& r, SceneMeshes& m, const StepRecord& step) {
  const auto& types = step.predictions->types();
  std::map<MeshId, std::vector<MeshInstance>> batches;
  Vertices lines;
  for (std::size_t k = 0; k < step.predictions->size(); ++k) {
    const nbv::PredictedPose& pose = step.predictions->poses()[k];
    const ObjectType& type = step.catalogue->type(TypeId{types[pose.type].id});
    const Eigen::Vector3d p = pose.X_WB.translation();
    for (std::size_t i = 0; i < pose.lines_W.size(); ++i) {
      if (pose.active[i]) lines.insert(lines.end(), {p, p + kLineOfSightLength * pose.lines_W[i]});
    }
    const SceneMeshes::Drawable d = m.objectType(type);
    // The model is drawn with its origin at the box centre, shrunk about it:
    // X_WB * S * X_OM = X_WB * (R_OM, s t_OM) * S.
    Pose3 X_OM = d.X_OM;
    X_OM.translation() *= kPredictionScale;
    const bool inside = step.seen_from_nbv.at(k) != 0;
    batches[d.mesh].push_back(
        {pose.X_WB * X_OM, inside ? type.color : greyed(type.color), kPredictionScale * d.scale});
  }
  for (const auto& [mesh, instances] : batches) r.drawMeshInstances(mesh, instances);
  r.drawLines(lines, style::kLineOfSight, 1.0f);
}

// A configuration's base on the floor: a circle of the robot's radius and an arrow along its
// heading.
Vertices footprintOf(const RobotConfiguration& c, double radius) {
  Vertices out;
  appendCircle(out, {c.x, c.y}, radius, 0.01);
  appendArrow(out, {c.x, c.y}, {std::cos(c.heading), std::sin(c.heading)}, radius, 0.01);
  return out;
}

}  // namespace

// Relation lines run above the objects, from a marker over the scene reference, so the objects
// and their predictions do not hide them.
void drawSceneRelations(Renderer& r, SceneMeshes& m, const std::vector<SceneSnapshot>& scenes) {
  for (const SceneSnapshot& scene : scenes) {
    const Rgba color = style::relationColor(static_cast<int>(scene.matched.size()), scene.missing);
    const Eigen::Vector3d ref = scene.X_WF.translation() + Eigen::Vector3d(0, 0, kReferenceLift);
    Vertices lines;
    for (const Detection& d : scene.matched) {
      const Eigen::Vector3d above = d.X_WO.translation() + Eigen::Vector3d(0, 0, kObjectLift);
      lines.insert(lines.end(), {ref, above, above, d.X_WO.translation()});
    }
    r.drawLines(lines, color, 3.0f);
    Pose3 X_WM = scene.X_WF;  // the marker: the reference's orientation, lifted
    X_WM.translation() = ref;
    r.drawMesh(m.unitBox(), X_WM, color, Eigen::Vector3d::Constant(kReferenceMarker));
  }
}

Vertices detectionBoxes(SceneMeshes& m, const IdentityCatalogue& catalogue,
                        const std::vector<Detection>& dets, double margin) {
  Vertices edges;
  for (const Detection& det : dets) {
    const ObjectType& type = catalogue.type(catalogue.typeOf(det.object));
    const Eigen::AlignedBox3d b = m.objectType(type).bounds_O;
    const Vertices e = boxEdges({det.X_WO * Eigen::Translation3d(b.center()),
                                 b.sizes() + Eigen::Vector3d::Constant(margin)});
    edges.insert(edges.end(), e.begin(), e.end());
  }
  return edges;
}

std::optional<StereoFrustum> nbvStereoFrustum(const StepRecord& step) {
  if (!step.nbv || !step.nbv->found) return std::nullopt;
  return StereoFrustum(step.nbv->best.X_WP, step.nbv_parameters->mount.stereo_baseline,
                       step.nbv_parameters->frustum);
}

void drawViewPair(Renderer& r, const Pose3& X_WL, const Pose3& X_WR, const FrustumParams& frustum,
                  const Rgba& color) {
  for (const Pose3* X : {&X_WL, &X_WR}) {
    const Frustum f(*X, frustum);
    r.drawTriangles(frustumFaces(f), style::withAlpha(color, style::kFrustumFaceAlpha));
    r.drawLines(frustumEdges(f), color, 2.0f);
  }
}

OverviewView stepOverviewView(const StepScene& scene, const StepRecord& step,
                              const OverviewView& base, int width, int height) {
  Eigen::AlignedBox3d content;
  const double robot_height = scene.scenario.robot.mount.ptu_position_R.z();
  const auto addRobot = [&](const RobotConfiguration& c) {
    content.extend(Eigen::Vector3d(c.x, c.y, 0));
    content.extend(Eigen::Vector3d(c.x, c.y, robot_height));
  };
  const auto addFrustum = [&](const Pose3& X_WC) {
    for (const Eigen::Vector3d& corner : Frustum(X_WC, step.nbv_parameters->frustum).corners())
      content.extend(corner);
  };
  addRobot(step.before);
  addRobot(step.reached);
  addFrustum(step.cameras_before.X_WL);
  addFrustum(step.cameras_before.X_WRc);
  if (const auto nbv = nbvStereoFrustum(step)) {
    addRobot(step.nbv->best.configuration);
    addFrustum(nbv->left().pose());
    addFrustum(nbv->right().pose());
  }
  for (const auto& p : step.predictions->poses()) content.extend(p.X_WB.translation());
  for (const Detection& d : step.detected) content.extend(d.X_WO.translation());

  std::vector<Eigen::Vector3d> corners;
  for (int i = 0; i < 8; ++i)
    corners.push_back(content.corner(static_cast<Eigen::AlignedBox3d::CornerType>(i)));
  return fittedView(corners, base, width, height);
}

void drawGhostObjects(Renderer& r, SceneMeshes& m, const Scenario& s, const Constellation& c,
                      const Rgba& color) {
  for (const PlacedObject& placed : c.objects) {
    const ObjectType* type = s.findType(placed.type);
    if (type == nullptr) continue;
    const SceneMeshes::Drawable d = m.objectType(*type);
    // Slightly larger than the object, so a ghost at the true pose still shows around it.
    r.drawMesh(d.mesh, placed.X_WO * d.X_OM, color, 1.04 * d.scale);
    // Its bounding box's edges, opaque: a small shift or turn reads off them where the
    // translucent body is lost against the object itself.
    const Eigen::AlignedBox3d b = d.bounds_O;
    r.drawLines(boxEdges({placed.X_WO * Eigen::Translation3d(b.center()), b.sizes()}),
                {color.r, color.g, color.b, 1.0f}, 1.5f);
  }
}

Image renderStepOverview(Renderer& r, SceneMeshes& m, const StepScene& scene,
                         const StepRecord& step, const OverviewView& view, int frame_width,
                         int frame_height, const Constellation* reference) {
  const Scenario& s = scene.scenario;
  r.beginFrame(overviewCamera(s, view, frame_width, frame_height), style::kBackground, frame_width,
               frame_height);
  drawWorld(r, m, s, scene.constellation);
  if (reference != nullptr) drawGhostObjects(r, m, s, *reference, style::kGhost);
  // The robot where it stands after the step's move, where its cameras saw this step's
  // detections; where it stood when the NBV was estimated is the red footprint below.
  drawRobot(r, m, s, step.reached, std::nullopt);
  const std::optional<StereoFrustum> nbv = nbvStereoFrustum(step);
  drawPredictions(r, m, step);
  r.drawLines(detectionBoxes(m, *step.catalogue, step.detected, kDetectionMargin), style::kDetected,
              2.5f);
  drawSceneRelations(r, m, step.scenes);
  const FrustumParams& frustum = step.nbv_parameters->frustum;
  drawViewPair(r, step.cameras_before.X_WL, step.cameras_before.X_WRc, frustum,
               style::kCurrentView);
  r.drawLines(footprintOf(step.before, s.robot.radius), style::kCurrentView, 2.0f);
  if (nbv) {
    drawViewPair(r, nbv->left().pose(), nbv->right().pose(), frustum, style::kNextBestView);
    r.drawLines(footprintOf(step.nbv->best.configuration, s.robot.radius), style::kNextBestView,
                2.0f);
  }
  return r.endFrame();
}

}  // namespace asr::sim
