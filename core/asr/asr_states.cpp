#include "core/asr/asr_states.h"

#include <algorithm>
#include <map>
#include <optional>
#include <sstream>
#include <stdexcept>

#include "core/asr/detection_filter.h"
#include "core/asr/prediction.h"
#include "core/asr/prediction_cloud.h"
#include "core/asr/prediction_uncertainty.h"
#include "core/asr/scene_answers.h"
#include "core/asr/support_placement.h"

namespace asr {
namespace {

SceneSnapshot snapshotOf(const ism::SceneInstance& instance, const ism::SceneModelSet& models,
                         const IdentityCatalogue& catalogue) {
  SceneSnapshot s;
  s.name = models.scenes.at(instance.scene).scene_name;
  s.confidence = instance.confidence;
  s.complete = instance.missing.empty();
  s.X_WF = instance.X_WF;
  for (const auto& o : instance.matched)
    s.matched.push_back({catalogue.objectOfModel(o.type, o.instance), o.X_WO});
  s.missing = static_cast<int>(instance.missing.size());
  return s;
}

std::vector<ism::ObjectKey> keysOf(const std::vector<ism::Observation>& matched) {
  std::vector<ism::ObjectKey> keys;
  for (const auto& o : matched) keys.push_back({o.type, o.instance});
  return keys;
}

// "S3 instance (confidence 0.5, 3 missing)", for the log.
std::string describe(const LoopContext& ctx, const ism::SceneInstance& instance) {
  std::ostringstream note;
  note << ctx.model.models.scenes[instance.scene].scene_name << " instance (confidence "
       << instance.confidence << ", " << instance.missing.size() << " missing)";
  return note.str();
}

// The instance's predictions at widening step `step` (Sec. VII-C; core/asr/
// prediction_uncertainty.h): turned about the centroid of its found objects by step times the
// assumed orientation error. An instance still has a wider step ahead is queued for it, to be
// searched when every instance was searched at its narrower cloud.
std::vector<Prediction> predictFrom(LoopContext& ctx, const ism::SceneInstance& instance,
                                    int step) {
  std::vector<Prediction> predictions =
      predictionsOf(ctx.model.predictors[instance.scene].predict(instance.X_WF,
                                                                 keysOf(instance.matched), ctx.rng),
                    ctx.model.catalogue);
  if (step > 0 && !instance.matched.empty()) {
    Eigen::Vector3d centroid = Eigen::Vector3d::Zero();
    for (const auto& o : instance.matched) centroid += o.X_WO.translation();
    centroid /= static_cast<double>(instance.matched.size());
    widenPredictions(predictions, centroid, step * ctx.model.params.prediction_orientation_error,
                     ctx.rng);
  }
  if (step < ctx.model.params.widening_steps && ctx.model.params.prediction_orientation_error > 0)
    ctx.widening.push_back({instance, step + 1});
  return predictions;
}

// Every predicted object's positions go to the direct search (its promising surfaces), as
// predicted: also those that placement drops for hanging in the air, which still say roughly
// where the object is.
void addPredictionsTo(DirectSearch& direct, const std::vector<Prediction>& predictions) {
  std::map<ObjectId, std::vector<Eigen::Vector3d>> by_object;
  for (const Prediction& p : predictions) by_object[p.object].push_back(p.X_WO.translation());
  for (const auto& [object, positions] : by_object) direct.addPredictions(object, positions);
}

// Drops the predictions of objects no sought scene misses (found, or of scenes decided).
void keepSought(std::vector<Prediction>& predictions, const std::vector<ObjectId>& sought) {
  std::erase_if(predictions, [&](const Prediction& p) {
    return !std::binary_search(sought.begin(), sought.end(), p.object);
  });
}

}  // namespace

// Sec. VI-A: ASR begins once an initial set of objects is detected; at the start every type of
// every scene is searched.
Outcome initialObjectDetection(LoopContext& ctx, const DetectionResult& r) {
  ctx.recordView(ctx.model.scene_types);
  const FilteredDetections in_view = keepInViewPair(
      r.detections, ctx.ep().cameras(), ctx.model.params.nbv.frustum, ctx.model.catalogue);
  const std::vector<Detection> added = ctx.addFound(in_view.kept);
  ctx.detail = (added.empty() ? "nothing detected" : "found " + ctx.names(added)) +
               rejectionNote(in_view, ctx.model.catalogue);
  if (!added.empty()) return Outcome::FoundObjects;
  // Past the paper, which starts with an object in view: a start that sees nothing searches
  // directly, where the demonstrations showed the objects first.
  if (!ctx.direct) return Outcome::NoObjectsFound;
  ctx.detail += "; searching directly";
  return Outcome::SearchDirectly;
}

// Sec. VI-A: every localised object goes to passive recognition; scenes whose best instance is
// complete are done, the incomplete instances of the other scenes fill the buffer.
Outcome sceneRecognition(LoopContext& ctx) {
  const std::vector<ism::SceneInstance> results =
      ctx.model.recognizer.recognize(observationsOf(ctx.found, ctx.model.catalogue));
  const std::size_t scene_count = ctx.model.models.scenes.size();
  std::vector<bool> seen(scene_count, false);
  std::vector<SceneRecognition> recognition(scene_count);
  for (const auto& r : results) {  // by descending confidence: the first per scene is its best
    if (!seen[r.scene]) {
      ctx.scenes[r.scene] = snapshotOf(r, ctx.model.models, ctx.model.catalogue);
      for (const Detection& m : ctx.scenes[r.scene].matched)
        recognition[r.scene].matched.push_back(m.object);
    }
    seen[r.scene] = true;
    if (r.missing.empty() && r.confidence >= ctx.model.params.required_scene_confidence)
      recognition[r.scene].recognised = true;
  }
  std::vector<ObjectId> found;
  for (const Detection& d : ctx.found) found.push_back(d.object);
  ctx.belief.update(found, recognition);
  ctx.updateVerdicts();
  // Every scene not recognised predicts, also one judged absent or not asked: its instances
  // say where their models expect the objects the sought scenes miss (posePrediction keeps only
  // the predictions of those).
  std::vector<ism::SceneInstance> incomplete;
  for (const auto& r : results)
    if (!r.missing.empty() && !recognition[r.scene].recognised) incomplete.push_back(r);
  ctx.buffer.replace(std::move(incomplete));
  ctx.widening.clear();  // the new instances start at their narrowest clouds
  ctx.flushStep();

  std::ostringstream note;
  for (const auto& s : ctx.scenes)
    note << s.name << " " << s.confidence << (s.complete ? " complete" : "") << "; ";
  note << ctx.buffer.size() << " incomplete instances buffered";
  ctx.detail = note.str();
  if (ctx.questionAnswered()) {
    ctx.detail += "; " + ctx.answerNote();
    // Every scene of the question recognised says more than a question answered.
    const bool all_present = std::all_of(ctx.model.question.begin(), ctx.model.question.end(),
                                         [&](int s) { return recognition[s].recognised; });
    return all_present ? Outcome::FoundAllRequiredScenes : Outcome::QuestionAnswered;
  }
  if (ctx.soughtObjects().empty()) return Outcome::FoundAllObjects;
  return Outcome::FoundScenes;
}

// Sec. VI-A: the next instance from the buffer predicts the poses of the objects it misses.
// Instances whose predictions are all of objects found already are skipped.
Outcome posePrediction(LoopContext& ctx) {
  int skipped = 0;
  while (!ctx.buffer.empty() || !ctx.widening.empty()) {
    std::vector<Prediction> predictions;
    std::ostringstream note;
    if (ctx.buffer.empty()) {
      // Every instance was searched at its narrower cloud: the next wider one (Sec. VII-C).
      const WideningInstance next = ctx.widening.front();
      ctx.widening.pop_front();
      predictions = predictFrom(ctx, next.instance, next.step);
      ctx.cloud_widened_by = next.step * ctx.model.params.prediction_orientation_error;
      note << describe(ctx, next.instance) << ", widened to "
           << next.step * ctx.model.params.prediction_orientation_error * 180 / M_PI << " deg";
    } else if (ctx.model.params.instance_selection == InstanceSelection::Greedy) {
      const ism::SceneInstance instance = ctx.buffer.takeBest(ctx.rng);
      predictions = predictFrom(ctx, instance, 0);
      ctx.cloud_widened_by = 0;
      note << describe(ctx, instance);
    } else {
      const auto drawn =
          ctx.buffer.takeResampled(ctx.model.params.importance_resampled_size, ctx.rng);
      for (const auto& d : drawn)
        for (int k = 0; k < d.times; ++k) {
          const std::vector<Prediction> p =
              predictionsOf(ctx.model.predictors[d.instance.scene].predict(
                                d.instance.X_WF, keysOf(d.instance.matched), ctx.rng),
                            ctx.model.catalogue);
          predictions.insert(predictions.end(), p.begin(), p.end());
        }
      note << drawn.size() << " resampled instances";
      ctx.cloud_widened_by = 0;
    }
    keepSought(predictions, ctx.soughtObjects());
    if (ctx.direct) addPredictionsTo(*ctx.direct, predictions);
    SupportPlacement placed;
    if (ctx.model.params.place_on_support)
      placed = placeOnSupport(
          predictions, ctx.model.surfaces, ctx.ep().map(), ctx.model.params.support_distance,
          /*inset=*/0.05, [&](const Prediction& p) {
            return ctx.model.catalogue.type(ctx.model.catalogue.typeOf(p.object)).box;
          });
    ctx.search.start(makePredictionCloud(predictions, ctx.model.catalogue, ctx.found));
    const nbv::PredictedPoses& cloud = ctx.search.cloud();
    if (cloud.size() == 0) {
      ++skipped;
      continue;
    }
    note << ": " << cloud.size() << " poses of " << cloud.lineCounts().objects.size() << " objects";
    if (ctx.model.params.place_on_support)
      note << " (on support: " << placed.lifted << " lifted, " << placed.shifted << " shifted, "
           << placed.dropped << " dropped)";
    note << "; " << ctx.buffer.size() << " instances left";
    if (!ctx.widening.empty()) note << ", " << ctx.widening.size() << " to widen";
    if (skipped > 0) note << " (" << skipped << " skipped: nothing left to predict)";
    ctx.detail = note.str();
    return Outcome::Predicted;
  }
  ctx.detail = "the buffer of incomplete instances is empty";
  if (ctx.direct) {
    ctx.detail += "; searching the uncovered support surfaces";
    return Outcome::SearchDirectly;
  }
  return Outcome::NoPredictionsLeft;
}

std::optional<Look> lookOf(State state, const LoopContext& ctx) {
  switch (state) {
    case State::ObjectDetection:
      return Look{std::nullopt, ctx.model.scene_types};
    case State::MoveToView:
      return Look{ctx.search.view().best.configuration, ctx.search.viewTypes()};
    case State::DirectMove:
      return Look{ctx.direct_view->goal, soughtTypes(ctx)};
    default:
      return std::nullopt;
  }
}

Outcome runState(State state, LoopContext& ctx) {
  switch (state) {
    case State::SceneRecognition:
      return sceneRecognition(ctx);
    case State::PosePrediction:
      return posePrediction(ctx);
    case State::NbvSetPointCloud:
      return nbvSetPointCloud(ctx);
    case State::NbvCalculation:
      return nbvCalculation(ctx);
    case State::NbvUpdatePointCloud:
      return nbvUpdatePointCloud(ctx);
    case State::DirectSearch:
      return directSearch(ctx);
    default:
      throw std::logic_error(std::string(stateName(state)) + " needs a look, not a handler");
  }
}

}  // namespace asr
