// `scenarioFromRecording` on small recordings the tests write (recording_writer.h): scenes from
// the patterns, types from the types file or a default box, the world inferred from where the
// objects stand, constellations at one set with a start from which an object is detected.
#include "sim/recording/scenario_from_recording.h"

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>

#include "core/geometry/angles.h"
#include "core/robot/kinematics.h"
#include "sim/detection/object_detector.h"
#include "sim/io/scenario/scenario_loader.h"
#include "sim/robot/run_world.h"
#include "sim/scenario_checks.h"
#include "tests/sim/recording/recording_writer.h"

namespace asr::sim {
namespace {

using testing::minusYUp;
using testing::RecordedPattern;
using testing::RecordedPose;

// Mug: origin inside, -y up, 2 cm above its base (the +y face). Disc: a plate 5 mm above its base.
const char* kTypes = R"(object_types:
  - name: Mug
    box: {min: [-0.04, -0.08, -0.04], max: [0.04, 0.02, 0.04]}
    lines_of_sight: [[0.7071068, -0.7071068, 0], [-0.7071068, -0.7071068, 0],
                     [0, -0.7071068, 0.7071068], [0, -0.7071068, -0.7071068]]
  - name: Disc
    box: {min: [-0.1, -0.01, -0.1], max: [0.1, 0.005, 0.1]}
)";

class FromRecording : public ::testing::Test {
 protected:
  std::filesystem::path dir =
      std::filesystem::temp_directory_path() /
      ("asr_from_rec_" +
       std::string(::testing::UnitTest::GetInstance()->current_test_info()->name()));
  void SetUp() override {
    std::filesystem::remove_all(dir);
    std::filesystem::create_directories(dir);
    std::ofstream(dir / "types.yaml") << kTypes;
  }
  void TearDown() override { std::filesystem::remove_all(dir); }

  FromRecordingOptions options(const std::vector<RecordedPattern>& patterns) {
    FromRecordingOptions o;
    o.recording = (dir / "rec.sqlite").string();
    testing::writeRecording(o.recording, patterns);
    o.types_file = (dir / "types.yaml").string();
    o.output = (dir / "out.yaml").string();
    o.command = "asr scenario from-recording rec.sqlite -o out.yaml";
    return o;
  }

  Scenario generate(const FromRecordingOptions& o, std::vector<std::string>* warnings = nullptr) {
    MeshLibrary meshes;
    const FromRecordingResult r = scenarioFromRecording(o, meshes);
    if (warnings) *warnings = r.warnings;
    return loadScenarioFromString(r.yaml, o.output);
  }
};

// Two sets of a breakfast on a table 0.75 m high: mugs (origin 2 cm above the base) and a disc.
RecordedPattern breakfast() {
  RecordedPattern p{"breakfast", {}};
  for (double dx : {0.0, 0.05})
    p.sets.push_back({{"Mug", "1", {dx, 0, 0.77}, minusYUp(0.3)},
                      {"Mug", "2", {0.3 + dx, 0.1, 0.77}, minusYUp()},
                      {"Disc", "1", {0.15, -0.2, 0.755}, minusYUp()}});
  return p;
}

// One place with two levels: a mug on a board at 0.5 m and a mug and a disc on one at 0.9 m.
RecordedPattern cupboard() {
  return {"cupboard",
          {{{"Mug", "1", {3.0, 2.0, 0.52}, minusYUp()},
            {"Mug", "2", {3.2, 2.0, 0.92}, minusYUp()},
            {"Disc", "1", {3.05, 2.05, 0.905}, minusYUp()}}}};
}

// Whether the detector finds an object of constellation `c` from its start.
bool startSeesAnObject(const Scenario& s, const Constellation& c) {
  MeshLibrary meshes;
  const auto world = buildRunWorld(s, c, meshes);
  const ObjectDetector detector(s, c, *world->collision, meshes);
  const RobotStart& r = c.robot_start;
  std::vector<std::string> types;
  for (const auto& t : s.object_types) types.push_back(t.name);
  return !detector
              .visibleObjects(cameraPoses(s.robot.mount, {r.x, r.y, r.heading, r.pan, r.tilt}),
                              types)
              .empty();
}

TEST_F(FromRecording, ATableUnderABreakfastAndTheLastSetPlaced) {
  const FromRecordingOptions o = options({breakfast()});
  std::vector<std::string> warnings;
  const Scenario s = generate(o, &warnings);
  EXPECT_TRUE(warnings.empty());  // a z-up recording: not turned
  MeshLibrary meshes;
  EXPECT_TRUE(checkScenarioGeometry(s, meshes).empty());
  ASSERT_EQ(s.scenes.size(), 1u);
  EXPECT_EQ(s.scenes[0].name, "breakfast");
  EXPECT_EQ(s.scenes[0].recording_path, o.recording);
  EXPECT_EQ(s.scenes[0].recording_pattern, "breakfast");
  ASSERT_EQ(s.world.furniture.size(), 1u);
  const Furniture& table = s.world.furniture[0];
  EXPECT_EQ(table.kind, FurnitureKind::Table);
  // Under the lowest base (0.75: the mugs' +y faces and the disc's), not under the origins.
  EXPECT_NEAR(table.size.z(), 0.748, 1e-9);
  ASSERT_EQ(s.constellations.size(), 1u);
  const Constellation& c = s.constellations[0];
  EXPECT_EQ(c.number, 1);
  ASSERT_EQ(c.objects.size(), 3u);
  // The last set, moved as a whole into the room: relative poses and heights are kept.
  const Eigen::Vector3d mug1 = c.objects[0].X_WO.translation();
  const Eigen::Vector3d mug2 = c.objects[1].X_WO.translation();
  EXPECT_NEAR((mug2 - mug1).x(), 0.3, 1e-6);
  EXPECT_NEAR((mug2 - mug1).y(), 0.1, 1e-6);
  EXPECT_NEAR(mug1.z(), 0.77, 1e-6);
  EXPECT_TRUE(c.objects[0].X_WO.linear().isApprox(minusYUp(0.3).toRotationMatrix(), 1e-5));
  // On the table, inside the room with room for the robot around it.
  const Eigen::Vector3d t = table.X_WF.translation();
  for (const auto& p : c.objects) {
    EXPECT_LT(std::abs(p.X_WO.translation().x() - t.x()), table.size.x() / 2);
    EXPECT_LT(std::abs(p.X_WO.translation().y() - t.y()), table.size.y() / 2);
  }
  EXPECT_GE(t.x() - table.size.x() / 2, 1.0);
  EXPECT_GE(s.world.room_size.x() - (t.x() + table.size.x() / 2), 1.0);
  EXPECT_TRUE(startSeesAnObject(s, c));
  EXPECT_NE(c.description.find("breakfast at recorded set 1"), std::string::npos) << c.description;
}

TEST_F(FromRecording, StackedGroupsMakeAShelfWithABoardPerLevel) {
  const Scenario s = generate(options({cupboard()}));
  ASSERT_EQ(s.world.furniture.size(), 1u);
  const Furniture& shelf = s.world.furniture[0];
  EXPECT_EQ(shelf.kind, FurnitureKind::Shelf);
  ASSERT_EQ(shelf.shelf_levels.size(), 2u);
  EXPECT_NEAR(shelf.shelf_levels[0], 0.498, 1e-9);
  EXPECT_NEAR(shelf.shelf_levels[1], 0.898, 1e-9);
  EXPECT_GT(shelf.size.z(), 0.98);  // above the upper mug's top (0.92 + 0.08)
  // Alone, it opens towards world -y and stands with its back against the +y wall.
  const Eigen::Vector3d opening = shelf.X_WF.linear() * Eigen::Vector3d::UnitX();
  EXPECT_NEAR(opening.y(), -1.0, 1e-9);
  EXPECT_NEAR(s.world.room_size.y(), shelf.X_WF.translation().y() + shelf.size.x() / 2, 0.011);
  EXPECT_TRUE(startSeesAnObject(s, s.constellations[0]));
}

TEST_F(FromRecording, EveryPatternIsAConstellationOnItsOwnFurniture) {
  FromRecordingOptions o = options({breakfast(), cupboard()});
  const Scenario s = generate(o);
  ASSERT_EQ(s.constellations.size(), 2u);
  EXPECT_EQ(s.constellations[1].number, 2);
  EXPECT_EQ(s.constellations[1].objects.size(), 3u);
  EXPECT_EQ(s.scenes[1].name, "cupboard");
  ASSERT_EQ(s.world.furniture.size(), 2u);
  EXPECT_EQ(s.world.furniture[0].name, "table_1");
  EXPECT_EQ(s.world.furniture[1].name, "shelf_1");
  // The shelf opens towards the table (world -x from the shelf at (3, 2) to the table near 0).
  const Eigen::Vector3d opening = s.world.furniture[1].X_WF.linear() * Eigen::Vector3d::UnitX();
  EXPECT_NEAR(opening.x(), -1.0, 1e-9);
  // ... with its back against the +x wall, the table 1.5 m from the others
  const Furniture& shelf = s.world.furniture[1];
  EXPECT_NEAR(s.world.room_size.x(), shelf.X_WF.translation().x() + shelf.size.x() / 2, 0.011);
  const Furniture& table = s.world.furniture[0];
  EXPECT_NEAR(table.X_WF.translation().x() - table.size.x() / 2, 1.5, 0.011);
  for (const auto& c : s.constellations) EXPECT_TRUE(startSeesAnObject(s, c)) << c.number;

  // --scenes picks patterns by name, in the recording's order
  o.scenes = {"cupboard"};
  const Scenario only = generate(o);
  ASSERT_EQ(only.scenes.size(), 1u);
  EXPECT_EQ(only.scenes[0].name, "cupboard");
  EXPECT_EQ(only.world.furniture.size(), 1u);
}

TEST_F(FromRecording, SetPicksTheRecordedSet) {
  FromRecordingOptions o = options({breakfast()});
  o.set = 0;
  const Scenario first = generate(o);
  o.set = 1;
  const Scenario last = generate(o);
  const auto dx = [](const Scenario& s) {
    return s.constellations[0].objects[0].X_WO.translation().x() -
           s.constellations[0].objects[2].X_WO.translation().x();
  };
  EXPECT_NEAR(dx(first), -0.15, 1e-6);  // the mug at x 0, the disc at 0.15
  EXPECT_NEAR(dx(last), -0.10, 1e-6);   // the mug moved to 0.05
}

// `p` as recorded in a frame turned by `turn` about its origin (a camera's frame, as the gedeck
// recording aligned to marker_3 is: docs/recordings.md).
RecordedPattern turned(RecordedPattern p, const Eigen::Quaterniond& turn) {
  for (auto& set : p.sets) {
    for (auto& pose : set) {
      pose.position = turn * pose.position;
      pose.orientation = turn * pose.orientation;
    }
  }
  return p;
}

TEST_F(FromRecording, ARecordingInAFrameThatIsNotZUpIsTurnedUprightOntoATable) {
  // The breakfast seen from a camera looking down at it: its up (the objects' -y) is 140 deg
  // from the frame's +z, and its table is 1.4 m below the origin.
  const Eigen::Quaterniond turn(Eigen::AngleAxisd(degToRad(140), Eigen::Vector3d::UnitX()));
  RecordedPattern p = breakfast();
  for (auto& set : p.sets)
    for (auto& pose : set) pose.position.z() -= 1.4;
  std::vector<std::string> warnings;
  const Scenario s = generate(options({turned(p, turn)}), &warnings);
  ASSERT_EQ(warnings.size(), 1u);
  EXPECT_NE(warnings[0].find("not in a z-up frame"), std::string::npos) << warnings[0];
  EXPECT_NE(warnings[0].find("140.0 deg"), std::string::npos) << warnings[0];
  MeshLibrary meshes;
  EXPECT_TRUE(checkScenarioGeometry(s, meshes).empty());
  const Constellation& c = s.constellations[0];
  ASSERT_EQ(c.objects.size(), 3u);
  // Upright again: every object's -y is world +z, as recorded in the map frame.
  for (const auto& o : c.objects)
    EXPECT_TRUE((-o.X_WO.linear().col(1)).isApprox(Eigen::Vector3d::UnitZ(), 1e-5)) << o.type;
  EXPECT_TRUE(c.objects[0].X_WO.linear().isApprox(minusYUp(0.3).toRotationMatrix(), 1e-5));
  // Relative poses kept; the lowest base (0.02 m below the mugs' origins, 0.005 m below the
  // disc's: both at the same height) at 0.70 m, on one table 2 mm below it.
  const Eigen::Vector3d mug1 = c.objects[0].X_WO.translation();
  const Eigen::Vector3d mug2 = c.objects[1].X_WO.translation();
  const Eigen::Vector3d disc = c.objects[2].X_WO.translation();
  EXPECT_NEAR((mug2 - mug1).x(), 0.3, 1e-6);
  EXPECT_NEAR((mug2 - mug1).y(), 0.1, 1e-6);
  EXPECT_NEAR(mug1.z(), 0.72, 1e-6);
  EXPECT_NEAR(disc.z(), 0.705, 1e-6);
  ASSERT_EQ(s.world.furniture.size(), 1u);
  EXPECT_EQ(s.world.furniture[0].kind, FurnitureKind::Table);
  EXPECT_NEAR(s.world.furniture[0].size.z(), 0.698, 1e-6);
  EXPECT_TRUE(startSeesAnObject(s, c));
  EXPECT_NE(c.description.find("turned and lifted into a z-up frame"), std::string::npos)
      << c.description;
}

TEST_F(FromRecording, ARecordingTiltedLessThan45DegreesIsKeptAsRecorded) {
  // 30 deg off +z on average (story_1's objects average 7.7 deg off, the single-scene recording
  // aligned to marker_3 139.5 deg): below 45 deg, so it is not turned.
  const Eigen::Quaterniond tilt(Eigen::AngleAxisd(degToRad(30), Eigen::Vector3d::UnitX()));
  RecordedPattern p = breakfast();
  for (auto& set : p.sets)
    for (auto& pose : set) pose.orientation = tilt * pose.orientation;
  std::vector<std::string> warnings;
  const Scenario s = generate(options({p}), &warnings);
  EXPECT_TRUE(warnings.empty());
  const Constellation& c = s.constellations[0];
  EXPECT_NEAR(c.objects[0].X_WO.translation().z(), 0.77, 1e-6);
  EXPECT_TRUE(c.objects[0].X_WO.linear().isApprox((tilt * minusYUp(0.3)).toRotationMatrix(), 1e-5));
}

TEST_F(FromRecording, ATypeTheFileLacksGetsTheDefaultBoxAndAWarning) {
  RecordedPattern p = breakfast();
  for (auto& set : p.sets) set.push_back({"Teapot", "1", {0.5, -0.1, 0.80}, minusYUp()});
  std::vector<std::string> warnings;
  const Scenario s = generate(options({p}), &warnings);
  ASSERT_EQ(warnings.size(), 1u);
  EXPECT_NE(warnings[0].find("'Teapot'"), std::string::npos) << warnings[0];
  EXPECT_NE(warnings[0].find("types.yaml"), std::string::npos) << warnings[0];
  const ObjectType* t = s.findType("Teapot");
  ASSERT_NE(t, nullptr);
  ASSERT_TRUE(t->box.has_value());
  EXPECT_TRUE(t->box->min().isApprox(Eigen::Vector3d::Constant(-kDefaultBoxHalfEdge)));
  EXPECT_TRUE(t->lines_of_sight.empty());
}

TEST_F(FromRecording, TheSameInputGivesTheSameFile) {
  const FromRecordingOptions o = options({breakfast(), cupboard()});
  MeshLibrary meshes;
  EXPECT_EQ(scenarioFromRecording(o, meshes).yaml, scenarioFromRecording(o, meshes).yaml);
}

// ---- bad input: every class is a FromRecordingError naming the file ----

std::string errorOf(const FromRecordingOptions& o) {
  MeshLibrary meshes;
  try {
    scenarioFromRecording(o, meshes);
  } catch (const FromRecordingError& e) {
    return e.what();
  }
  ADD_FAILURE() << "no FromRecordingError";
  return "";
}

TEST_F(FromRecording, NotAnSqliteFile) {
  FromRecordingOptions o = options({breakfast()});
  std::ofstream(o.recording, std::ios::trunc) << "object_types: []\n";
  const std::string e = errorOf(o);
  EXPECT_NE(e.find(o.recording), std::string::npos) << e;
  o.recording = (dir / "missing.sqlite").string();
  EXPECT_NE(errorOf(o).find("missing.sqlite"), std::string::npos);
}

TEST_F(FromRecording, ARecordingWithoutPatterns) {
  const FromRecordingOptions o = options({});
  const std::string e = errorOf(o);
  EXPECT_NE(e.find(o.recording), std::string::npos) << e;
  EXPECT_NE(e.find("no recorded patterns"), std::string::npos) << e;
}

TEST_F(FromRecording, AnUnknownSceneListsTheAvailable) {
  FromRecordingOptions o = options({breakfast(), cupboard()});
  o.scenes = {"breakfast", "lunch"};
  const std::string e = errorOf(o);
  EXPECT_NE(e.find(o.recording), std::string::npos) << e;
  EXPECT_NE(e.find("no pattern 'lunch' (available: breakfast, cupboard)"), std::string::npos) << e;
}

TEST_F(FromRecording, ANanPose) {
  RecordedPattern p = breakfast();
  p.sets[0][1].position.y() = std::nan("");
  const FromRecordingOptions o = options({p});
  const std::string e = errorOf(o);
  EXPECT_NE(e.find(o.recording), std::string::npos) << e;
  EXPECT_NE(e.find("recorded_poses, row id 2: position is not finite"), std::string::npos) << e;
}

TEST_F(FromRecording, ASetOutOfRange) {
  FromRecordingOptions o = options({breakfast()});
  o.set = 2;
  const std::string e = errorOf(o);
  EXPECT_NE(e.find("has 2 sets (0 .. 1)"), std::string::npos) << e;
}

TEST_F(FromRecording, AnInvalidTypesFileNamesItsLine) {
  FromRecordingOptions o = options({breakfast()});
  std::ofstream(o.types_file, std::ios::trunc)
      << "object_types:\n  - name: Mug\n    box: {min: [0, 0, 0], max: [0.1, -0.1, 0.1]}\n";
  const std::string e = errorOf(o);
  EXPECT_NE(e.find(o.types_file + ":3:"), std::string::npos) << e;
  EXPECT_NE(e.find("max y must be > min y"), std::string::npos) << e;
}

}  // namespace
}  // namespace asr::sim
