#include "sim/figures/paper_figures.h"

#include <algorithm>
#include <filesystem>
#include <map>
#include <memory>
#include <set>
#include <stdexcept>

#include "core/geometry/angles.h"
#include "core/geometry/camera_convention.h"
#include "core/geometry/frustum.h"
#include "core/nbv/nbv_parameters.h"
#include "core/robot/kinematics.h"
#include "sim/figures/figure_layout.h"
#include "sim/figures/orientation_sphere.h"
#include "sim/figures/recorded_run.h"
#include "sim/figures/views_overview.h"
#include "sim/io/atomic_file.h"
#include "sim/io/scenario/scenario_scene_models.h"
#include "sim/render/image_io.h"
#include "sim/render/printf_format.h"
#include "sim/render/shape_vertices.h"
#include "sim/render/snapshot_captions.h"
#include "sim/render/snapshot_style.h"
#include "sim/render/step_overview.h"
#include "sim/render/top_view.h"
#include "sim/scenario_checks.h"

namespace asr::sim {
namespace {

std::string joined(const std::vector<std::string>& items) {
  std::string out;
  for (const std::string& s : items) out += (out.empty() ? "" : ", ") + s;
  return out.empty() ? "-" : out;
}

// One scenario with its learnt models and one renderer (meshes uploaded once) for its panels.
struct ScenarioFigures {
  ScenarioFigures(const std::string& path, int width, int height)
      : scenario(loadCheckedScenario(path, library)),
        models(learnScenarioSceneModels(scenario)),
        renderer(width, height),
        meshes(renderer, library) {}

  StepScene scene(const Constellation& c) const { return StepScene{scenario, c}; }

  MeshLibrary library;
  Scenario scenario;
  ism::SceneModelSet models;
  Renderer renderer;
  SceneMeshes meshes;
};

struct Context {
  int width;  // of every 3-D render, px
  int height;
  FigurePage text_page{kTextWidthPt};      // a figure across both columns
  FigurePage column_page{kColumnWidthPt};  // a figure in one column
  std::unique_ptr<ScenarioFigures> c1, c2;
  std::map<std::pair<int, std::string>, RecordedRun> runs;  // (constellation, strategy)
  std::function<void(const std::string&)> progress;
  std::uint64_t seed;

  ScenarioFigures& of(int constellation) { return constellation <= 2 ? *c1 : *c2; }

  const RecordedRun& run(int constellation, const std::string& strategy) {
    const auto key = std::make_pair(constellation, strategy);
    auto it = runs.find(key);
    if (it != runs.end()) return it->second;
    ScenarioFigures& f = of(constellation);
    RecordedRun r = recordRun(f.scenario, constellation, f.models, strategy, seed, f.library);
    if (progress) {
      progress(textf("%s constellation %d %s: %s, %zu views, %zu NBV steps, %zu objects found",
                     f.scenario.name.c_str(), constellation, strategy.c_str(),
                     outcomeName(r.report.outcome), r.report.views.size(), r.steps.size(),
                     r.report.found.size()));
    }
    return runs.emplace(key, std::move(r)).first->second;
  }

  const RecordedRun& asrRunWithSteps(int constellation) {
    const RecordedRun& r = run(constellation, "asr");
    if (r.steps.empty()) {
      throw std::runtime_error(textf("%s constellation %d: ASR made no NBV step to draw",
                                     of(constellation).scenario.name.c_str(), constellation));
    }
    return r;
  }
};

// The cap height of labels over a render that is `panel_width_pt` wide on `page`.
int labelFont(const Context& ctx, const FigurePage& page, int count, int columns,
              const std::vector<TextLine>& legend = {}) {
  const FigureGrid grid =
      figureGrid(page, count, columns, static_cast<double>(ctx.width) / ctx.height, legend);
  return labelFontPx(page, ctx.width, grid.panel_width_pt);
}

LabelledImage stepOverview(Context& ctx, int constellation, const StepRecord& step,
                           const Constellation* reference = nullptr,
                           const std::optional<OverviewView>& framing = std::nullopt) {
  ScenarioFigures& f = ctx.of(constellation);
  const StepScene scene = f.scene(*f.scenario.findConstellation(constellation));
  const OverviewView view = framing.value_or(
      stepOverviewView(scene, step, defaultOverviewView(f.scenario), ctx.width, ctx.height));
  return {
      renderStepOverview(f.renderer, f.meshes, scene, step, view, ctx.width, ctx.height, reference),
      {}};
}

// The scene recognition result after the last step: the robot where it ended, the objects found
// boxed and the relation lines, no predictions and no NBV (paper Figs. 6.4 and 7.5).
StepRecord resultRecord(const RecordedRun& run) {
  StepRecord r = run.steps.back();
  r.before = r.reached;
  r.cameras_before = r.cameras_reached;
  r.nbv.reset();
  r.predictions = std::make_shared<const nbv::PredictedPoses>();
  r.seen_from_nbv.clear();
  r.detected = r.found;
  return r;
}

std::string stepTitle(const StepRecord& step) {
  return textf("step %d, searching %s", step.step,
               joined(typeNames(*step.catalogue, step.searched_types)).c_str());
}

std::string scenesSummary(const RecordedRun& run) {
  std::string out;
  for (const SceneResult& s : run.report.scenes) {
    out += textf("%s%s %s (confidence %.2f)", out.empty() ? "" : ", ", s.name.c_str(),
                 s.complete ? "complete" : "incomplete", s.confidence);
  }
  return out;
}

std::string runSummary(const RecordedRun& run) {
  return textf(
      "%s constellation %d, %s: %s after %zu views, %zu objects found, %.0f s "
      "simulated; %s",
      run.scenario->name.c_str(), run.constellation->number,
      run.strategy == "asr" ? "ASR" : "uninformed search", outcomeName(run.report.outcome),
      run.report.views.size(), run.report.found.size(), run.report.sim_time_s,
      scenesSummary(run).c_str());
}

std::vector<TextLine> withHeading(std::vector<TextLine> legend) {
  legend.insert(legend.begin(), TextLine("Legend"));
  return legend;
}

// ---- Fig. 4: the first NBV estimation in C2 (constellation 3) ----
Figure fig4(Context& ctx) {
  const RecordedRun& run = ctx.asrRunWithSteps(3);
  ScenarioFigures& f = ctx.of(3);
  const StepScene scene = f.scene(*run.constellation);
  const StepRecord& step = run.steps.front();
  if (!step.nbv || step.nbv->steps.empty() || !step.nbv->steps.front().found) {
    throw std::runtime_error("C2 constellation 3: the first NBV estimation found no view");
  }
  const OccupancyGrid& map = run.world->floor;
  const nbv::NbvParameters& params = *step.nbv_parameters;  // the run's
  const TopView top(f.renderer, map, params.robot_radius);
  const OverviewView base = defaultOverviewView(f.scenario);

  const nbv::IterationStep& first = step.nbv->steps.front();
  const std::vector<RatedOrientation> rated = rateOrientations(
      stepProblem(step, map), first.best.X_WP.translation().head<2>(), first.u_max);
  int useful = 0;
  for (const RatedOrientation& o : rated) useful += o.utility > 0 ? 1 : 0;

  // Panel 3 looks closely at the NBV: its view pair, the robot there and the predictions inside.
  std::vector<Eigen::Vector3d> detail;
  const auto addFrustum = [&](const Pose3& X_WC) {
    for (const Eigen::Vector3d& c : Frustum(X_WC, params.frustum).corners()) detail.push_back(c);
  };
  const RobotConfiguration& at = step.nbv->best.configuration;
  const double radius = f.scenario.robot.radius;  // the whole robot in view, base to cameras
  for (const double dx : {-radius, radius})
    for (const double dy : {-radius, radius}) detail.emplace_back(at.x + dx, at.y + dy, 0.0);
  detail.push_back(cameraPoses(f.scenario.robot.mount, at).X_WP.translation());
  const std::optional<StereoFrustum> nbv = nbvStereoFrustum(step);
  addFrustum(nbv->left().pose());
  addFrustum(nbv->right().pose());
  int inside = 0;
  for (std::size_t k = 0; k < step.predictions->size(); ++k) {
    if (step.seen_from_nbv[k] == 0) continue;
    detail.push_back(step.predictions->poses()[k].X_WB.translation());
    ++inside;
  }
  // Seen from the robot's left, at the overview's elevation: the view pair reaches across the
  // picture instead of standing behind the robot's mast.
  const Eigen::Vector3d to_eye = (base.eye_W - base.target_W).normalized();
  const Eigen::Vector3d view = viewDirection(nbv->left().pose());
  const Eigen::Vector2d side = Eigen::Vector2d(-view.y(), view.x()).normalized();
  OverviewView beside = base;
  beside.eye_W = base.target_W +
                 std::hypot(to_eye.x(), to_eye.y()) * Eigen::Vector3d(side.x(), side.y(), 0.0) +
                 to_eye.z() * Eigen::Vector3d::UnitZ();

  const int label_px = labelFont(ctx, ctx.text_page, 3, 3);
  Figure fig{"fig4",
             composeFigure({{top.render(f.renderer, f.meshes, scene, step, ctx.width, ctx.height,
                                        std::nullopt, Antialiasing::Msaa, label_px),
                             textf("position samples, %zu iterations", step.nbv->steps.size())},
                            {renderOrientationSphere(f.renderer, f.meshes, scene, step, rated, base,
                                                     ctx.width, ctx.height, label_px),
                             "orientations, iteration 0"},
                            {{renderStepOverview(f.renderer, f.meshes, scene, step,
                                                 fittedView(detail, beside, ctx.width, ctx.height),
                                                 ctx.width, ctx.height),
                              {}},
                             "the NBV in detail"}},
                           3, ctx.text_page),
             {}};
  const nbv::RatedView& v = step.nbv->best;
  fig.caption =
      "Fig. 4 analogue: the first NBV estimation in scenario C2 (constellation 3, seed " +
      std::to_string(ctx.seed) + ").\n" +
      textf(
          "1: top view of the floor map with the robot position samples of all %zu "
          "iterations of Algorithm 1, one colour per iteration (large outlined dots: each "
          "iteration's best position and view direction); robot before in red, at the NBV in "
          "blue; predicted poses as dots.\n",
          step.nbv->steps.size()) +
      textf(
          "2: the camera orientation set at the best robot position of the first iteration: "
          "%zu reachable orientations of the %d-point golden-angle spiral on a sphere around "
          "the camera pivot, coloured by the reward of that view (pale yellow low, dark red "
          "the best; grey: no utility, %zu of them: a %.0f x %.0f deg frustum holds the "
          "predictions from few directions), the chosen orientation as a blue arrow; "
          "predicted poses as small cubes in their object's colour.\n",
          rated.size(), params.sphere_samples, rated.size() - useful, radToDeg(params.frustum.fovx),
          radToDeg(params.frustum.fovy)) +
      textf(
          "3: the NBV in detail, seen from the robot's left: current view pair in red, the NBV's "
          "in blue (translucent "
          "frustums), predicted poses as half-size models, in their colour inside the NBV "
          "(%d of %zu) and grey outside, active lines of sight in yellow. Searched: %s; "
          "utility %.3f, reward %.3f.\n",
          inside, step.predictions->size(),
          joined(typeNames(*step.catalogue, step.searched_types)).c_str(), v.utility, v.reward) +
      "Run: " + runSummary(run) + ".\n";
  return fig;
}

// ---- Fig. 5: the iteration steps of that estimation ----
// The floor around one iteration's positions and best view, with a margin, at least 1.2 m.
Eigen::AlignedBox2d zoomRegion(const nbv::IterationStep& it) {
  Eigen::AlignedBox2d box;
  for (const Eigen::Vector2d& p : it.positions) box.extend(p);
  if (it.found) box.extend(it.best.X_WP.translation().head<2>());
  const Eigen::Vector2d half = (0.6 * box.sizes()).cwiseMax(Eigen::Vector2d::Constant(0.6));
  return Eigen::AlignedBox2d(box.center() - half, box.center() + half);
}

// The first step whose NBV estimation ran the most iterations of Algorithm 1.
const StepRecord& mostIterations(const RecordedRun& run) {
  const StepRecord* best = &run.steps.front();
  for (const StepRecord& s : run.steps) {
    const std::size_t n = s.nbv ? s.nbv->steps.size() : 0;
    if (n > (best->nbv ? best->nbv->steps.size() : 0)) best = &s;
  }
  return *best;
}

Figure fig5(Context& ctx) {
  const RecordedRun& run = ctx.asrRunWithSteps(3);
  ScenarioFigures& f = ctx.of(3);
  const StepScene scene = f.scene(*run.constellation);
  const StepRecord& step = mostIterations(run);
  if (!step.nbv || step.nbv->steps.empty()) {
    throw std::runtime_error("C2 constellation 3: no NBV estimation ran an iteration");
  }
  const OccupancyGrid& map = run.world->floor;
  const TopView top(f.renderer, map, step.nbv_parameters->robot_radius);

  std::vector<FigurePanel> panels;
  std::string lines;
  const auto& iterations = step.nbv->steps;
  const std::vector<TextLine> legend = withHeading(topViewLegend(step));
  const int count = static_cast<int>(iterations.size());
  const int label_px = labelFont(ctx, ctx.text_page, count, 3, legend);
  for (std::size_t k = 0; k < iterations.size(); ++k) {
    const nbv::IterationStep& it = iterations[k];
    // The record with iterations 0..k only, the earlier ones without their positions (their
    // best views stay), zoomed to iteration k's positions.
    auto first_iterations = std::make_shared<nbv::NbvResult>(*step.nbv);
    first_iterations->steps.resize(k + 1);
    for (std::size_t j = 0; j < k; ++j) first_iterations->steps[j].positions.clear();
    StepRecord upto = step;
    upto.nbv = std::move(first_iterations);
    std::optional<Eigen::AlignedBox2d> region;  // iteration 0 covers the whole map
    if (k > 0) region = zoomRegion(it);
    panels.push_back(
        {top.render(f.renderer, f.meshes, scene, upto, ctx.width, ctx.height, region,
                    Antialiasing::Msaa, label_px),
         textf("iteration %zu, r = %.3f m, %zu positions", k, it.hex_radius, it.positions.size())});
    lines += textf(
        "%zu: iteration %zu, hexagon radius %.3f m, %zu positions, %zu views rated, "
        "best at (%.2f, %.2f) m, view azimuth %.0f deg, reward %.3f.\n",
        k + 1, k, it.hex_radius, it.positions.size(), it.candidates_rated, it.best.configuration.x,
        it.best.configuration.y,
        radToDeg(std::atan2(viewDirection(it.best.X_WP).y(), viewDirection(it.best.X_WP).x())),
        it.best.reward);
  }
  Figure fig{"fig5", composeFigure(panels, 3, ctx.text_page, legend), {}};
  fig.caption =
      textf(
          "Fig. 5 analogue: the iteration steps of Algorithm 1 for NBV step %d in C2 "
          "(constellation 3; the first step whose estimation ran the most iterations, %zu), "
          "each a top view of that iteration's hexagon grid (its positions as dots), zoomed "
          "from iteration 1 on; large outlined dots with arrows are the best position and "
          "view direction of this and every earlier iteration, each in its colour;",
          step.step, iterations.size()) +
      " robot before as red circle, where it arrived as blue; free "
      "space light, obstacles dark, cells too close to an obstacle for the base beige. The grid "
      "halves its spacing and its extent every step, centred on the best view so far.\n" +
      lines + "Run: " + runSummary(run) + ".\n";
  return fig;
}

// The steps `picks` (indices into run.steps) and the final result, with the overview's legend.
Figure stepsFigure(Context& ctx, const std::string& name, int constellation,
                   const std::vector<std::size_t>& picks, const std::string& intro) {
  const RecordedRun& run = ctx.asrRunWithSteps(constellation);
  std::vector<FigurePanel> panels;
  std::string lines;
  for (std::size_t i : picks) {
    const StepRecord& step = run.steps[i];
    panels.push_back({stepOverview(ctx, constellation, step), stepTitle(step)});
    lines += textf(
        "%zu: step %d of %zu (%s, %.0f s simulated): current view pair red, NBV blue; "
        "searched %s; detected there: %zu object(s).\n",
        panels.size(), step.step, run.steps.size(), step.state.c_str(), step.sim_time_s,
        joined(typeNames(*step.catalogue, step.searched_types)).c_str(), step.detected.size());
  }
  panels.push_back({stepOverview(ctx, constellation, resultRecord(run)), "result"});
  lines += textf(
      "%zu: the scene recognition result after the search: objects found in cyan "
      "boxes, each scene's best instance as relation lines (green: every object "
      "matched, redder the more are missing).\n",
      panels.size());
  // Three a row for four or five panels, two for three: the legend takes an empty cell of the
  // last row rather than a column of its own (two panels have none; it goes beside them).
  const int columns = panels.size() > 3 ? 3 : 2;
  Figure fig{
      name, composeFigure(panels, columns, ctx.text_page, withHeading(overviewLegend())), {}};
  fig.caption = intro + lines + "Run: " + runSummary(run) + ".\n";
  return fig;
}

// ---- Fig. 6: ASR in C1 (constellation 1): the 1st, 2nd and last step and the result ----
Figure fig6(Context& ctx) {
  const std::size_t n = ctx.asrRunWithSteps(1).steps.size();
  std::set<std::size_t> picks{0, std::min<std::size_t>(1, n - 1), n - 1};
  return stepsFigure(ctx, "fig6", 1, {picks.begin(), picks.end()},
                     "Fig. 6 analogue: the first, second and last NBV step of ASR for S1 in C1 "
                     "(constellation 1), each with its current view and NBV, and the final "
                     "recognition result.\n");
}

// ---- Fig. 7: ASR in C2 (constellation 3): up to four steps and the result ----
Figure fig7(Context& ctx) {
  const std::size_t n = ctx.asrRunWithSteps(3).steps.size();
  std::vector<std::size_t> picks;
  for (std::size_t i = 0; i < std::min<std::size_t>(4, n); ++i) picks.push_back(i);
  return stepsFigure(ctx, "fig7", 3, picks,
                     "Fig. 7 analogue: the first NBV steps of ASR for S2 and S3 in C2 "
                     "(constellation 3) and the final recognition result.\n");
}

ViewsPicture viewsOf(const RecordedRun& run, const Rgba& color) {
  ViewsPicture p;
  p.frustums = run.strategy == "asr";  // US's hundreds of frustums would hide the room
  p.start = configurationOf(run.constellation->robot_start);
  for (const ViewRecord& v : run.report.views) p.views.push_back(v.reached);
  p.view_color = color;
  if (!run.steps.empty()) p.scenes = run.steps.back().scenes;
  return p;
}

constexpr Rgba kAsrViews{0.85f, 0.6f, 0.0f, 1.0f};  // the paper's yellow arrows, darker
constexpr Rgba kUsViews{0.45f, 0.2f, 0.7f, 1.0f};

LabelledImage viewsPanel(Context& ctx, const RecordedRun& run, const Rgba& color) {
  ScenarioFigures& f = ctx.of(run.constellation->number);
  return {
      renderViewsOverview(f.renderer, f.meshes, f.scene(*run.constellation), viewsOf(run, color),
                          defaultOverviewView(f.scenario), ctx.width, ctx.height),
      {}};
}

int basePositions(const RecordedRun& run) {
  std::set<std::pair<long, long>> cells;  // 10 cm cells
  for (const ViewRecord& v : run.report.views) {
    cells.insert({std::lround(v.reached.x * 10), std::lround(v.reached.y * 10)});
  }
  return static_cast<int>(cells.size());
}

// ---- Fig. 8: both C1 constellations with every view ASR reached ----
Figure fig8(Context& ctx) {
  const RecordedRun& a = ctx.asrRunWithSteps(1);
  const RecordedRun& b = ctx.asrRunWithSteps(2);
  Figure fig{"fig8",
             composeFigure({{viewsPanel(ctx, a, kAsrViews),
                             textf("C1 constellation 1: %zu views", a.report.views.size())},
                            {viewsPanel(ctx, b, kAsrViews),
                             textf("C1 constellation 2: %zu views", b.report.views.size())}},
                           1, ctx.column_page),
             {}};
  fig.caption =
      "Fig. 8 analogue: recognition results of ASR for S1 in both C1 constellations with all "
      "views reached: the robot's start as a red circle with arrow, every reached view as an "
      "amber arrow from the camera along its view direction with the left camera's frustum, on a "
      "thin pillar over its base position (a dot on the floor), the "
      "scene's best instance as relation lines (green when complete).\n"
      "1 (top): constellation 1, S1 as demonstrated on table_1. " +
      runSummary(a) + ".\n" +
      "2 (bottom): constellation 2, the same objects moved to table_2 with their relative poses "
      "kept; the same scene models. " +
      runSummary(b) + ".\n";
  return fig;
}

// ---- Fig. 9: shifted and rotated constellations; the uninformed search's views ----
// The objects of `c` that stand elsewhere in `reference` (same type and id) and within 1 m of the
// first of them, with where they stood there: one group of moved objects and their ghosts, close
// enough to show both. Every object of `c` when none moved.
std::vector<Eigen::Vector3d> movedGroup(const Constellation& c, const Constellation& reference) {
  std::vector<Eigen::Vector3d> out, all;
  for (const PlacedObject& o : c.objects) {
    all.push_back(o.X_WO.translation());
    for (const PlacedObject& r : reference.objects) {
      if (r.type != o.type || r.id != o.id) continue;
      const double moved_m = (r.X_WO.translation() - o.X_WO.translation()).norm();
      const double turned_rad =
          Eigen::AngleAxisd(r.X_WO.rotation().transpose() * o.X_WO.rotation()).angle();
      const bool moved = moved_m > 0.005 || turned_rad > degToRad(0.5);
      if (moved && (out.empty() || (o.X_WO.translation() - out.front()).norm() < 1.0)) {
        out.push_back(o.X_WO.translation());
        out.push_back(r.X_WO.translation());
      }
    }
  }
  return out.empty() ? all : out;
}

// The recognition result of `run` close up on a group of the objects it moved against
// `original`, whose objects are drawn as ghosts; no detection boxes, which would hide them.
LabelledImage movedResult(Context& ctx, const RecordedRun& run, const Constellation& original) {
  const ScenarioFigures& f = ctx.of(run.constellation->number);
  const OverviewView close = fittedView(movedGroup(*run.constellation, original),
                                        defaultOverviewView(f.scenario), ctx.width, ctx.height);
  StepRecord result = resultRecord(run);
  result.detected.clear();
  return stepOverview(ctx, run.constellation->number, result, &original, close);
}

Figure fig9(Context& ctx) {
  const RecordedRun& shifted = ctx.asrRunWithSteps(4);
  const RecordedRun& rotated = ctx.asrRunWithSteps(5);
  const RecordedRun& us1 = ctx.run(1, "us");
  const RecordedRun& us3 = ctx.run(3, "us");
  const Constellation* original = ctx.c2->scenario.findConstellation(3);
  Figure fig{
      "fig9",
      composeFigure(
          {{movedResult(ctx, shifted, *original), "constellation 4 (shifted): result"},
           {movedResult(ctx, rotated, *original), "constellation 5 (rotated): result"},
           {viewsPanel(ctx, us1, kUsViews), textf("US in C1: %zu views", us1.report.views.size())},
           {viewsPanel(ctx, us3, kUsViews), textf("US in C2: %zu views", us3.report.views.size())}},
          2, ctx.text_page),
      {}};
  fig.caption =
      "Fig. 9 analogue: ASR on constellations derived from C2's constellation 3 (whose objects "
      "are drawn as translucent blue ghosts), and the views of the uninformed search (US).\n"
      "1: constellation 4 (objects shifted by 30 cm): the recognition result after the search, "
      "close up on the first group of moved objects (those within 1 m of the first) beside their "
      "ghosts, each scene's best instance as relation lines. " +
      runSummary(shifted) + ".\n" +
      "2: the same for constellation 5 (the two boxes rotated by 10 deg). " + runSummary(rotated) +
      ".\n" +
      textf(
          "3: every view of US in C1 (constellation 1) as a purple arrow from the camera; "
          "views from one base position form a cluster (%d positions). ",
          basePositions(us1)) +
      runSummary(us1) + ".\n" +
      textf("4: the same for C2 (constellation 3, %d positions). ", basePositions(us3)) +
      runSummary(us3) + ".\n";
  return fig;
}

}  // namespace

std::vector<Figure> makePaperFigures(const FigureOptions& options,
                                     const std::function<void(const std::string&)>& progress) {
  if (options.panel_width < 160) {
    throw std::invalid_argument("panel width " + std::to_string(options.panel_width) +
                                " px: at least 160 px");
  }
  Context ctx;
  ctx.width = options.panel_width;
  ctx.height = options.panel_width * 5 / 8;
  ctx.progress = progress;
  ctx.seed = options.seed;
  const std::filesystem::path dir(options.scenarios_dir);
  ctx.c1 = std::make_unique<ScenarioFigures>((dir / "C1.yaml").string(), ctx.width, ctx.height);
  ctx.c2 = std::make_unique<ScenarioFigures>((dir / "C2.yaml").string(), ctx.width, ctx.height);
  for (const auto& [f, numbers] : {std::pair{ctx.c1.get(), std::vector<int>{1, 2}},
                                   std::pair{ctx.c2.get(), std::vector<int>{3, 4, 5}}}) {
    for (int n : numbers) {
      if (f->scenario.findConstellation(n) == nullptr) {
        throw std::invalid_argument(f->scenario.name + " has no constellation " +
                                    std::to_string(n) + " (asr figures needs it)");
      }
    }
  }
  std::vector<Figure> figures;  // VectorCanvas moves, an initializer list would copy
  for (Figure (*make)(Context&) : {fig4, fig5, fig6, fig7, fig8, fig9})
    figures.push_back(make(ctx));
  return figures;
}

std::vector<std::string> writeFigures(const std::vector<Figure>& figures, const std::string& dir,
                                      const std::vector<FigureFormat>& formats, double dpi) {
  std::filesystem::create_directories(dir);
  std::vector<std::string> paths;
  for (const Figure& f : figures) {
    for (const std::string& path :
         writeFigure(f.canvas, (std::filesystem::path(dir) / f.name).string(), formats, dpi / 72.0))
      paths.push_back(path);
    paths.push_back((std::filesystem::path(dir) / (f.name + ".txt")).string());
    writeFileAtomically(paths.back(), f.caption);
  }
  return paths;
}

}  // namespace asr::sim
