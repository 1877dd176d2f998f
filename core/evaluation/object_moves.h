#pragma once
// Moving the objects of a constellation as an emplacement family prescribes (docs/evaluation.md,
// "Families"). Objects stay on the support surface they stand on (core/world/support_surfaces.h)
// and keep their height; turns are about the world's vertical. A draw that puts an object off its
// surface or onto another object is drawn again, at most `max_tries` times.

#include <optional>
#include <random>
#include <string>
#include <vector>

#include "core/evaluation/emplacement_family.h"
#include "core/scenario/scenario.h"
#include "core/world/support_surfaces.h"

namespace asr::evaluation {

// The support surface object `object` stands on: its base within kStandingTolerance of the
// surface's height and its origin over the surface (within the same tolerance); the lowest such
// surface; nothing for an object standing on none (the floor, mesh furniture).
constexpr double kStandingTolerance = 0.02;  // m
std::optional<int> standingSurface(const std::vector<SupportSurface>& surfaces,
                                   const PlacedObject& object);
// The same for an object of `type`: a `size` type as above; a `box` type (ObjectType::box) by its
// box's lowest point in the world and its box's centre.
std::optional<int> standingSurface(const std::vector<SupportSurface>& surfaces,
                                   const ObjectType& type, const PlacedObject& object);

// Whether `object` of `type` has every corner of its footprint (the xy extent of type.size about
// its origin; for a `box` type the box's face across the object axis nearest to the world's
// vertical, in world xy) on `surface`.
bool footprintOnSurface(const SupportSurface& surface, const ObjectType& type,
                        const PlacedObject& object);

// Whether the footprints of two objects overlap while their heights do (boxes of their types'
// sizes, origin at the base; a `box` type's heights are its box's in the world; a
// separating-axis test in the plane).
bool objectsOverlap(const ObjectType& type_a, const PlacedObject& a, const ObjectType& type_b,
                    const PlacedObject& b);

struct MovedObjects {
  std::vector<PlacedObject> objects;  // in the constellation's order; empty when `failure` is set
  std::string failure;                // why no placement was found
  std::string moved_group;            // rotate only: the surface (or object) that was turned
};

// The objects of `c` moved by `family` at `amplitude`, every draw from `rng`. Start and blind
// return the objects as they are. Objects on no surface are moved within the room and kept at
// their height. Throws std::invalid_argument for an object of an unknown type, for drop, which
// needs physics (sim/evaluation/drop_placement.h), and for presence, which takes its objects from
// the constellations (core/evaluation/presence_draw.h).
MovedObjects moveObjects(const Scenario& s, const Constellation& c, Family family,
                         const FamilyAmplitude& amplitude, std::mt19937_64& rng,
                         int max_tries = 200);

}  // namespace asr::evaluation
