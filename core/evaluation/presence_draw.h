#pragma once
// The presence family's draw (docs/evaluation.md, "Families", presence): which scenes a variant
// holds, and the objects that make it so. Each scene is present with probability 1/2, at least
// one of them; a present scene's objects come from a constellation that holds it
// (Constellation::present_scenes): the varied one if it does, else the first that does. Objects
// of absent scenes go, unless a present scene has them too; objects of no scene stay.

#include <random>
#include <string>
#include <utility>
#include <vector>

#include "core/ism/ism_model.h"
#include "core/scenario/scenario.h"

namespace asr::evaluation {

// A scene's objects by (type name, instance id): the leaf objects of its scene model.
struct SceneObjects {
  std::string scene;
  std::vector<std::pair<std::string, std::string>> objects;
};
// The objects of every scene of `models`, in model order.
std::vector<SceneObjects> sceneObjectsOf(const ism::SceneModelSet& models);

struct PresenceDraw {
  // The scenes the variant holds, in the order of `scenes`: the drawn ones, and any other that a
  // constellation the objects came from holds and gave every object of.
  std::vector<std::string> present;
  std::vector<PlacedObject> objects;  // the variant's objects
  // The constellation (index into the constellations given) the first present scene came from:
  // its robot start is the variant's.
  int start_constellation = -1;
  std::string failure;  // why no draw was found; the other fields are then empty
};

// Draws the scenes of `scenes` present or absent (one bernoulli(1/2) each, in order) until at
// least one is present, every present scene is held by some constellation of `constellations`,
// and no two present scenes need the same object (same type and id) from different
// constellations; at most `max_tries` draws. `base` indexes the constellation varied. The
// objects: those of `base` that a present scene takes from it or that belong to no scene, in
// its order, then those the present scenes take from other constellations, in constellation
// order.
PresenceDraw drawPresence(const std::vector<Constellation>& constellations, int base,
                          const std::vector<SceneObjects>& scenes, std::mt19937_64& rng,
                          int max_tries = 100);

}  // namespace asr::evaluation
