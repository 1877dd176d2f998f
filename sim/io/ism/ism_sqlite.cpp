#include "sim/io/ism/ism_sqlite.h"

#include <sqlite3.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <map>
#include <memory>
#include <optional>
#include <queue>

namespace asr::sim {
namespace {

constexpr double kUnitTolerance = 1e-3;
// A reference self-vote: radius 0 (combinatorial trainer) or 1e-7 (heuristic trainer).
constexpr double kReferenceRadius = 1e-5;
constexpr double kIdentityTolerance = 1e-5;

// Closes a connection; sqlite3_close accepts null.
struct ConnectionCloser {
  void operator()(sqlite3* db) const { sqlite3_close(db); }
};
using Connection = std::unique_ptr<sqlite3, ConnectionCloser>;

// An open read-only database. The connection is owned from the moment sqlite3_open_v2 returns,
// so a constructor that throws (a foreign or corrupt file) still closes it.
class Database {
 public:
  explicit Database(const std::string& path) : path_(path) {
    if (!std::filesystem::is_regular_file(path))
      fail("file does not exist or is not a regular file");
    sqlite3* opened = nullptr;
    const int status = sqlite3_open_v2(path.c_str(), &opened, SQLITE_OPEN_READONLY, nullptr);
    db_.reset(opened);
    if (status != SQLITE_OK)
      fail("cannot open: " + std::string(db_ ? sqlite3_errmsg(db_.get()) : "out of memory"));
    // a text file opens fine; the first statement reveals it (SQLITE_NOTADB)
    std::string check;
    forEachRow("PRAGMA quick_check", [&](sqlite3_stmt* s) {
      if (check.empty()) check = text(s, 0);
    });
    if (check != "ok") fail("database is corrupt (quick_check: " + check + ")");
  }
  Database(const Database&) = delete;
  Database& operator=(const Database&) = delete;

  [[noreturn]] void fail(const std::string& what) const {
    throw RecordingError("ASR recording '" + path_ + "': " + what);
  }

  [[noreturn]] void failRow(const std::string& table, long long id, const std::string& what) const {
    fail("table " + table + ", row id " + std::to_string(id) + ": " + what);
  }

  void requireTables(const std::vector<std::string>& tables) {
    for (const std::string& t : tables) {
      bool found = false;
      forEachRow("SELECT 1 FROM sqlite_master WHERE type = 'table' AND name = '" + t + "'",
                 [&](sqlite3_stmt*) { found = true; });
      if (!found) fail("missing table " + t);
    }
  }

  template <typename F>
  void forEachRow(const std::string& sql, F&& row) {
    sqlite3_stmt* stmt = nullptr;
    if (sqlite3_prepare_v2(db_.get(), sql.c_str(), -1, &stmt, nullptr) != SQLITE_OK) {
      const std::string msg = sqlite3_errmsg(db_.get());
      sqlite3_finalize(stmt);
      fail("query failed (" + msg + "): " + sql);
    }
    int rc = SQLITE_ROW;
    try {
      while ((rc = sqlite3_step(stmt)) == SQLITE_ROW) row(stmt);
    } catch (...) {
      sqlite3_finalize(stmt);
      throw;
    }
    const std::string msg = sqlite3_errmsg(db_.get());
    sqlite3_finalize(stmt);
    if (rc != SQLITE_DONE) fail("query failed (" + msg + "): " + sql);
  }

  static std::string text(sqlite3_stmt* s, int col) {
    const unsigned char* t = sqlite3_column_text(s, col);
    return t ? reinterpret_cast<const char*>(t) : "";
  }

  // A column as a double; SQL NULL gives NaN so that the row checks reject it.
  static double real(sqlite3_stmt* s, int col) {
    return sqlite3_column_type(s, col) == SQLITE_NULL ? std::nan("")
                                                      : sqlite3_column_double(s, col);
  }

 private:
  std::string path_;
  Connection db_;
};

// Columns col..col+3 as a quaternion (w, x, y, z), normalised; RecordingError unless finite and
// of unit norm within kUnitTolerance.
Eigen::Quaterniond readQuaternion(const Database& db, sqlite3_stmt* s, int col,
                                  const std::string& table, long long id, const std::string& name) {
  const Eigen::Quaterniond q(Database::real(s, col), Database::real(s, col + 1),
                             Database::real(s, col + 2), Database::real(s, col + 3));
  if (!q.coeffs().allFinite()) db.failRow(table, id, name + " is not a finite quaternion");
  if (std::abs(q.norm() - 1.0) > kUnitTolerance) {
    db.failRow(table, id, name + " has norm " + std::to_string(q.norm()) + ", not 1");
  }
  return q.normalized();
}

struct VoteRow {
  int pattern = -1;
  int voter = -1;  // model_objects.id
  std::string observed_id;
  ism::Vote vote;
};

struct MemberRows {
  std::string type;
  std::string observed_id;
  std::vector<ism::Vote> votes;
};

bool isReferenceVote(const ism::Vote& v) {
  const Eigen::Vector4d c = v.objectToRefPoseQuat.coeffs();
  const bool identity = (std::abs(c[3]) > 1.0 - kIdentityTolerance) &&
                        (c.head<3>().array().abs() < kIdentityTolerance).all();
  return v.radius < kReferenceRadius && identity;
}

}  // namespace

ism::SceneModelSet loadIsmModels(const std::string& sqlite_path, const std::string& only_scene) {
  Database db(sqlite_path);
  db.requireTables({"model_patterns", "model_objects", "model_votes"});

  // ISMs and voter types by row id
  std::map<int, std::string> pattern_name;
  std::map<int, double> pattern_weight;
  std::map<std::string, int> pattern_by_name;
  db.forEachRow("SELECT id, name, expectedMaxWeight FROM model_patterns ORDER BY id",
                [&](sqlite3_stmt* s) {
                  const int id = sqlite3_column_int(s, 0);
                  const std::string name = Database::text(s, 1);
                  const double w = Database::real(s, 2);
                  if (name.empty()) db.failRow("model_patterns", id, "empty name");
                  if (!(w > 0)) db.failRow("model_patterns", id, "expectedMaxWeight must be > 0");
                  pattern_name[id] = name;
                  pattern_weight[id] = w;
                  pattern_by_name[name] = id;
                });
  std::map<int, std::string> object_type;
  db.forEachRow("SELECT id, type FROM model_objects", [&](sqlite3_stmt* s) {
    object_type[sqlite3_column_int(s, 0)] = Database::text(s, 1);
  });

  // the members of every ISM in order of their first vote row, with their votes by row id
  std::map<int, std::vector<MemberRows>> members_of;
  db.forEachRow(
      "SELECT id, patternId, objectId, observedId, radius, qw, qx, qy, qz, qw2, qx2, qy2, qz2, "
      "qpw, qpx, qpy, qpz, qpw2, qpx2, qpy2, qpz2, trackIndex FROM model_votes ORDER BY id",
      [&](sqlite3_stmt* s) {
        const long long id = sqlite3_column_int64(s, 0);
        const int pattern = sqlite3_column_int(s, 1);
        const int object = sqlite3_column_int(s, 2);
        if (!pattern_name.count(pattern))
          db.failRow("model_votes", id, "unknown patternId " + std::to_string(pattern));
        if (!object_type.count(object))
          db.failRow("model_votes", id, "unknown objectId " + std::to_string(object));
        ism::Vote v;
        v.radius = Database::real(s, 4);
        if (!std::isfinite(v.radius) || v.radius < 0)
          db.failRow("model_votes", id, "radius is not a finite number >= 0");
        v.objectToRefQuat = readQuaternion(db, s, 5, "model_votes", id, "qw..qz");
        v.objectToRefPoseQuat = readQuaternion(db, s, 9, "model_votes", id, "qw2..qz2");
        v.refToObjectQuat = readQuaternion(db, s, 13, "model_votes", id, "qpw..qpz");
        v.refToObjectPoseQuat = readQuaternion(db, s, 17, "model_votes", id, "qpw2..qpz2");
        v.trackIndex = sqlite3_column_int(s, 21);
        const std::string type = object_type[object];
        const std::string observed = Database::text(s, 3);
        std::vector<MemberRows>& members = members_of[pattern];
        auto it = std::find_if(members.begin(), members.end(), [&](const MemberRows& m) {
          return m.type == type && m.observed_id == observed;
        });
        if (it == members.end()) {
          members.push_back(MemberRows{type, observed, {}});
          it = members.end() - 1;
        }
        it->votes.push_back(v);
      });

  // parent links: a member whose type names an ISM is that ISM as a child
  std::map<int, int> parent_of;
  for (const auto& [pattern, members] : members_of) {
    for (const MemberRows& m : members) {
      const auto child = pattern_by_name.find(m.type);
      if (child == pattern_by_name.end()) continue;
      if (child->second == pattern) db.fail("ISM '" + m.type + "' votes in itself (model_votes)");
      const auto [it, added] = parent_of.emplace(child->second, pattern);
      if (!added && it->second != pattern) {
        db.fail("ISM '" + m.type + "' is a member of both '" + pattern_name[it->second] +
                "' and '" + pattern_name[pattern] + "' (model_votes)");
      }
    }
  }
  std::vector<int> roots;
  std::string available;
  for (const auto& [id, name] : pattern_name) {
    if (parent_of.count(id)) continue;
    roots.push_back(id);
    available += (available.empty() ? "" : ", ") + name;
  }
  if (!only_scene.empty()) {
    const auto it = pattern_by_name.find(only_scene);
    if (it == pattern_by_name.end() || parent_of.count(it->second)) {
      db.fail("no scene '" + only_scene + "' among the model trees (available: " + available + ")");
    }
    roots = {it->second};
  }

  ism::SceneModelSet out;
  for (const int root : roots) {
    ism::IsmTree tree;
    tree.scene_name = pattern_name[root];
    tree.root = 0;
    std::map<int, int> index_of;  // pattern id -> index in tree.isms
    std::queue<int> todo;
    todo.push(root);
    index_of[root] = 0;
    std::vector<int> order;
    while (!todo.empty()) {
      const int p = todo.front();
      todo.pop();
      order.push_back(p);
      for (const MemberRows& m : members_of[p]) {
        const auto child = pattern_by_name.find(m.type);
        if (child == pattern_by_name.end()) continue;
        if (index_of.count(child->second))
          db.fail("ISM tree of '" + tree.scene_name + "' has a cycle");
        index_of[child->second] = static_cast<int>(index_of.size());
        todo.push(child->second);
      }
    }
    tree.isms.resize(order.size());
    for (int i = 0; i < static_cast<int>(order.size()); ++i) {
      const int p = order[i];
      ism::Ism& ism = tree.isms[i];
      ism.name = pattern_name[p];
      ism.expected_max_weight = pattern_weight[p];
      ism.parent = parent_of.count(p) ? index_of[parent_of[p]] : -1;
      ism.height = ism.parent < 0 ? 0 : tree.isms[ism.parent].height + 1;
      tree.max_height = std::max(tree.max_height, ism.height);
      if (members_of[p].empty()) db.fail("ISM '" + ism.name + "' has no votes in model_votes");
      for (const MemberRows& m : members_of[p]) {
        ism::IsmMember member;
        const auto child = pattern_by_name.find(m.type);
        if (child != pattern_by_name.end()) {
          member.child_ism = index_of[child->second];
          ism.children.push_back(member.child_ism);
        } else {
          member.object = {ism::internName(out.type_names, m.type),
                           ism::internName(out.instance_ids, m.observed_id)};
        }
        member.vote_begin = static_cast<int>(ism.votes.size());
        member.vote_count = static_cast<int>(m.votes.size());
        ism.votes.insert(ism.votes.end(), m.votes.begin(), m.votes.end());
        if (ism.reference_member < 0 &&
            std::all_of(m.votes.begin(), m.votes.end(), isReferenceVote)) {
          ism.reference_member = static_cast<int>(ism.members.size());
        }
        ism.members.push_back(member);
      }
      if (ism.reference_member < 0) {
        db.fail("ISM '" + ism.name +
                "' has no reference member (no member whose votes all have radius 0 "
                "and identity qw2..qz2)");
      }
    }
    out.scenes.push_back(std::move(tree));
  }
  return out;
}

std::vector<ism::Demonstration> loadRecordings(const std::string& sqlite_path,
                                               std::vector<std::string>& type_names,
                                               std::vector<std::string>& instance_ids) {
  Database db(sqlite_path);
  db.requireTables({"recorded_patterns", "recorded_sets", "recorded_objects", "recorded_poses"});

  std::vector<std::pair<int, std::string>> scenes;
  db.forEachRow("SELECT id, name FROM recorded_patterns ORDER BY id", [&](sqlite3_stmt* s) {
    scenes.emplace_back(sqlite3_column_int(s, 0), Database::text(s, 1));
  });

  std::vector<ism::Demonstration> out;
  for (const auto& [scene_id, scene_name] : scenes) {
    ism::Demonstration demo;
    demo.scene_name = scene_name;

    // the poses of the scene's sets in set order; a new set id starts a new time step
    std::map<std::pair<int, int>, int> track_of;            // (type, instance) -> track index
    std::vector<std::vector<std::pair<int, Pose3>>> steps;  // per time step: (track, pose)
    int current_set = -1;
    db.forEachRow(
        "SELECT p.id, p.setId, o.type, o.observedId, p.px, p.py, p.pz, p.qw, p.qx, p.qy, p.qz "
        "FROM recorded_sets s JOIN recorded_poses p ON p.setId = s.id "
        "JOIN recorded_objects o ON o.id = p.objectId WHERE s.patternId = " +
            std::to_string(scene_id) + " ORDER BY s.id, p.id",
        [&](sqlite3_stmt* s) {
          const long long id = sqlite3_column_int64(s, 0);
          const int set = sqlite3_column_int(s, 1);
          const Eigen::Vector3d p(Database::real(s, 4), Database::real(s, 5), Database::real(s, 6));
          if (!p.allFinite()) db.failRow("recorded_poses", id, "position is not finite");
          const Eigen::Quaterniond q = readQuaternion(db, s, 7, "recorded_poses", id, "qw..qz");
          const std::pair<int, int> key{ism::internName(type_names, Database::text(s, 2)),
                                        ism::internName(instance_ids, Database::text(s, 3))};
          if (set != current_set) {
            steps.emplace_back();
            current_set = set;
          }
          const auto [it, added] = track_of.emplace(key, static_cast<int>(track_of.size()));
          for (const auto& [track, pose] : steps.back()) {
            if (track == it->second) {
              db.failRow("recorded_poses", id,
                         "a second pose of the same object in set " + std::to_string(set));
            }
          }
          steps.back().emplace_back(it->second, makePose(p, q));
        });

    demo.tracks.resize(track_of.size());
    for (const auto& [key, track] : track_of) {
      demo.tracks[track].type = key.first;
      demo.tracks[track].instance = key.second;
      demo.tracks[track].poses.assign(steps.size(), std::nullopt);
    }
    for (int t = 0; t < static_cast<int>(steps.size()); ++t) {
      for (const auto& [track, pose] : steps[t]) demo.tracks[track].poses[t] = pose;
    }
    out.push_back(std::move(demo));
  }
  return out;
}

}  // namespace asr::sim
