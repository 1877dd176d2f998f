#include "sim/io/nbv/nbv_problem_file.h"

#include <gtest/gtest.h>

#include <string>
#include <vector>

#include "core/nbv/random_problem.h"
#include "sim/io/nbv/nbv_result_json.h"
#include "sim/io/yaml/diagnostic.h"
#include "sim/io/yaml/yaml_diagnostics.h"

namespace asr::sim {
namespace {

TEST(NbvProblemFile, RoundTripKeepsEverything) {
  nbv::RandomProblemSpec spec;
  spec.poses = 60;
  spec.objects = 3;
  spec.map_resolution = 0.25;
  nbv::NbvProblem pb = nbv::randomProblem(spec, 4);
  pb.poses.setActive(2, 1, false);
  pb.params.aggregation = nbv::Aggregation::MeanTimesInverseCost;
  pb.params.spacing_rule = nbv::SpacingRule::Original;
  pb.params.start_spacing = 0.7;
  pb.params.min_spacing = 0.05;
  pb.params.box_rule = nbv::BoxRule::HalvedArea;
  pb.target_types = {0, 2};
  OrientedBox plate;
  plate.X_WB =
      Pose3(Eigen::Translation3d(1.0, 2.0, 0.8) * Eigen::AngleAxisd(0.4, Eigen::Vector3d::UnitZ()));
  plate.size = Eigen::Vector3d(0.24, 0.02, 0.24);
  pb.occluders = {plate};
  const nbv::NbvProblem back = parseNbvProblem(nbvProblemYaml(pb), "mem.yaml");
  ASSERT_EQ(back.occluders.size(), 1u);
  EXPECT_TRUE(back.occluders[0].X_WB.isApprox(plate.X_WB, 1e-14));
  EXPECT_TRUE(back.occluders[0].size.isApprox(plate.size, 1e-15));
  EXPECT_EQ(back.map, pb.map);
  ASSERT_EQ(back.poses.size(), pb.poses.size());
  for (std::size_t i = 0; i < pb.poses.size(); ++i) {
    EXPECT_TRUE(back.poses.poses()[i].X_WB.isApprox(pb.poses.poses()[i].X_WB, 1e-14));
    EXPECT_EQ(back.poses.poses()[i].active, pb.poses.poses()[i].active);
  }
  EXPECT_EQ(back.target_types, pb.target_types);
  EXPECT_EQ(back.params.aggregation, pb.params.aggregation);
  EXPECT_EQ(back.params.spacing_rule, nbv::SpacingRule::Original);
  EXPECT_EQ(back.params.start_spacing, 0.7);
  EXPECT_EQ(back.params.min_spacing, 0.05);
  EXPECT_EQ(back.params.box_rule, nbv::BoxRule::HalvedArea);
  EXPECT_NEAR(back.params.ptu.tilt_min, pb.params.ptu.tilt_min, 1e-15);
  EXPECT_NEAR(back.current.heading, pb.current.heading, 1e-14);
  EXPECT_EQ(back.poses.types()[1].lines_O.size(), pb.poses.types()[1].lines_O.size());
}

TEST(NbvProblemFile, ErrorsNameFileLineAndKey) {
  const std::string text =
      "nbv_problem: 1\n"
      "nbv: {aggregation: median}\n"
      "map: {origin: [0, 0], resolution: 1, width: 2, height: 1, rows: [\".x\"]}\n"
      "types: [{name: cup}]\n"
      "poses:\n"
      "  - {type: mug, position: [0, 0, 1]}\n";
  try {
    parseNbvProblem(text, "p.yaml");
    FAIL() << "expected an error";
  } catch (const ScenarioError& e) {
    const std::string all = e.what();
    EXPECT_NE(all.find("p.yaml:2:"), std::string::npos) << all;
    EXPECT_NE(all.find("nbv.aggregation"), std::string::npos) << all;
    EXPECT_NE(all.find("p.yaml:3:"), std::string::npos) << all;
    EXPECT_NE(all.find("unknown cell 'x'"), std::string::npos) << all;
    EXPECT_NE(all.find("p.yaml:6:"), std::string::npos) << all;
    EXPECT_NE(all.find("unknown object type 'mug'"), std::string::npos) << all;
  }
}

// The values are checked by NbvParameters::validate(), reported at their keys: the settings under
// nbv., the hardware under robot.; a default that conflicts with a given value at its mapping.
TEST(NbvProblemFile, InvalidValuesAreReportedAtTheirKeys) {
  const std::string text =
      "nbv_problem: 1\n"
      "robot: {radius: 0.4, frustum: {ncp: 2}}\n"
      "nbv: {omega_utility: 0, start_spacing: 0.01, clearance: 0.2}\n"
      "map: {origin: [0, 0], resolution: 1, width: 1, height: 1, rows: [\".\"]}\n"
      "types: [{name: cup}]\n"
      "poses: []\n";
  try {
    parseNbvProblem(text, "p.yaml");
    FAIL() << "expected an error";
  } catch (const ScenarioError& e) {
    const std::vector<std::string> expected = {
        "p.yaml:2:31: robot.frustum.fcp: must be greater than ncp",
        "p.yaml:3:6: nbv.min_spacing: must be in (0, start_spacing]",
        "p.yaml:3:22: nbv.omega_utility: must be > 0, got 0",
        // clearance belongs to scenarios: a problem gives the inflated radius
        "p.yaml:3:46: nbv.clearance: unknown key 'clearance'"};
    const auto& d = e.diagnostics();
    ASSERT_EQ(d.size(), expected.size()) << e.what();
    for (std::size_t i = 0; i < d.size(); ++i)
      EXPECT_EQ(d[i].str().rfind(expected[i], 0), 0u) << d[i].str();
  }
}

// Occluders (found objects' boxes): a size of 0 and the zero quaternion at their keys, and more
// than 1,000 refused at the list.
TEST(NbvProblemFile, BadOccludersAreReportedAtTheirKeys) {
  std::string text =
      "nbv_problem: 1\n"
      "map: {origin: [0, 0], resolution: 1, width: 1, height: 1, rows: [\".\"]}\n"
      "types: [{name: cup}]\n"
      "poses: []\n"
      "occluders:\n"
      "  - {position: [1, 1, 1], size: [0.1, 0, 0.1]}\n"
      "  - {position: [1, 1, 1], orientation: [0, 0, 0, 0], size: [0.1, 0.1, 0.1]}\n";
  try {
    parseNbvProblem(text, "p.yaml");
    FAIL() << "expected an error";
  } catch (const ScenarioError& e) {
    const auto& d = e.diagnostics();
    ASSERT_EQ(d.size(), 2u) << e.what();
    EXPECT_EQ(d[0].str().rfind("p.yaml:6:", 0), 0u) << d[0].str();
    EXPECT_NE(d[0].str().find("occluders[0].size: every extent must be in (0, 100] m"),
              std::string::npos)
        << d[0].str();
    EXPECT_EQ(d[1].str().rfind("p.yaml:7:", 0), 0u) << d[1].str();
    EXPECT_NE(d[1].str().find("occluders[1].orientation"), std::string::npos) << d[1].str();
  }
  std::string many =
      "nbv_problem: 1\n"
      "map: {origin: [0, 0], resolution: 1, width: 1, height: 1, rows: [\".\"]}\n"
      "types: [{name: cup}]\n"
      "poses: []\n"
      "occluders:\n";
  for (int i = 0; i < 1001; ++i) many += "  - {position: [1, 1, 1], size: [0.1, 0.1, 0.1]}\n";
  try {
    parseNbvProblem(many, "p.yaml");
    FAIL() << "expected an error";
  } catch (const ScenarioError& e) {
    ASSERT_EQ(e.diagnostics().size(), 1u) << e.what();
    EXPECT_NE(e.diagnostics()[0].str().find("1001 occluders (at most 1000)"), std::string::npos)
        << e.what();
  }
}

// More poses than the bound are refused at the list, more lines of sight than
// nbv::kMaxLinesOfSight at the type's key.
TEST(NbvProblemFile, PosesAndLinesBeyondTheirBoundsAreRefused) {
  std::string text =
      "nbv_problem: 1\n"
      "map: {origin: [0, 0], resolution: 1, width: 1, height: 1, rows: [\".\"]}\n"
      "types:\n"
      "  - {name: c}\n"
      "  - name: d\n"
      "    lines_of_sight:\n";
  for (std::size_t i = 0; i <= nbv::kMaxLinesOfSight; ++i) text += "      - [0, 0, 1]\n";
  text += "poses:\n";
  for (int i = 0; i <= 100000; ++i) text += "- {type: c, position: [0, 0, 0]}\n";
  try {
    parseNbvProblem(text, "p.yaml");
    FAIL() << "expected an error";
  } catch (const ScenarioError& e) {
    ASSERT_EQ(e.diagnostics().size(), 2u) << e.diagnostics()[0].str();
    EXPECT_NE(e.diagnostics()[0].str().find("types[1].lines_of_sight: 1001 lines of sight (at "
                                            "most 1000)"),
              std::string::npos)
        << e.diagnostics()[0].str();
    EXPECT_NE(e.diagnostics()[1].str().find("poses: 100001 poses (at most 100000)"),
              std::string::npos)
        << e.diagnostics()[1].str();
  }
}

// A map larger than the bound is refused before anything is allocated for it (without the check,
// 60,000 x 60,000 cells would ask for 3.6 GB).
TEST(NbvProblemFile, AMapBeyondTheCellBoundIsRejectedAtItsWidth) {
  const std::string text =
      "nbv_problem: 1\n"
      "map: {origin: [0, 0], resolution: 0.05, width: 60000, height: 60000, rows: []}\n"
      "types: [{name: cup}]\n"
      "poses: []\n";
  try {
    parseNbvProblem(text, "p.yaml");
    FAIL() << "expected an error";
  } catch (const ScenarioError& e) {
    ASSERT_EQ(e.diagnostics().size(), 1u) << e.what();
    EXPECT_EQ(e.diagnostics()[0].str().rfind("p.yaml:2:48: map.width: the map would have "
                                             "3600000000 cells",
                                             0),
              0u)
        << e.what();
  }
}

// The problem file is opened and parsed as every YAML input file (sim/io/yaml/yaml_document.h).
std::string errorOfProblem(const std::string& text) {
  try {
    parseNbvProblem(text, "p.yaml");
  } catch (const ScenarioError& e) {
    return e.what();
  }
  return "";
}

const char* kSmallProblem =
    "nbv_problem: 1\n"
    "map: {origin: [0, 0], resolution: 1, width: 2, height: 1, rows: [\"..\"]}\n"
    "types: [{name: cup}]\n"
    "poses: [{type: cup, position: [0, 0, 1]}]\n";

TEST(NbvProblemFile, ADuplicateKeyIsAnErrorAtItsSecondOccurrence) {
  ASSERT_EQ(errorOfProblem(kSmallProblem), "");
  EXPECT_EQ(errorOfProblem(std::string(kSmallProblem) + "types: [{name: plate}]\n"),
            "p.yaml:5:1: types: duplicate key 'types' (first given on line 3)");
  EXPECT_EQ(
      errorOfProblem("nbv_problem: 1\n"
                     "map: {origin: [0, 0], resolution: 1, resolution: 2, width: 2, height: 1, "
                     "rows: [\"..\"]}\n"
                     "types: [{name: cup}]\n"
                     "poses: []\n"),
      "p.yaml:2:38: map.resolution: duplicate key 'resolution' (first given on line 2)");
}

TEST(NbvProblemFile, ASyntaxErrorNamesFileLineAndKey) {
  const std::string error = errorOfProblem("nbv_problem: 1\ntypes: [{name: cup}\n");
  EXPECT_EQ(error.rfind("p.yaml:3:", 0), 0u) << error;
  EXPECT_NE(error.find("YAML syntax error"), std::string::npos) << error;
  EXPECT_EQ(errorOfProblem(""),
            "p.yaml:1:1: the file is empty (expected a mapping with 'nbv_problem: 1')");
  EXPECT_EQ(errorOfProblem("~\n"),
            "p.yaml:1:1: the file is empty (expected a mapping with 'nbv_problem: 1')");
}

TEST(NbvProblemFile, AMissingFileIsADiagnosticNamingIt) {
  try {
    loadNbvProblem("/no/such/problem.yaml");
    FAIL() << "expected a ScenarioError";
  } catch (const ScenarioError& e) {
    EXPECT_EQ(std::string(e.what()), "/no/such/problem.yaml: cannot open the file");
  }
}

TEST(NbvResultJson, HasTheDocumentedKeys) {
  nbv::RandomProblemSpec spec;
  spec.poses = 200;
  nbv::NbvProblem pb = nbv::randomProblem(spec, 2);
  pb.params.hex_radius = 0.4;
  pb.params.max_iterations = 2;
  const std::string j = nbvResultJson(pb, nbv::estimateNbv(pb), NbvTiming{1.5, 4.0});
  for (const char* key :
       {"\"view\"", "\"objects\"", "\"configuration\"", "\"utility\"", "\"costs\"", "\"reward\"",
        "\"candidates_rated\"", "\"median_ms\"", "\"index_ms\""})
    EXPECT_NE(j.find(key), std::string::npos) << key;
}

}  // namespace
}  // namespace asr::sim
