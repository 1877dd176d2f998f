#include "core/evaluation/presence_draw.h"

#include <algorithm>
#include <map>
#include <set>

#include "core/common/random.h"

namespace asr::evaluation {
namespace {

using ObjectName = std::pair<std::string, std::string>;  // type, id

bool holds(const Constellation& c, const std::string& scene) {
  return std::find(c.present_scenes.begin(), c.present_scenes.end(), scene) !=
         c.present_scenes.end();
}

bool inScene(const SceneObjects& scene, const ObjectName& key) {
  return std::find(scene.objects.begin(), scene.objects.end(), key) != scene.objects.end();
}

// The constellation a present scene's objects come from: `base` if it holds the scene, else the
// first that does; -1 for none.
int sourceOf(const std::vector<Constellation>& constellations, int base, const std::string& scene) {
  if (holds(constellations[base], scene)) return base;
  for (std::size_t i = 0; i < constellations.size(); ++i)
    if (holds(constellations[i], scene)) return static_cast<int>(i);
  return -1;
}

// The objects of one drawn set of present scenes (flags in the order of `scenes`), or why the
// set does not work.
PresenceDraw objectsFor(const std::vector<Constellation>& constellations, int base,
                        const std::vector<SceneObjects>& scenes, const std::vector<bool>& present) {
  PresenceDraw out;
  std::map<ObjectName, int> source_of_object;  // object -> the constellation it is taken from
  for (std::size_t k = 0; k < scenes.size(); ++k) {
    if (!present[k]) continue;
    const int source = sourceOf(constellations, base, scenes[k].scene);
    if (source < 0) {
      out.failure = "no constellation holds scene " + scenes[k].scene;
      return out;
    }
    if (out.start_constellation < 0) out.start_constellation = source;
    for (const PlacedObject& o : constellations[source].objects) {
      const ObjectName key{o.type, o.id};
      if (!inScene(scenes[k], key)) continue;
      const auto [at, inserted] = source_of_object.emplace(key, source);
      if (!inserted && at->second != source) {
        out.failure =
            "two present scenes need " + o.type + "/" + o.id + " from different constellations";
        return out;
      }
    }
  }
  // A scene not drawn is present all the same when a constellation the objects came from holds
  // it and gave every object of it (the kitchen's gedeck and Gedeck_Ende share one arrangement).
  auto heldWhole = [&](const SceneObjects& scene) {
    for (std::size_t i = 0; i < constellations.size(); ++i) {
      const auto& held = constellations[i].present_scenes;
      if (std::find(held.begin(), held.end(), scene.scene) == held.end()) continue;
      const bool whole =
          !scene.objects.empty() &&
          std::all_of(scene.objects.begin(), scene.objects.end(), [&](const auto& o) {
            const auto at = source_of_object.find(o);
            return at != source_of_object.end() && at->second == static_cast<int>(i);
          });
      if (whole) return true;
    }
    return false;
  };
  for (std::size_t k = 0; k < scenes.size(); ++k)
    if (present[k] || heldWhole(scenes[k])) out.present.push_back(scenes[k].scene);
  auto inAnyScene = [&](const ObjectName& key) {
    return std::any_of(scenes.begin(), scenes.end(),
                       [&](const SceneObjects& s) { return inScene(s, key); });
  };
  for (const PlacedObject& o : constellations[base].objects) {
    const auto at = source_of_object.find({o.type, o.id});
    if (at != source_of_object.end() ? at->second == base : !inAnyScene({o.type, o.id}))
      out.objects.push_back(o);
  }
  for (std::size_t i = 0; i < constellations.size(); ++i) {
    if (static_cast<int>(i) == base) continue;
    for (const PlacedObject& o : constellations[i].objects) {
      const auto at = source_of_object.find({o.type, o.id});
      if (at != source_of_object.end() && at->second == static_cast<int>(i))
        out.objects.push_back(o);
    }
  }
  return out;
}

}  // namespace

std::vector<SceneObjects> sceneObjectsOf(const ism::SceneModelSet& models) {
  std::vector<SceneObjects> out;
  for (const ism::IsmTree& tree : models.scenes) {
    SceneObjects scene{tree.scene_name, {}};
    std::set<ObjectName> seen;
    for (const ism::Ism& ism : tree.isms)
      for (const ism::IsmMember& m : ism.members) {
        if (m.isChildIsm()) continue;
        const ObjectName key{models.type_names[m.object.type],
                             models.instance_ids[m.object.instance]};
        if (seen.insert(key).second) scene.objects.push_back(key);
      }
    out.push_back(std::move(scene));
  }
  return out;
}

PresenceDraw drawPresence(const std::vector<Constellation>& constellations, int base,
                          const std::vector<SceneObjects>& scenes, std::mt19937_64& rng,
                          int max_tries) {
  std::string last = "no scene was drawn present";
  for (int attempt = 0; attempt < max_tries; ++attempt) {
    std::vector<bool> present;
    for (std::size_t k = 0; k < scenes.size(); ++k) present.push_back(bernoulli(rng, 0.5));
    if (std::find(present.begin(), present.end(), true) == present.end()) continue;
    PresenceDraw draw = objectsFor(constellations, base, scenes, present);
    if (draw.failure.empty()) return draw;
    last = draw.failure;
  }
  PresenceDraw failed;
  failed.failure = "no draw of present scenes in " + std::to_string(max_tries) +
                   " tries (the last: " + last + ")";
  return failed;
}

}  // namespace asr::evaluation
