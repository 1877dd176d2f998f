#include "core/episode/identity_catalogue.h"

#include <algorithm>
#include <set>
#include <stdexcept>
#include <utility>

namespace asr {
namespace {

using Name = IdentityCatalogue::ObjectName;

void addModelObjects(const ism::SceneModelSet& models, std::set<Name>& names) {
  for (const ism::IsmTree& tree : models.scenes)
    for (const ism::Ism& ism : tree.isms)
      for (const ism::IsmMember& m : ism.members)
        if (!m.isChildIsm())
          names.insert(
              {models.type_names.at(m.object.type), models.instance_ids.at(m.object.instance)});
}

}  // namespace

IdentityCatalogue::IdentityCatalogue(std::vector<ObjectType> types, std::set<ObjectName> names,
                                     const ism::SceneModelSet& models)
    : types_(std::move(types)) {
  std::stable_sort(types_.begin(), types_.end(),
                   [](const ObjectType& a, const ObjectType& b) { return a.name < b.name; });
  addModelObjects(models, names);
  for (const auto& [type, instance] : names) {
    const std::optional<TypeId> t = findType(type);
    if (!t)
      throw std::invalid_argument("scene models use object type '" + type +
                                  "', which is not among the object types");
    Object o{*t, instance, std::nullopt};
    // The models' indices by name, as recognition has always matched an observation to them.
    const int model_type = ism::findName(models.type_names, type);
    const int model_instance = ism::findName(models.instance_ids, instance);
    if (model_type >= 0 && model_instance >= 0) {
      o.model = ism::ObjectKey{model_type, model_instance};
      by_model_key_[{model_type, model_instance}] = ObjectId{static_cast<int>(objects_.size())};
    }
    objects_.push_back(std::move(o));
  }
}

const ObjectType& IdentityCatalogue::type(TypeId id) const {
  if (id.value < 0 || id.value >= typeCount())
    throw std::out_of_range("no object type " + std::to_string(id.value) + " in the catalogue");
  return types_[id.value];
}

const IdentityCatalogue::Object& IdentityCatalogue::object(ObjectId id) const {
  if (id.value < 0 || id.value >= objectCount())
    throw std::out_of_range("no object " + std::to_string(id.value) + " in the catalogue");
  return objects_[id.value];
}

std::string IdentityCatalogue::objectName(ObjectId id) const {
  return typeName(typeOf(id)) + "/" + instanceName(id);
}

std::vector<ObjectId> IdentityCatalogue::objectsOf(TypeId type) const {
  std::vector<ObjectId> out;
  for (int i = 0; i < objectCount(); ++i)
    if (objects_[i].type == type) out.push_back(ObjectId{i});
  return out;
}

std::optional<TypeId> IdentityCatalogue::findType(const std::string& name) const {
  const auto it =
      std::lower_bound(types_.begin(), types_.end(), name,
                       [](const ObjectType& t, const std::string& n) { return t.name < n; });
  if (it == types_.end() || it->name != name) return std::nullopt;
  return TypeId{static_cast<int>(it - types_.begin())};
}

std::optional<ObjectId> IdentityCatalogue::findObject(const std::string& type,
                                                      const std::string& instance) const {
  const std::optional<TypeId> t = findType(type);
  if (!t) return std::nullopt;
  const auto it =
      std::lower_bound(objects_.begin(), objects_.end(), std::make_pair(*t, instance),
                       [](const Object& o, const std::pair<TypeId, std::string>& k) {
                         return std::tie(o.type, o.instance) < std::tie(k.first, k.second);
                       });
  if (it == objects_.end() || it->type != *t || it->instance != instance) return std::nullopt;
  return ObjectId{static_cast<int>(it - objects_.begin())};
}

ObjectId IdentityCatalogue::objectOfModel(int model_type, int model_instance) const {
  const auto it = by_model_key_.find({model_type, model_instance});
  if (it == by_model_key_.end())
    throw std::out_of_range("the scene models' object (" + std::to_string(model_type) + ", " +
                            std::to_string(model_instance) + ") is not in the catalogue");
  return it->second;
}

std::optional<ism::ObjectKey> IdentityCatalogue::modelKeyOf(ObjectId id) const {
  return object(id).model;
}

std::vector<std::string> typeNames(const IdentityCatalogue& catalogue,
                                   const std::vector<TypeId>& ids) {
  std::vector<std::string> names;
  for (const TypeId t : ids) names.push_back(catalogue.typeName(t));
  return names;
}

}  // namespace asr
