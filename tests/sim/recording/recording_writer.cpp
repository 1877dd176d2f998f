#include "tests/sim/recording/recording_writer.h"

#include <gtest/gtest.h>
#include <sqlite3.h>

#include <cstdio>
#include <map>

namespace asr::testing {
namespace {

void exec(sqlite3* db, const std::string& sql) {
  char* error = nullptr;
  if (sqlite3_exec(db, sql.c_str(), nullptr, nullptr, &error) != SQLITE_OK) {
    ADD_FAILURE() << sql << ": " << (error ? error : "?");
    sqlite3_free(error);
  }
}

std::string quoted(const std::string& s) { return "'" + s + "'"; }

std::string real(double v) {
  char buf[64];
  std::snprintf(buf, sizeof buf, "%.17g", v);
  const std::string s = buf;
  return s == "nan" || s == "-nan" ? "NULL" : s;  // sqlite has no NaN literal: NULL reads as NaN
}

}  // namespace

void writeRecording(const std::string& path, const std::vector<RecordedPattern>& patterns) {
  std::remove(path.c_str());
  sqlite3* db = nullptr;
  ASSERT_EQ(sqlite3_open(path.c_str(), &db), SQLITE_OK);
  exec(db, "CREATE TABLE recorded_patterns (id INTEGER PRIMARY KEY, name TEXT UNIQUE)");
  exec(db, "CREATE TABLE recorded_sets (id INTEGER PRIMARY KEY, patternId INTEGER)");
  exec(db,
       "CREATE TABLE recorded_objects (id INTEGER PRIMARY KEY, type TEXT, observedId TEXT, "
       "resourcePath TEXT)");
  exec(db,
       "CREATE TABLE recorded_poses (id INTEGER PRIMARY KEY, objectId INTEGER, setId INTEGER, "
       "px FLOAT, py FLOAT, pz FLOAT, qw FLOAT, qx FLOAT, qy FLOAT, qz FLOAT)");
  std::map<std::pair<std::string, std::string>, int> objects;
  int set_id = 0, pose_id = 0;
  for (std::size_t p = 0; p < patterns.size(); ++p) {
    exec(db, "INSERT INTO recorded_patterns VALUES (" + std::to_string(p + 1) + ", " +
                 quoted(patterns[p].name) + ")");
    for (const auto& set : patterns[p].sets) {
      exec(db, "INSERT INTO recorded_sets VALUES (" + std::to_string(++set_id) + ", " +
                   std::to_string(p + 1) + ")");
      for (const RecordedPose& pose : set) {
        auto [it, added] =
            objects.emplace(std::pair{pose.type, pose.id}, static_cast<int>(objects.size()) + 1);
        if (added)
          exec(db, "INSERT INTO recorded_objects VALUES (" + std::to_string(it->second) + ", " +
                       quoted(pose.type) + ", " + quoted(pose.id) + ", '')");
        const Eigen::Vector3d& x = pose.position;
        const Eigen::Quaterniond& q = pose.orientation;
        exec(db, "INSERT INTO recorded_poses VALUES (" + std::to_string(++pose_id) + ", " +
                     std::to_string(it->second) + ", " + std::to_string(set_id) + ", " +
                     real(x.x()) + ", " + real(x.y()) + ", " + real(x.z()) + ", " + real(q.w()) +
                     ", " + real(q.x()) + ", " + real(q.y()) + ", " + real(q.z()) + ")");
      }
    }
  }
  ASSERT_EQ(sqlite3_close(db), SQLITE_OK);
}

Eigen::Quaterniond minusYUp(double yaw) {
  // Rx(-90 deg) turns y to -z.
  const Eigen::Quaterniond y_down(Eigen::AngleAxisd(-M_PI / 2, Eigen::Vector3d::UnitX()));
  return Eigen::Quaterniond(Eigen::AngleAxisd(yaw, Eigen::Vector3d::UnitZ())) * y_down;
}

}  // namespace asr::testing
