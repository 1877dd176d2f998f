#include "sim/io/ism/ism_model_file.h"

#include <cerrno>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <sstream>
#include <stdexcept>

#include <yaml-cpp/yaml.h>

#include "sim/io/atomic_file.h"
#include "sim/io/yaml/yaml_diagnostics.h"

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

class Reader {
 public:
  explicit Reader(std::string file) : file_(std::move(file)) {}

  [[noreturn]] void fail(const YAML::Node& at, const std::string& key_path,
                         const std::string& message) const {
    const YAML::Mark mark = at.Mark();
    Diagnostic d{file_, mark.is_null() ? 0 : mark.line + 1, mark.is_null() ? 0 : mark.column + 1,
                 key_path, message};
    throw ModelFileError(d.str());
  }

  YAML::Node child(const YAML::Node& map, const std::string& path, const std::string& key) const {
    if (!map.IsMap()) fail(map, path, "expected a mapping");
    const YAML::Node node = map[key];
    if (!node) fail(map, path, "missing key '" + key + "'");
    return node;
  }

  void checkKeys(const YAML::Node& map, const std::string& path,
                 const std::vector<std::string>& allowed) const {
    if (!map.IsMap()) fail(map, path, "expected a mapping");
    for (const auto& kv : map) {
      const std::string key = kv.first.Scalar();
      bool known = false;
      for (const std::string& a : allowed) known = known || a == key;
      if (!known)
        fail(kv.first, childKeyPath(path, key),
             "unknown key '" + key + "'" + didYouMean(key, allowed));
    }
  }

  std::string string(const YAML::Node& node, const std::string& path) const {
    if (!node.IsScalar()) fail(node, path, "expected a string");
    return node.Scalar();
  }

  YAML::Node sequence(const YAML::Node& node, const std::string& path) const {
    if (!node.IsSequence()) fail(node, path, "expected a sequence");
    return node;
  }

  double number(const YAML::Node& node, const std::string& path) const {
    if (!node.IsScalar()) fail(node, path, "expected a number");
    const std::string& s = node.Scalar();
    char* end = nullptr;
    errno = 0;
    const double v = std::strtod(s.c_str(), &end);
    if (s.empty() || *end != '\0' || errno == ERANGE || !std::isfinite(v))
      fail(node, path, "'" + s + "' is not a finite number");
    return v;
  }

  long long integer(const YAML::Node& node, const std::string& path) const {
    if (!node.IsScalar()) fail(node, path, "expected an integer");
    const std::string& s = node.Scalar();
    char* end = nullptr;
    errno = 0;
    const long long v = std::strtoll(s.c_str(), &end, 10);
    if (s.empty() || *end != '\0' || errno == ERANGE || v < 0 || v > 2147483647LL)
      fail(node, path, "'" + s + "' is not an integer in [0, 2^31)");
    return v;
  }

 private:
  std::string file_;
};

std::vector<std::string> readNameTable(const Reader& r, const YAML::Node& root,
                                       const std::string& key) {
  const YAML::Node list = r.sequence(r.child(root, "", key), key);
  std::vector<std::string> names;
  for (std::size_t i = 0; i < list.size(); ++i) {
    const std::string path = indexKeyPath(key, i);
    const std::string name = r.string(list[i], path);
    if (ism::findName(names, name) >= 0) r.fail(list[i], path, "duplicate name '" + name + "'");
    names.push_back(name);
  }
  return names;
}

ism::Vote readVote(const Reader& r, const YAML::Node& node, const std::string& path) {
  r.sequence(node, path);
  if (node.size() != kVoteFields)
    r.fail(node, path,
           "a vote has " + std::to_string(kVoteFields) +
               " entries (radius, 4 quaternions w x y z, track index), this one " +
               std::to_string(node.size()));
  double v[kVoteFields - 1];
  for (std::size_t i = 0; i + 1 < kVoteFields; ++i) v[i] = r.number(node[i], indexKeyPath(path, i));
  if (v[0] < 0.0) r.fail(node[0], indexKeyPath(path, 0), "the radius must be >= 0");
  ism::Vote vote;
  vote.radius = v[0];
  vote.objectToRefQuat = Eigen::Quaterniond(v[1], v[2], v[3], v[4]);
  vote.objectToRefPoseQuat = Eigen::Quaterniond(v[5], v[6], v[7], v[8]);
  vote.refToObjectQuat = Eigen::Quaterniond(v[9], v[10], v[11], v[12]);
  vote.refToObjectPoseQuat = Eigen::Quaterniond(v[13], v[14], v[15], v[16]);
  for (int q = 0; q < 4; ++q) {
    const double norm =
        Eigen::Vector4d(v[1 + 4 * q], v[2 + 4 * q], v[3 + 4 * q], v[4 + 4 * q]).norm();
    if (std::abs(norm - 1.0) > 1e-6)
      r.fail(node[1 + 4 * q], indexKeyPath(path, 1 + 4 * q),
             "quaternion " + std::to_string(q + 1) + " is not of unit norm (" +
                 std::to_string(norm) + ")");
  }
  vote.trackIndex =
      static_cast<int>(r.integer(node[kVoteFields - 1], indexKeyPath(path, kVoteFields - 1)));
  return vote;
}

// The child ISM names of the members, resolved once all ISM names of the tree are known.
struct PendingChild {
  int ism = -1, member = -1;
  std::string name;
  YAML::Node node;
  std::string path;
};

ism::Ism readIsm(const Reader& r, const YAML::Node& node, const std::string& path,
                 const ism::SceneModelSet& set, int ism_index, std::vector<PendingChild>& pending) {
  r.checkKeys(node, path, {"name", "expected_max_weight", "reference", "members"});
  ism::Ism ism;
  ism.name = r.string(r.child(node, path, "name"), childKeyPath(path, "name"));
  const YAML::Node w = r.child(node, path, "expected_max_weight");
  ism.expected_max_weight = r.number(w, childKeyPath(path, "expected_max_weight"));
  if (!(ism.expected_max_weight > 0.0))
    r.fail(w, childKeyPath(path, "expected_max_weight"), "must be > 0");
  const std::string members_path = childKeyPath(path, "members");
  const YAML::Node members = r.sequence(r.child(node, path, "members"), members_path);
  if (members.size() == 0) r.fail(members, members_path, "an ISM needs at least one member");
  for (std::size_t m = 0; m < members.size(); ++m) {
    const std::string mpath = indexKeyPath(members_path, m);
    const YAML::Node mn = members[m];
    r.checkKeys(mn, mpath, {"type", "instance", "child", "votes"});
    ism::IsmMember member;
    if (mn["child"]) {
      if (mn["type"] || mn["instance"])
        r.fail(mn, mpath, "a member is either an object (type, instance) or a child ISM, not both");
      pending.push_back({ism_index, static_cast<int>(m),
                         r.string(mn["child"], childKeyPath(mpath, "child")), mn["child"],
                         childKeyPath(mpath, "child")});
    } else {
      const YAML::Node type = r.child(mn, mpath, "type");
      const YAML::Node instance = r.child(mn, mpath, "instance");
      const std::string type_name = r.string(type, childKeyPath(mpath, "type"));
      const std::string instance_id = r.string(instance, childKeyPath(mpath, "instance"));
      member.object.type = ism::findName(set.type_names, type_name);
      member.object.instance = ism::findName(set.instance_ids, instance_id);
      if (member.object.type < 0)
        r.fail(type, childKeyPath(mpath, "type"), "type '" + type_name + "' is not in type_names");
      if (member.object.instance < 0)
        r.fail(instance, childKeyPath(mpath, "instance"),
               "instance '" + instance_id + "' is not in instance_ids");
    }
    const std::string vpath = childKeyPath(mpath, "votes");
    const YAML::Node votes = r.sequence(r.child(mn, mpath, "votes"), vpath);
    if (votes.size() == 0) r.fail(votes, vpath, "a member needs at least one vote");
    member.vote_begin = static_cast<int>(ism.votes.size());
    for (std::size_t v = 0; v < votes.size(); ++v)
      ism.votes.push_back(readVote(r, votes[v], indexKeyPath(vpath, v)));
    member.vote_count = static_cast<int>(votes.size());
    ism.members.push_back(member);
  }
  const YAML::Node ref = r.child(node, path, "reference");
  const long long reference = r.integer(ref, childKeyPath(path, "reference"));
  if (reference >= static_cast<long long>(ism.members.size()))
    r.fail(ref, childKeyPath(path, "reference"),
           "member index " + std::to_string(reference) + " out of range (" +
               std::to_string(ism.members.size()) + " members)");
  ism.reference_member = static_cast<int>(reference);
  return ism;
}

ism::IsmTree readTree(const Reader& r, const YAML::Node& node, const std::string& path,
                      const ism::SceneModelSet& set) {
  r.checkKeys(node, path, {"scene", "root", "isms"});
  ism::IsmTree tree;
  tree.scene_name = r.string(r.child(node, path, "scene"), childKeyPath(path, "scene"));
  const std::string isms_path = childKeyPath(path, "isms");
  const YAML::Node isms = r.sequence(r.child(node, path, "isms"), isms_path);
  if (isms.size() == 0) r.fail(isms, isms_path, "a scene needs at least one ISM");
  std::vector<PendingChild> pending;
  std::vector<std::string> names;
  for (std::size_t i = 0; i < isms.size(); ++i) {
    const std::string ipath = indexKeyPath(isms_path, i);
    tree.isms.push_back(readIsm(r, isms[i], ipath, set, static_cast<int>(i), pending));
    if (ism::findName(names, tree.isms.back().name) >= 0)
      r.fail(isms[i]["name"], childKeyPath(ipath, "name"),
             "duplicate ISM name '" + tree.isms.back().name + "'");
    names.push_back(tree.isms.back().name);
  }
  const YAML::Node root = r.child(node, path, "root");
  const std::string root_name = r.string(root, childKeyPath(path, "root"));
  tree.root = ism::findName(names, root_name);
  if (tree.root < 0) r.fail(root, childKeyPath(path, "root"), "no ISM named '" + root_name + "'");

  for (const PendingChild& p : pending) {
    const int child = ism::findName(names, p.name);
    if (child < 0) r.fail(p.node, p.path, "no ISM named '" + p.name + "' in this scene");
    if (child == tree.root) r.fail(p.node, p.path, "the root ISM cannot be a child");
    if (tree.isms[child].parent >= 0)
      r.fail(p.node, p.path, "ISM '" + p.name + "' is a child of two members");
    tree.isms[child].parent = p.ism;
    tree.isms[p.ism].members[p.member].child_ism = child;
  }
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
    if (!reached[i])
      r.fail(isms[i], indexKeyPath(isms_path, i),
             "ISM '" + tree.isms[i].name + "' is not below the root '" + root_name + "'");
  return tree;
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
  const Reader r(path_for_messages);
  YAML::Node doc;
  try {
    doc = YAML::Load(yaml_text);
  } catch (const YAML::ParserException& e) {
    Diagnostic d{path_for_messages, e.mark.line + 1, e.mark.column + 1, "", e.msg};
    throw ModelFileError(d.str());
  }
  if (!doc.IsMap())
    r.fail(doc, "", "expected a mapping with the keys format, type_names, instance_ids, scenes");
  r.checkKeys(doc, "", {"format", "type_names", "instance_ids", "scenes"});
  const YAML::Node format = r.child(doc, "", "format");
  if (r.string(format, "format") != kFormat)
    r.fail(format, "format",
           "unsupported format '" + format.Scalar() + "', expected '" + kFormat + "'");

  ism::SceneModelSet set;
  set.type_names = readNameTable(r, doc, "type_names");
  set.instance_ids = readNameTable(r, doc, "instance_ids");
  const YAML::Node scenes = r.sequence(r.child(doc, "", "scenes"), "scenes");
  for (std::size_t s = 0; s < scenes.size(); ++s) {
    const std::string path = indexKeyPath("scenes", s);
    ism::IsmTree tree = readTree(r, scenes[s], path, set);
    for (const ism::IsmTree& other : set.scenes)
      if (other.scene_name == tree.scene_name)
        r.fail(scenes[s]["scene"], childKeyPath(path, "scene"),
               "duplicate scene name '" + tree.scene_name + "'");
    set.scenes.push_back(std::move(tree));
  }
  return set;
}

ism::SceneModelSet readSceneModels(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw ModelFileError(path + ": cannot open the model file");
  std::stringstream buffer;
  buffer << in.rdbuf();
  if (in.bad()) throw ModelFileError(path + ": cannot read the model file");
  return sceneModelsFromYaml(buffer.str(), path);
}

}  // namespace asr::sim
