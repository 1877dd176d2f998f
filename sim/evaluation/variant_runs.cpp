#include "sim/evaluation/variant_runs.h"

#include <cstdio>
#include <optional>
#include <random>
#include <stdexcept>

#include "core/evaluation/object_moves.h"
#include "core/evaluation/presence_draw.h"
#include "core/evaluation/run_scores.h"
#include "sim/evaluation/drop_placement.h"
#include "sim/evaluation/start_pose.h"
#include "sim/io/scenario/variant_scenario.h"
#include "sim/replay/replay_page.h"
#include "sim/robot/run_world.h"

namespace asr::sim {
namespace {

// Redraws of the whole object placement when Bullet finds an object inside furniture or a wall
// (the footprint tests of object_moves.h do not see furniture), or no free pose sees an object
// the drop family dropped.
constexpr int kPlacementTries = 20;
constexpr double kPenetrationTolerance = 0.01;  // m, as the scenario checks (scenario_checks.h)
constexpr int kViewTries = 2000;                // per dropped object, as for a start

evaluation::RunRecord recordFor(const BatchSpec& spec, const VariantSpec& v,
                                const std::string& strategy, int objects_total) {
  evaluation::RunRecord r;
  r.family = evaluation::toString(spec.family);
  r.magnitude = v.magnitude;
  r.variant = v.variant;
  r.seed = v.seed;
  r.strategy = strategy;
  r.objects_total = objects_total;
  return r;
}

// The first of the objects `indices` (constellation order) that no free pose sees, by name;
// nothing when a view of each is found (StartPoses::viewOf, as many tries as a start's).
std::optional<std::string> unseenObject(const StartPoses& poses, const std::vector<int>& indices,
                                        std::mt19937_64& rng) {
  for (const int i : indices)
    if (!poses.viewOf(i, rng, kViewTries)) return poses.objects()[i].owner;
  return std::nullopt;
}

VariantRuns unplaceable(const BatchContext& ctx, const BatchSpec& spec, const VariantSpec& v,
                        const std::string& why) {
  VariantRuns out{v, {}, false, {}, {}};
  for (const std::string& strategy : spec.strategies) {
    auto r = recordFor(spec, v, strategy, static_cast<int>(ctx.base.objects.size()));
    r.outcome = evaluation::kUnplaceable;
    r.scenes_total = static_cast<int>(ctx.models.scenes.size());
    r.note = why;
    out.records.push_back(std::move(r));
  }
  return out;
}

// Draws the presence family's scenes into `c` (a copy of ctx.base): its objects, present scenes
// and start, and `note`; returns why no draw was found, or "". The draw sees the scenario's
// constellations with the varied one as the batch holds it.
std::string drawPresentScenes(const BatchContext& ctx, Constellation& c, std::mt19937_64& rng,
                              std::string& note) {
  std::vector<Constellation> constellations = ctx.scenario.constellations;
  int base = -1;
  for (std::size_t i = 0; i < constellations.size(); ++i)
    if (constellations[i].number == ctx.base.number) base = static_cast<int>(i);
  if (base < 0)
    throw std::logic_error("runVariant: the varied constellation is not the scenario's");
  constellations[base] = ctx.base;
  const auto draw =
      evaluation::drawPresence(constellations, base, evaluation::sceneObjectsOf(ctx.models), rng);
  if (!draw.failure.empty()) return draw.failure;
  c.objects = draw.objects;
  c.present_scenes = draw.present;
  // The start of the constellation the first present scene came from, which faces its objects.
  c.robot_start = constellations[draw.start_constellation].robot_start;
  note = "present: ";
  for (std::size_t i = 0; i < draw.present.size(); ++i) note += (i ? ", " : "") + draw.present[i];
  note +=
      "; start of constellation " + std::to_string(constellations[draw.start_constellation].number);
  return "";
}

}  // namespace

std::string variantName(const Scenario& s, const BatchSpec& spec, const VariantSpec& v) {
  char text[64];
  std::snprintf(text, sizeof text, "-%s-m%g-v%04d", evaluation::toString(spec.family), v.magnitude,
                v.variant);
  return s.name + text;
}

PlacedVariant placeVariant(const BatchContext& ctx, const BatchSpec& spec, const VariantSpec& v) {
  const Scenario& s = ctx.scenario;
  PlacedVariant out;
  std::mt19937_64 rng(v.seed);
  const auto amplitude = evaluation::amplitudeAt(spec.family, v.magnitude);

  // Objects: drawn, read back as the scenario file will hold them, checked in Bullet.
  Constellation c = ctx.base;
  c.description = variantName(s, spec, v) + ": constellation " + std::to_string(ctx.base.number) +
                  " varied by `asr evaluate --family " + evaluation::toString(spec.family) + "`";
  Constellation placed;
  std::shared_ptr<const RunWorld> world;
  std::optional<StartPoses> poses;
  std::string note, why;
  for (int attempt = 0; attempt < kPlacementTries && !world; ++attempt) {
    std::vector<int> dropped;
    if (spec.family == evaluation::Family::Drop) {
      auto drop = dropObjects(s, ctx.base, ctx.statics, v.magnitude, rng);
      if (!drop.failure.empty()) return out.failure = drop.failure, out;
      c.objects = std::move(drop.objects);
      dropped = std::move(drop.dropped);
      note = drop.note;
    } else if (spec.family == evaluation::Family::Presence) {
      const std::string failure = drawPresentScenes(ctx, c, rng, note);
      if (!failure.empty()) return out.failure = failure, out;
    } else {
      const auto moved = evaluation::moveObjects(s, ctx.base, spec.family, amplitude, rng);
      if (!moved.failure.empty()) return out.failure = moved.failure, out;
      c.objects = moved.objects;
      note = moved.moved_group.empty() ? "" : "turned: " + moved.moved_group;
    }
    placed = readConstellationYaml(s, constellationYaml(c));
    auto candidate = buildRunWorld(ctx.statics, s, placed);
    if (!candidate->collision
             ->objectPenetrations(kPenetrationTolerance, !s.world.objects_may_overlap)
             .empty()) {
      why = "put an object inside furniture or a wall";
      continue;
    }
    poses.emplace(s, placed, *candidate, ctx.meshes);
    if (const auto hidden = unseenObject(*poses, dropped, rng)) {
      why = "left " + *hidden + " where no free pose sees it";
      poses.reset();
      continue;
    }
    world = std::move(candidate);
  }
  if (!world) {
    out.failure =
        "no placement in " + std::to_string(kPlacementTries) + " tries (the last " + why + ")";
    return out;
  }

  std::string failure;
  std::optional<DrawnStart> start;
  if (spec.family == evaluation::Family::Blind) {
    if (const auto blind = drawBlindStart(s, *poses, rng, failure)) start = DrawnStart{*blind, ""};
  } else if (spec.family == evaluation::Family::Presence) {
    start = DrawnStart{c.robot_start, ""};  // drawPresentScenes' start, faced object not known
  } else {
    start = drawStart(*poses, rng, failure);
  }
  if (!start) return out.failure = failure, out;
  c.robot_start = start->start;
  out.constellation_yaml = constellationYaml(c);
  // The same object lines as `placed`, so the same world; the start as the file holds it.
  out.constellation = readConstellationYaml(s, out.constellation_yaml);
  out.world = std::move(world);
  out.start_object = start->object;
  out.note = note;
  return out;
}

VariantRuns runVariant(const BatchContext& ctx, const BatchSpec& spec, const VariantSpec& v) {
  const Scenario& s = ctx.scenario;
  const PlacedVariant placed = placeVariant(ctx, spec, v);
  if (!placed.world) return unplaceable(ctx, spec, v, placed.failure);
  VariantRuns out{v, {}, true, placed.constellation_yaml, {}};
  const Constellation& variant = placed.constellation;
  for (const std::string& strategy : spec.strategies) {
    // Kept only while a replay may be wanted; whether it is is known after the run.
    std::vector<StepRecord> steps;
    AsrCallbacks callbacks;
    if (ctx.replays.any())
      callbacks.on_step = [&](const StepRecord& step) { steps.push_back(step); };
    const RunReport report =
        runSearch(s, variant, ctx.models, strategy, v.seed, placed.world, ctx.meshes, callbacks);
    auto r = recordFor(spec, v, strategy, static_cast<int>(variant.objects.size()));
    r.outcome = outcomeName(report.outcome);
    r.views = static_cast<int>(report.views.size());
    // Found means answered within kScoreDistance of where it stands (core/episode/score.h):
    // a false or misplaced detection finds nothing.
    r.objects_found = report.score.value().objects_found;
    r.scenes_total = static_cast<int>(report.scenes.size());
    for (const auto& scene : report.scenes) {
      r.scenes_complete += scene.complete;
      if (scene.complete &&
          scene.confidence >= s.parameters.state_machine.required_scene_confidence)
        r.recognised_scenes.push_back(scene.name);
    }
    r.scene_presence =
        evaluation::scenePresences(report.scenes, variant.present_scenes,
                                   s.parameters.state_machine.required_scene_confidence);
    r.sim_time_s = report.sim_time_s;
    r.wall_time_s = report.wall_time_s;
    r.start_object = placed.start_object;
    r.note = placed.note;
    r.surfaces_seen = report.surfaces_seen;
    if (ctx.replays.wants(r)) {
      const auto file = ctx.replay_dir / replayFileName(v.magnitude, v.variant, strategy);
      writeReplay(file,
                  {s, variant, report, steps, strategy, findStrategy(strategy).oracle,
                   variantName(s, spec, v)},
                  ctx.meshes);
      out.replays.push_back(file.string());
    }
    out.records.push_back(std::move(r));
  }
  evaluation::scoreVariant(out.records);
  return out;
}

}  // namespace asr::sim
