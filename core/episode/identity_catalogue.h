#pragma once
// One catalogue of the object types and objects of a run: small integer ids with their names,
// made once when a run starts from a scenario and its scene models, and used from recognition
// to the outputs (detections, the prediction cloud, the NBV's object set, stored views, step
// records, the run report). Names appear only at the edges: the scenario file in, run.json,
// log.jsonl and captions out. The ISM's own type and instance indices (ism::SceneModelSet) are
// mapped to the catalogue here, once, so the ISM library keeps its own tables and works without
// a scenario (asr learn / recognize / predict).
//
// Ids are given in name order (types by name, objects by type name, then instance id), so
// ordering by id is ordering by name: sets and sorted lists of ids list objects as the names
// did.

#include <compare>
#include <map>
#include <optional>
#include <set>
#include <string>
#include <utility>
#include <vector>

#include "core/ism/ism_model.h"
#include "core/world/world.h"

namespace asr {

// An object type of the run (e.g. "Cup"): index into the catalogue's types.
struct TypeId {
  int value = -1;
  auto operator<=>(const TypeId&) const = default;
};

// One object of the run, a type and an instance id (e.g. "Cup" / "1"): index into the
// catalogue's objects.
struct ObjectId {
  int value = -1;
  auto operator<=>(const ObjectId&) const = default;
};

class IdentityCatalogue {
 public:
  // (type name, instance id) of one object.
  using ObjectName = std::pair<std::string, std::string>;

  // Types: `types`. Objects: `objects` and every leaf object of `models`. Throws
  // std::invalid_argument for an object whose type is not among `types`. Made from a scenario
  // by catalogueOf (core/scenario/scenario_catalogue.h).
  IdentityCatalogue(std::vector<ObjectType> types, std::set<ObjectName> objects,
                    const ism::SceneModelSet& models);

  int typeCount() const { return static_cast<int>(types_.size()); }
  int objectCount() const { return static_cast<int>(objects_.size()); }

  // The scenario's description of the type (name, size, lines of sight, runtime). Throws
  // std::out_of_range for an id not of this catalogue.
  const ObjectType& type(TypeId id) const;
  const std::string& typeName(TypeId id) const { return type(id).name; }
  TypeId typeOf(ObjectId id) const { return object(id).type; }
  // The instance id as the scenario and the recordings write it, e.g. "1" or "011021054100".
  const std::string& instanceName(ObjectId id) const { return object(id).instance; }
  // "type/id", as logs and collision bodies name an object.
  std::string objectName(ObjectId id) const;
  // Every object of the type, by id.
  std::vector<ObjectId> objectsOf(TypeId type) const;

  std::optional<TypeId> findType(const std::string& name) const;
  std::optional<ObjectId> findObject(const std::string& type, const std::string& instance) const;

  // ---- the scene models' indices (ism::SceneModelSet::type_names, instance_ids) ----
  // The object the models call (type, instance); throws std::out_of_range for a pair the
  // catalogue was not made with (models other than its own).
  ObjectId objectOfModel(int model_type, int model_instance) const;
  ObjectId objectOfModel(const ism::ObjectKey& key) const {
    return objectOfModel(key.type, key.instance);
  }
  // The models' (type, instance) indices of an object, or nothing when the models do not know
  // its type or its instance id (an object no scene contains).
  std::optional<ism::ObjectKey> modelKeyOf(ObjectId id) const;

 private:
  struct Object {
    TypeId type;
    std::string instance;
    std::optional<ism::ObjectKey> model;  // the models' indices of its type and instance id
  };
  const Object& object(ObjectId id) const;

  std::vector<ObjectType> types_;  // by name
  std::vector<Object> objects_;    // by (type name, instance id)
  std::map<std::pair<int, int>, ObjectId> by_model_key_;
};

// The types of `objects`, ascending (= in name order), each once.
template <class Objects>
std::vector<TypeId> typesOf(const IdentityCatalogue& catalogue, const Objects& objects) {
  std::set<TypeId> types;
  for (const ObjectId o : objects) types.insert(catalogue.typeOf(o));
  return {types.begin(), types.end()};
}

// Names of `ids`, in their order.
std::vector<std::string> typeNames(const IdentityCatalogue& catalogue,
                                   const std::vector<TypeId>& ids);

}  // namespace asr
