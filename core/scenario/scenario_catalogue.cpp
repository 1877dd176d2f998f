#include "core/scenario/scenario_catalogue.h"

#include <set>

namespace asr {
namespace {

using Name = IdentityCatalogue::ObjectName;

IdentityCatalogue make(const Scenario& s, const ism::SceneModelSet& models,
                       const Constellation* run) {
  std::set<Name> names;
  for (const Constellation& c : s.constellations)
    for (const PlacedObject& o : c.objects) names.insert({o.type, o.id});
  for (const SceneDemonstration& d : s.scenes)
    for (const ObjectTrajectory& t : d.trajectories) names.insert({t.type, t.id});
  if (run != nullptr)
    for (const PlacedObject& o : run->objects) names.insert({o.type, o.id});
  return IdentityCatalogue(s.object_types, std::move(names), models);
}

}  // namespace

IdentityCatalogue catalogueOf(const Scenario& s, const ism::SceneModelSet& models,
                              const Constellation& run) {
  return make(s, models, &run);
}

IdentityCatalogue catalogueOf(const Scenario& s, const ism::SceneModelSet& models) {
  return make(s, models, nullptr);
}

IdentityCatalogue catalogueOf(const Scenario& s) { return make(s, ism::SceneModelSet{}, nullptr); }

IdentityCatalogue catalogueOf(const Scenario& s, const Constellation& run) {
  return make(s, ism::SceneModelSet{}, &run);
}

}  // namespace asr
