#include "sim/io/ism/ism_model_file.h"

#include <cerrno>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <optional>
#include <stdexcept>

#include <yaml-cpp/yaml.h>

#include "sim/io/atomic_file.h"
#include "sim/io/yaml/yaml_diagnostics.h"
#include "sim/io/yaml/yaml_document.h"

namespace asr::sim {
namespace {

constexpr const char* kFormat = "asr-sim/scene-models/1";
constexpr std::size_t kVoteFields = 18;  // radius, 4 quaternions, track index

// ---- writing --------------------------------------------------------------------------------

void appendDouble(std::string& out, double v) {
  char buffer[32];
  std::snprintf(buffer, sizeof buffer, "%.17g", v);
  out += buffer;
}

// A YAML double-quoted scalar.
std::string quoted(const std::string& s) {
  std::string out = "\"";
  for (const char c : s) {
    const auto u = static_cast<unsigned char>(c);
    if (c == '"' || c == '\\') {
      out += '\\';
      out += c;
    } else if (u < 0x20 || u == 0x7f) {
      char buffer[8];
      std::snprintf(buffer, sizeof buffer, "\\x%02x", u);
      out += buffer;
    } else {
      out += c;
    }
  }
  return out + "\"";
}

void appendQuat(std::string& out, const Eigen::Quaterniond& q) {
  for (const double v : {q.w(), q.x(), q.y(), q.z()}) {
    out += ", ";
    appendDouble(out, v);
  }
}

void appendNameList(std::string& out, const char* key, const std::vector<std::string>& names) {
  out += key;
  out += ":";
  if (names.empty()) out += " []";
  for (const std::string& n : names) out += "\n  - " + quoted(n);
  out += "\n";
}

const std::string& nameAt(const std::vector<std::string>& table, int id, const char* what,
                          const ism::Ism& ism) {
  if (id < 0 || id >= static_cast<int>(table.size()))
    throw std::invalid_argument("sceneModelsToYaml: ISM '" + ism.name + "' has a member with " +
                                what + " id " + std::to_string(id) + " outside the name table");
  return table[id];
}

// ---- reading --------------------------------------------------------------------------------
// Every problem is reported to the sink and the entry it is in is skipped, so that one pass
// reports the independent problems of the file; checks that would only repeat an earlier problem
// (names looked up in a table that had errors, the tree of a scene with a bad ISM) are left out.

const InputKind kModelFile{"a model file",
                           "a mapping with the keys format, type_names, instance_ids, scenes"};

class Reader {
 public:
  explicit Reader(DiagnosticSink& sink) : sink_(sink) {}

  void error(const YAML::Node& at, const std::string& key_path, const std::string& message) {
    sink_.error(at.Mark(), key_path, message);
  }

  // Reports a node that is not a mapping and every key of it not in `allowed`; false for the
  // former.
  bool checkKeys(const YAML::Node& map, const std::string& path,
                 const std::vector<std::string>& allowed) {
    if (!map.IsMap()) {
      error(map, path, "expected a mapping");
      return false;
    }
    for (const auto& kv : map) {
      const std::string key = kv.first.Scalar();
      bool known = false;
      for (const std::string& a : allowed) known = known || a == key;
      if (!known)
        error(kv.first, childKeyPath(path, key),
              "unknown key '" + key + "'" + didYouMean(key, allowed));
    }
    return true;
  }

  // The value of `key` of a mapping (checkKeys first); a missing key is reported at the mapping.
  std::optional<YAML::Node> child(const YAML::Node& map, const std::string& path,
                                  const std::string& key) {
    const YAML::Node node = map[key];
    if (!node) {
      error(map, path, "missing key '" + key + "'");
      return std::nullopt;
    }
    return node;
  }

  std::optional<std::string> string(const YAML::Node& node, const std::string& path) {
    if (!node.IsScalar()) {
      error(node, path, "expected a string");
      return std::nullopt;
    }
    return node.Scalar();
  }

  std::optional<YAML::Node> sequence(const YAML::Node& node, const std::string& path) {
    if (!node.IsSequence()) {
      error(node, path, "expected a sequence");
      return std::nullopt;
    }
    return node;
  }

  std::optional<double> number(const YAML::Node& node, const std::string& path) {
    if (!node.IsScalar()) {
      error(node, path, "expected a number");
      return std::nullopt;
    }
    const std::string& s = node.Scalar();
    char* end = nullptr;
    errno = 0;
    const double v = std::strtod(s.c_str(), &end);
    if (s.empty() || *end != '\0' || errno == ERANGE || !std::isfinite(v)) {
      error(node, path, "'" + s + "' is not a finite number");
      return std::nullopt;
    }
    return v;
  }

  std::optional<long long> integer(const YAML::Node& node, const std::string& path) {
    if (!node.IsScalar()) {
      error(node, path, "expected an integer");
      return std::nullopt;
    }
    const std::string& s = node.Scalar();
    char* end = nullptr;
    errno = 0;
    const long long v = std::strtoll(s.c_str(), &end, 10);
    if (s.empty() || *end != '\0' || errno == ERANGE || v < 0 || v > 2147483647LL) {
      error(node, path, "'" + s + "' is not an integer in [0, 2^31)");
      return std::nullopt;
    }
    return v;
  }

  // child(), then string() or sequence() of it.
  std::optional<std::string> childString(const YAML::Node& map, const std::string& path,
                                         const std::string& key) {
    const auto node = child(map, path, key);
    return node ? string(*node, childKeyPath(path, key)) : std::nullopt;
  }
  std::optional<YAML::Node> childSequence(const YAML::Node& map, const std::string& path,
                                          const std::string& key) {
    const auto node = child(map, path, key);
    return node ? sequence(*node, childKeyPath(path, key)) : std::nullopt;
  }

 private:
  DiagnosticSink& sink_;
};

// A name table; nothing when it has a problem (so that no name is looked up in it).
std::optional<std::vector<std::string>> readNameTable(Reader& r, const YAML::Node& root,
                                                      const std::string& key) {
  const auto list = r.childSequence(root, "", key);
  if (!list) return std::nullopt;
  std::vector<std::string> names;
  bool ok = true;
  for (std::size_t i = 0; i < list->size(); ++i) {
    const std::string path = indexKeyPath(key, i);
    const auto name = r.string((*list)[i], path);
    if (!name) {
      ok = false;
      continue;
    }
    if (ism::findName(names, *name) >= 0) {
      r.error((*list)[i], path, "duplicate name '" + *name + "'");
      ok = false;
      continue;
    }
    names.push_back(*name);
  }
  if (!ok) return std::nullopt;
  return names;
}

std::optional<ism::Vote> readVote(Reader& r, const YAML::Node& node, const std::string& path) {
  if (!r.sequence(node, path)) return std::nullopt;
  if (node.size() != kVoteFields) {
    r.error(node, path,
            "a vote has " + std::to_string(kVoteFields) +
                " entries (radius, 4 quaternions w x y z, track index), this one " +
                std::to_string(node.size()));
    return std::nullopt;
  }
  double v[kVoteFields - 1];
  bool ok = true;
  for (std::size_t i = 0; i + 1 < kVoteFields; ++i) {
    const auto x = r.number(node[i], indexKeyPath(path, i));
    ok = ok && x.has_value();
    v[i] = x.value_or(0.0);
  }
  const auto track = r.integer(node[kVoteFields - 1], indexKeyPath(path, kVoteFields - 1));
  if (!ok || !track) return std::nullopt;
  if (v[0] < 0.0) {
    r.error(node[0], indexKeyPath(path, 0), "the radius must be >= 0");
    ok = false;
  }
  for (int q = 0; q < 4; ++q) {
    const double norm =
        Eigen::Vector4d(v[1 + 4 * q], v[2 + 4 * q], v[3 + 4 * q], v[4 + 4 * q]).norm();
    if (std::abs(norm - 1.0) > 1e-6) {
      r.error(node[1 + 4 * q], indexKeyPath(path, 1 + 4 * q),
              "quaternion " + std::to_string(q + 1) + " is not of unit norm (" +
                  std::to_string(norm) + ")");
      ok = false;
    }
  }
  if (!ok) return std::nullopt;
  ism::Vote vote;
  vote.radius = v[0];
  vote.objectToRefQuat = Eigen::Quaterniond(v[1], v[2], v[3], v[4]);
  vote.objectToRefPoseQuat = Eigen::Quaterniond(v[5], v[6], v[7], v[8]);
  vote.refToObjectQuat = Eigen::Quaterniond(v[9], v[10], v[11], v[12]);
  vote.refToObjectPoseQuat = Eigen::Quaterniond(v[13], v[14], v[15], v[16]);
  vote.trackIndex = static_cast<int>(*track);
  return vote;
}

// The child ISM names of the members, resolved once all ISM names of the tree are known.
struct PendingChild {
  int ism = -1, member = -1;
  std::string name;
  YAML::Node node;
  std::string path;
};

// The name tables members refer to; a table that had a problem is absent.
struct NameTables {
  const std::vector<std::string>* types = nullptr;
  const std::vector<std::string>* instances = nullptr;
};

// One member of an ISM; nothing when it has a problem (reported).
std::optional<ism::IsmMember> readMember(Reader& r, const YAML::Node& mn, const std::string& mpath,
                                         const NameTables& tables, int ism_index, int m,
                                         std::vector<ism::Vote>& votes_out,
                                         std::vector<PendingChild>& pending) {
  if (!r.checkKeys(mn, mpath, {"type", "instance", "child", "votes"})) return std::nullopt;
  ism::IsmMember member;
  bool ok = true;
  if (mn["child"]) {
    if (mn["type"] || mn["instance"]) {
      r.error(mn, mpath, "a member is either an object (type, instance) or a child ISM, not both");
      ok = false;
    } else if (const auto name = r.string(mn["child"], childKeyPath(mpath, "child"))) {
      pending.push_back({ism_index, m, *name, mn["child"], childKeyPath(mpath, "child")});
    } else {
      ok = false;
    }
  } else {
    const auto type = r.childString(mn, mpath, "type");
    const auto instance = r.childString(mn, mpath, "instance");
    ok = type && instance;
    if (type && tables.types) {
      member.object.type = ism::findName(*tables.types, *type);
      if (member.object.type < 0) {
        r.error(mn["type"], childKeyPath(mpath, "type"),
                "type '" + *type + "' is not in type_names");
        ok = false;
      }
    }
    if (instance && tables.instances) {
      member.object.instance = ism::findName(*tables.instances, *instance);
      if (member.object.instance < 0) {
        r.error(mn["instance"], childKeyPath(mpath, "instance"),
                "instance '" + *instance + "' is not in instance_ids");
        ok = false;
      }
    }
    ok = ok && tables.types && tables.instances;
  }
  const std::string vpath = childKeyPath(mpath, "votes");
  const auto votes = r.childSequence(mn, mpath, "votes");
  if (!votes) return std::nullopt;
  if (votes->size() == 0) {
    r.error(*votes, vpath, "a member needs at least one vote");
    return std::nullopt;
  }
  member.vote_begin = static_cast<int>(votes_out.size());
  for (std::size_t v = 0; v < votes->size(); ++v) {
    const auto vote = readVote(r, (*votes)[v], indexKeyPath(vpath, v));
    if (vote)
      votes_out.push_back(*vote);
    else
      ok = false;
  }
  member.vote_count = static_cast<int>(votes->size());
  if (!ok) return std::nullopt;
  return member;
}

std::optional<ism::Ism> readIsm(Reader& r, const YAML::Node& node, const std::string& path,
                                const NameTables& tables, int ism_index,
                                std::vector<PendingChild>& pending) {
  if (!r.checkKeys(node, path, {"name", "expected_max_weight", "reference", "members"}))
    return std::nullopt;
  ism::Ism ism;
  bool ok = true;
  if (const auto name = r.childString(node, path, "name"))
    ism.name = *name;
  else
    ok = false;
  if (const auto w = r.child(node, path, "expected_max_weight")) {
    const auto weight = r.number(*w, childKeyPath(path, "expected_max_weight"));
    if (weight && !(*weight > 0.0))
      r.error(*w, childKeyPath(path, "expected_max_weight"), "must be > 0");
    ok = ok && weight && *weight > 0.0;
    ism.expected_max_weight = weight.value_or(0.0);
  } else {
    ok = false;
  }
  const std::string members_path = childKeyPath(path, "members");
  const auto members = r.childSequence(node, path, "members");
  if (members && members->size() == 0) {
    r.error(*members, members_path, "an ISM needs at least one member");
    ok = false;
  }
  if (members) {
    for (std::size_t m = 0; m < members->size(); ++m) {
      const auto member = readMember(r, (*members)[m], indexKeyPath(members_path, m), tables,
                                     ism_index, static_cast<int>(m), ism.votes, pending);
      if (member)
        ism.members.push_back(*member);
      else
        ok = false;
    }
  } else {
    ok = false;
  }
  if (const auto ref = r.child(node, path, "reference")) {
    const auto reference = r.integer(*ref, childKeyPath(path, "reference"));
    if (reference && members && *reference >= static_cast<long long>(members->size())) {
      r.error(*ref, childKeyPath(path, "reference"),
              "member index " + std::to_string(*reference) + " out of range (" +
                  std::to_string(members->size()) + " members)");
      ok = false;
    }
    ok = ok && reference;
    ism.reference_member = static_cast<int>(reference.value_or(0));
  } else {
    ok = false;
  }
  if (!ok) return std::nullopt;
  return ism;
}

std::optional<ism::IsmTree> readTree(Reader& r, const YAML::Node& node, const std::string& path,
                                     const NameTables& tables) {
  if (!r.checkKeys(node, path, {"scene", "root", "isms"})) return std::nullopt;
  ism::IsmTree tree;
  bool ok = true;
  if (const auto scene = r.childString(node, path, "scene"))
    tree.scene_name = *scene;
  else
    ok = false;
  const auto root_name = r.childString(node, path, "root");
  const std::string isms_path = childKeyPath(path, "isms");
  const auto isms = r.childSequence(node, path, "isms");
  if (!isms) return std::nullopt;
  if (isms->size() == 0) {
    r.error(*isms, isms_path, "a scene needs at least one ISM");
    return std::nullopt;
  }
  std::vector<PendingChild> pending;
  std::vector<std::string> names;
  for (std::size_t i = 0; i < isms->size(); ++i) {
    const std::string ipath = indexKeyPath(isms_path, i);
    auto ism = readIsm(r, (*isms)[i], ipath, tables, static_cast<int>(i), pending);
    if (!ism) {
      ok = false;
      continue;
    }
    if (ism::findName(names, ism->name) >= 0) {
      r.error((*isms)[i]["name"], childKeyPath(ipath, "name"),
              "duplicate ISM name '" + ism->name + "'");
      ok = false;
    }
    names.push_back(ism->name);
    tree.isms.push_back(std::move(*ism));
  }
  // The tree's structure is checked only when every ISM was read (the indices are the file's).
  if (!ok || !root_name) return std::nullopt;
  tree.root = ism::findName(names, *root_name);
  if (tree.root < 0) {
    r.error(node["root"], childKeyPath(path, "root"), "no ISM named '" + *root_name + "'");
    return std::nullopt;
  }

  for (const PendingChild& p : pending) {
    const int child = ism::findName(names, p.name);
    if (child < 0) {
      r.error(p.node, p.path, "no ISM named '" + p.name + "' in this scene");
      ok = false;
    } else if (child == tree.root) {
      r.error(p.node, p.path, "the root ISM cannot be a child");
      ok = false;
    } else if (tree.isms[child].parent >= 0) {
      r.error(p.node, p.path, "ISM '" + p.name + "' is a child of two members");
      ok = false;
    } else {
      tree.isms[child].parent = p.ism;
      tree.isms[p.ism].members[p.member].child_ism = child;
    }
  }
  if (!ok) return std::nullopt;
  for (std::size_t i = 0; i < tree.isms.size(); ++i)
    for (const ism::IsmMember& m : tree.isms[i].members)
      if (m.isChildIsm()) tree.isms[i].children.push_back(m.child_ism);

  // Heights from the root; an ISM not reached is detached (or on a cycle).
  std::vector<int> queue{tree.root};
  std::vector<bool> reached(tree.isms.size(), false);
  reached[tree.root] = true;
  for (std::size_t k = 0; k < queue.size(); ++k)
    for (const int c : tree.isms[queue[k]].children) {
      reached[c] = true;
      tree.isms[c].height = tree.isms[queue[k]].height + 1;
      tree.max_height = std::max(tree.max_height, tree.isms[c].height);
      queue.push_back(c);
    }
  for (std::size_t i = 0; i < tree.isms.size(); ++i)
    if (!reached[i]) {
      r.error((*isms)[i], indexKeyPath(isms_path, i),
              "ISM '" + tree.isms[i].name + "' is not below the root '" + *root_name + "'");
      ok = false;
    }
  if (!ok) return std::nullopt;
  return tree;
}

// The models of a parsed document (nothing when the file could not be parsed, the reasons in
// the sink); throws ModelFileError with every diagnostic of the sink if there are any.
ism::SceneModelSet readModels(const std::optional<YAML::Node>& document, DiagnosticSink& sink) {
  ism::SceneModelSet set;
  if (document) {
    Reader r(sink);
    const YAML::Node& doc = *document;
    if (!doc.IsMap()) {
      r.error(doc, "", "expected a mapping with the keys format, type_names, instance_ids, scenes");
    } else {
      r.checkKeys(doc, "", {"format", "type_names", "instance_ids", "scenes"});
      // Another format's content is not checked against this one.
      const auto format = r.childString(doc, "", "format");
      if (format && *format != kFormat)
        r.error(doc["format"], "format",
                "unsupported format '" + *format + "', expected '" + kFormat + "'");
      if (format && *format == kFormat) {
        const auto types = readNameTable(r, doc, "type_names");
        const auto instances = readNameTable(r, doc, "instance_ids");
        if (types) set.type_names = *types;
        if (instances) set.instance_ids = *instances;
        const NameTables tables{types ? &set.type_names : nullptr,
                                instances ? &set.instance_ids : nullptr};
        if (const auto scenes = r.childSequence(doc, "", "scenes")) {
          for (std::size_t s = 0; s < scenes->size(); ++s) {
            const std::string path = indexKeyPath("scenes", s);
            auto tree = readTree(r, (*scenes)[s], path, tables);
            if (!tree) continue;
            bool duplicate = false;
            for (const ism::IsmTree& other : set.scenes)
              duplicate = duplicate || other.scene_name == tree->scene_name;
            if (duplicate)
              r.error((*scenes)[s]["scene"], childKeyPath(path, "scene"),
                      "duplicate scene name '" + tree->scene_name + "'");
            else
              set.scenes.push_back(std::move(*tree));
          }
        }
      }
    }
  }
  if (!sink.empty()) throw ModelFileError(sink.sorted());
  return set;
}

}  // namespace

std::string sceneModelsToYaml(const ism::SceneModelSet& models) {
  std::string out;
  out += "# asr-sim scene models (docs/scene-models.md). A vote is [radius (m), objectToRefQuat,\n";
  out +=
      "# objectToRefPoseQuat, refToObjectQuat, refToObjectPoseQuat (each w x y z), trackIndex].\n";
  out += std::string("format: ") + kFormat + "\n";
  appendNameList(out, "type_names", models.type_names);
  appendNameList(out, "instance_ids", models.instance_ids);
  out += "scenes:";
  if (models.scenes.empty()) out += " []";
  out += "\n";
  for (const ism::IsmTree& tree : models.scenes) {
    if (tree.root < 0 || tree.root >= static_cast<int>(tree.isms.size()))
      throw std::invalid_argument("sceneModelsToYaml: scene '" + tree.scene_name +
                                  "' has no valid root");
    out += "  - scene: " + quoted(tree.scene_name) + "\n";
    out += "    root: " + quoted(tree.isms[tree.root].name) + "\n";
    out += "    isms:\n";
    for (const ism::Ism& ism : tree.isms) {
      out += "      - name: " + quoted(ism.name) + "\n";
      out += "        expected_max_weight: ";
      appendDouble(out, ism.expected_max_weight);
      out += "\n        reference: " + std::to_string(ism.reference_member) + "\n";
      out += "        members:\n";
      for (const ism::IsmMember& m : ism.members) {
        if (m.isChildIsm()) {
          if (m.child_ism >= static_cast<int>(tree.isms.size()))
            throw std::invalid_argument("sceneModelsToYaml: ISM '" + ism.name +
                                        "' has a child index out of range");
          out += "          - child: " + quoted(tree.isms[m.child_ism].name) + "\n";
        } else {
          out +=
              "          - type: " + quoted(nameAt(models.type_names, m.object.type, "type", ism)) +
              "\n";
          out += "            instance: " +
                 quoted(nameAt(models.instance_ids, m.object.instance, "instance", ism)) + "\n";
        }
        if (m.vote_begin < 0 || m.vote_count < 0 ||
            m.vote_begin + m.vote_count > static_cast<int>(ism.votes.size()))
          throw std::invalid_argument("sceneModelsToYaml: ISM '" + ism.name +
                                      "' has a member with votes out of range");
        out += "            votes:";
        if (m.vote_count == 0) out += " []";
        out += "\n";
        for (int v = m.vote_begin; v < m.vote_begin + m.vote_count; ++v) {
          const ism::Vote& vote = ism.votes[v];
          out += "              - [";
          appendDouble(out, vote.radius);
          appendQuat(out, vote.objectToRefQuat);
          appendQuat(out, vote.objectToRefPoseQuat);
          appendQuat(out, vote.refToObjectQuat);
          appendQuat(out, vote.refToObjectPoseQuat);
          out += ", " + std::to_string(vote.trackIndex) + "]\n";
        }
      }
    }
  }
  return out;
}

void writeSceneModels(const ism::SceneModelSet& models, const std::string& path) {
  writeFileAtomically(path, sceneModelsToYaml(models));
}

ism::SceneModelSet sceneModelsFromYaml(const std::string& yaml_text,
                                       const std::string& path_for_messages) {
  DiagnosticSink sink(path_for_messages);
  return readModels(parseYamlDocument(yaml_text, kModelFile, sink), sink);
}

ism::SceneModelSet readSceneModels(const std::string& path) {
  DiagnosticSink sink(path);
  return readModels(loadYamlDocument(path, kModelFile, sink), sink);
}

}  // namespace asr::sim
