#include "sim/io/ism/ism_sqlite.h"

#include <gtest/gtest.h>
#include <sqlite3.h>

#include <filesystem>
#include <fstream>
#include <string>

namespace asr::sim {
namespace {

namespace fs = std::filesystem;

const std::string kStory1 = ASR_TEST_DATA_DIR "/asr-recordings/story_1/story_1.sqlite";

class IsmSqliteTest : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = fs::temp_directory_path() /
           ("asr_ism_sqlite_" +
            std::string(::testing::UnitTest::GetInstance()->current_test_info()->name()));
    fs::create_directories(dir_);
  }
  void TearDown() override { fs::remove_all(dir_); }

  // A writable copy of story_1.sqlite with `sql` applied.
  std::string modifiedCopy(const std::string& sql) {
    const std::string path = (dir_ / "copy.sqlite").string();
    fs::copy_file(kStory1, path, fs::copy_options::overwrite_existing);
    fs::permissions(path, fs::perms::owner_read | fs::perms::owner_write);
    sqlite3* db = nullptr;
    EXPECT_EQ(sqlite3_open(path.c_str(), &db), SQLITE_OK);
    char* err = nullptr;
    EXPECT_EQ(sqlite3_exec(db, sql.c_str(), nullptr, nullptr, &err), SQLITE_OK) << (err ? err : "");
    sqlite3_free(err);
    sqlite3_close(db);
    return path;
  }

  fs::path dir_;
};

template <typename F>
std::string errorOf(F&& f) {
  try {
    f();
  } catch (const RecordingError& e) {
    return e.what();
  }
  return "";
}

TEST_F(IsmSqliteTest, LoadsTheStory1Trees) {
  const ism::SceneModelSet models = loadIsmModels(kStory1);
  ASSERT_EQ(models.scenes.size(), 4u);
  const ism::IsmTree* gedeck = nullptr;
  for (const ism::IsmTree& t : models.scenes) {
    if (t.scene_name == "gedeck") gedeck = &t;
  }
  ASSERT_NE(gedeck, nullptr);
  ASSERT_EQ(gedeck->isms.size(), 5u);
  const ism::Ism& root = gedeck->isms[gedeck->root];
  EXPECT_EQ(root.name, "gedeck");
  EXPECT_EQ(root.expected_max_weight, 16);
  EXPECT_EQ(root.parent, -1);
  EXPECT_EQ(root.children.size(), 4u);
  EXPECT_EQ(gedeck->max_height, 1);
  EXPECT_EQ(root.votes.size(), 8u * 112u);
  // the reference of the root is PlateDeep (its votes all have radius 0)
  const ism::IsmMember& ref = root.members[root.reference_member];
  EXPECT_FALSE(ref.isChildIsm());
  EXPECT_EQ(models.type_names[ref.object.type], "PlateDeep");
  EXPECT_EQ(models.instance_ids[ref.object.instance], "018054024100");
  for (const int c : root.children) {
    const ism::Ism& child = gedeck->isms[c];
    EXPECT_EQ(child.parent, gedeck->root);
    EXPECT_EQ(child.height, 1);
    EXPECT_TRUE(child.children.empty());
    EXPECT_GE(child.expected_max_weight, 2);
    for (const ism::IsmMember& m : child.members) EXPECT_EQ(m.vote_count, 112);
  }
  std::size_t child_members = 0;
  for (const ism::IsmMember& m : root.members) child_members += m.isChildIsm();
  EXPECT_EQ(child_members, 4u);
}

TEST_F(IsmSqliteTest, KeepsInstancesOfOneTypeApart) {
  const ism::SceneModelSet models = loadIsmModels(kStory1, "Spuelkorb_3");
  ASSERT_EQ(models.scenes.size(), 1u);
  const ism::Ism& root = models.scenes[0].isms[0];
  int plates = 0;
  for (const ism::IsmMember& m : root.members) {
    if (!m.isChildIsm() && models.type_names[m.object.type] == "PlateDeep") ++plates;
  }
  EXPECT_EQ(plates, 2);
  EXPECT_EQ(root.expected_max_weight, 10);
}

TEST_F(IsmSqliteTest, UnknownSceneListsTheAvailableOnes) {
  const std::string msg = errorOf([] { loadIsmModels(kStory1, "Fruehstueck"); });
  EXPECT_NE(msg.find("Fruehstueck"), std::string::npos) << msg;
  EXPECT_NE(msg.find("Gedeck_Ende, gedeck, Gedeck_Schrank_2, Spuelkorb_3"), std::string::npos)
      << msg;
  EXPECT_NE(errorOf([] { loadIsmModels(kStory1, "gedeck_sub0"); }).find("no scene"),
            std::string::npos);
}

TEST_F(IsmSqliteTest, LoadsRecordingsThatTheVotesReproduce) {
  ism::SceneModelSet models = loadIsmModels(kStory1, "gedeck");
  const auto demos = loadRecordings(kStory1, models.type_names, models.instance_ids);
  ASSERT_EQ(demos.size(), 4u);
  const ism::Demonstration& gedeck = demos[1];
  EXPECT_EQ(gedeck.scene_name, "gedeck");
  EXPECT_EQ(gedeck.length(), 112);
  ASSERT_EQ(gedeck.tracks.size(), 8u);
  const ism::Track& cup = gedeck.tracks[0];
  EXPECT_EQ(models.type_names[cup.type], "Cup");
  ASSERT_TRUE(cup.poses[0]);
  EXPECT_NEAR(cup.poses[0]->translation().x(), -1.3093, 1e-4);
  EXPECT_NEAR(cup.poses[0]->translation().y(), 0.7549, 1e-4);
  EXPECT_NEAR(Eigen::Quaterniond(cup.poses[0]->linear()).w(), 0.7746, 1e-4);

  // the Cup's vote of time step t points from the Cup to the PlateDeep (the reference) at t
  const ism::Ism& root = models.scenes[0].isms[0];
  const ism::Track* plate = nullptr;
  for (const ism::Track& t : gedeck.tracks) {
    if (models.type_names[t.type] == "PlateDeep") plate = &t;
  }
  ASSERT_NE(plate, nullptr);
  for (const ism::IsmMember& m : root.members) {
    if (m.isChildIsm() || m.object.type != cup.type) continue;
    for (int k = m.vote_begin; k < m.vote_begin + m.vote_count; k += 37) {
      const ism::Vote& vote = root.votes[k];
      const Pose3 X_WF = ism::voteReference(*cup.poses[vote.trackIndex], vote);
      EXPECT_LT((X_WF.translation() - plate->poses[vote.trackIndex]->translation()).norm(), 1e-5);
      EXPECT_LT((X_WF.linear() - plate->poses[vote.trackIndex]->linear()).norm(), 1e-4);
    }
  }
}

TEST_F(IsmSqliteTest, MissingFileAndNonDatabaseAreErrors) {
  EXPECT_NE(errorOf([&] { loadIsmModels((dir_ / "none.sqlite").string()); }).find("does not exist"),
            std::string::npos);
  const std::string text = (dir_ / "text.sqlite").string();
  std::ofstream(text)
      << "this is not a database, just some text that is long enough to have a header\n";
  const std::string msg = errorOf([&] {
    std::vector<std::string> t, i;
    loadRecordings(text, t, i);
  });
  EXPECT_NE(msg.find(text), std::string::npos) << msg;
}

TEST_F(IsmSqliteTest, CorruptFileIsAnError) {
  const std::string path = (dir_ / "corrupt.sqlite").string();
  fs::copy_file(kStory1, path);
  fs::permissions(path, fs::perms::owner_read | fs::perms::owner_write);
  {
    std::fstream f(path, std::ios::in | std::ios::out | std::ios::binary);
    f.seekp(4096 * 3);
    const std::string garbage(4096 * 20, '\x5a');
    f.write(garbage.data(), static_cast<std::streamsize>(garbage.size()));
  }
  const std::string msg = errorOf([&] { loadIsmModels(path); });
  EXPECT_NE(msg.find(path), std::string::npos) << msg;
}

TEST_F(IsmSqliteTest, MissingTableIsNamed) {
  const std::string path = modifiedCopy("DROP TABLE model_votes;");
  const std::string msg = errorOf([&] { loadIsmModels(path); });
  EXPECT_NE(msg.find("missing table model_votes"), std::string::npos) << msg;
}

TEST_F(IsmSqliteTest, BadQuaternionsNameTableAndRow) {
  std::string path = modifiedCopy("UPDATE model_votes SET qw2 = NULL WHERE id = 4200;");
  std::string msg = errorOf([&] { loadIsmModels(path); });
  EXPECT_NE(msg.find("model_votes, row id 4200"), std::string::npos) << msg;
  EXPECT_NE(msg.find("qw2..qz2"), std::string::npos) << msg;

  path = modifiedCopy(
      "UPDATE recorded_poses SET qw = 0.9, qx = 0.3, qy = 0.3, qz = 0.3 WHERE id = 1761;");
  std::vector<std::string> types, ids;
  msg = errorOf([&] { loadRecordings(path, types, ids); });
  EXPECT_NE(msg.find("recorded_poses, row id 1761"), std::string::npos) << msg;
  EXPECT_NE(msg.find("norm"), std::string::npos) << msg;
}

// A file that opens but is no database throws from inside the reader's constructor; the connection
// it had opened must be closed all the same (sqlite's own allocation counter returns to its level).
TEST_F(IsmSqliteTest, AFileThatIsNoDatabaseLeaksNoConnection) {
  const std::string text = (dir_ / "text.sqlite").string();
  std::ofstream(text)
      << "this is not a database, just some text that is long enough to have a header\n";
  std::vector<std::string> types, ids;
  const auto load = [&] { return errorOf([&] { loadRecordings(text, types, ids); }); };
  ASSERT_FALSE(load().empty());  // sqlite's one-time set-up happens here
  const sqlite3_int64 before = sqlite3_memory_used();
  for (int i = 0; i < 5; ++i) ASSERT_FALSE(load().empty());
  EXPECT_EQ(sqlite3_memory_used(), before);
}

}  // namespace
}  // namespace asr::sim
