#include <gtest/gtest.h>

#include <chrono>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>

#include "tests/app/cli_runner.h"

namespace asr::testing {
namespace {

struct TimedCli {
  CliResult result;
  double elapsed_ms = 0;  // the whole command, process start included
};

TimedCli runTimed(const std::string& args) {
  const auto t0 = std::chrono::steady_clock::now();
  CliResult r = runCli(args);
  return {r,
          std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0).count()};
}

// `timing` of `--repeat 3`: a median of three estimates is positive, and at least two of them
// took that long inside the command, so twice it plus the view index's time cannot exceed the
// command's own time (a wrong unit would). The median itself: median_test.cpp.
void expectMedianOfThree(const nlohmann::json& timing, double elapsed_ms) {
  const double median = timing["median_ms"].get<double>();
  EXPECT_GT(median, 0.0);
  EXPECT_LE(2 * median + timing["index_ms"].get<double>(), elapsed_ms);
  EXPECT_GT(timing["index_ms"].get<double>(), 0.0);
}

TEST(NbvCommand, GeneratedProblemIsSolvedWithTheDocumentedKeys) {
  const std::string dir = makeTempDir();
  const auto gen = runCli("nbv --generate c2-like --seed 3 -o " + dir + "/p.yaml");
  ASSERT_EQ(gen.exit_code, 0) << gen.err;
  const TimedCli timed = runTimed("nbv " + dir + "/p.yaml --json --repeat 3");
  const CliResult& r = timed.result;
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const auto j = nlohmann::json::parse(r.out);
  for (const char* key : {"view", "objects", "configuration", "utility", "costs", "reward",
                          "candidates_rated", "timing"})
    EXPECT_TRUE(j.contains(key)) << key;
  EXPECT_GT(j["candidates_rated"].get<long>(), 0);
  EXPECT_FALSE(j["objects"].empty());
  expectMedianOfThree(j["timing"], timed.elapsed_ms);
  // Same problem, same answer; without --repeat, no timing.
  const auto again = nlohmann::json::parse(runCli("nbv " + dir + "/p.yaml --json").out);
  EXPECT_EQ(again["view"], j["view"]);
  EXPECT_FALSE(again.contains("timing"));
  std::filesystem::remove_all(dir);
}

// A 4 m x 4 m room with one table and two objects on it, small enough for the exhaustive
// lattice (0.0625 m over the whole room) to take well under a second.
std::string smallProblemYaml() {
  std::string rows;
  for (int iy = 0; iy < 40; ++iy) {
    std::string row(40, '.');
    if (iy >= 18 && iy < 22) row.replace(18, 4, "####");  // the table, 0.4 m square
    rows += (iy ? ", \"" : "\"") + row + "\"";
  }
  return "nbv_problem: 1\n"
         "current: {x: 0.8, y: 0.8, heading: 45, pan: 0, tilt: 0}\n"
         "map: {origin: [0, 0], resolution: 0.1, width: 40, height: 40, rows: [" +
         rows +
         "]}\n"
         "types:\n"
         "  - {name: cup, lines_of_sight: [[-1, 0, 0], [0, -1, 0]]}\n"
         "  - {name: plate}\n"
         "poses:\n"
         "  - {type: cup, position: [1.9, 2.0, 0.8]}\n"
         "  - {type: cup, position: [2.0, 1.9, 0.8]}\n"
         "  - {type: plate, position: [2.1, 2.1, 0.75]}\n";
}

TEST(NbvCommand, ExhaustiveRatesTheWholeLatticeInOneStep) {
  const std::string dir = makeTempDir();
  {
    std::ofstream f(dir + "/small.yaml");
    f << smallProblemYaml();
  }
  const auto h = runCli("nbv " + dir + "/small.yaml --json");
  ASSERT_EQ(h.exit_code, 0) << h.err;
  const TimedCli timed = runTimed("nbv " + dir + "/small.yaml --exhaustive --json --repeat 3");
  const CliResult& e = timed.result;
  ASSERT_EQ(e.exit_code, 0) << e.err;
  const auto hj = nlohmann::json::parse(h.out), ej = nlohmann::json::parse(e.out);
  for (const char* key : {"view", "objects", "configuration", "utility", "costs", "reward",
                          "candidates_rated", "iterations", "timing"})
    EXPECT_TRUE(ej.contains(key)) << key;
  EXPECT_FALSE(ej["objects"].empty());
  // One step at the hierarchical search's final radius, over far more candidates.
  ASSERT_EQ(ej["iterations"].size(), 1u);
  EXPECT_EQ(ej["iterations"][0]["hex_radius"], hj["iterations"].back()["hex_radius"]);
  EXPECT_GT(hj["iterations"].size(), 1u);
  EXPECT_GT(ej["candidates_rated"].get<long>(), 5 * hj["candidates_rated"].get<long>());
  // The timing covers the exhaustive estimate (docs/nbv.md, "Command line").
  expectMedianOfThree(ej["timing"], timed.elapsed_ms);
  std::filesystem::remove_all(dir);
}

TEST(NbvCommand, RepeatsAndThreadsBeyondTheirBoundsAreInvalidInput) {
  const std::string problem = makeTempDir() + "/p.yaml";
  ASSERT_EQ(runCli("nbv --generate c2-like --seed 1 -o " + problem).exit_code, 0);
  for (const char* option : {"--repeat 10001", "--repeat 0", "--threads 257", "--threads 0"}) {
    const auto r = runCli("nbv " + problem + " " + option);
    EXPECT_EQ(r.exit_code, 2) << option;
    EXPECT_NE(r.err.find(std::string(option).substr(0, 8)), std::string::npos) << r.err;
  }
  std::filesystem::remove_all(std::filesystem::path(problem).parent_path());
}

TEST(NbvCommand, MalformedProblemIsInvalidInput) {
  const auto r = runCli("nbv " + std::string(ASR_TEST_DATA_DIR) + "/objects/nan_quaternion.yaml");
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.err.find("nan_quaternion.yaml"), std::string::npos) << r.err;
}

// The problem file is opened and parsed as every YAML input file: a duplicate key, a syntax
// error and a missing file are invalid input, named with file, line and key.
TEST(NbvCommand, DuplicateKeysSyntaxErrorsAndMissingFilesAreInvalidInput) {
  const std::string dir = makeTempDir();
  const std::string problem = dir + "/p.yaml";
  const std::string body =
      "nbv_problem: 1\n"
      "map: {origin: [0, 0], resolution: 1, width: 2, height: 1, rows: [\"..\"]}\n"
      "types: [{name: cup}]\n"
      "poses: [{type: cup, position: [0, 0, 1]}]\n";
  std::ofstream(problem) << body << "nbv_problem: 1\n";
  const auto dup = runCli("nbv " + problem);
  EXPECT_EQ(dup.exit_code, 2);
  EXPECT_NE(dup.err.find(problem + ":5:1: nbv_problem: duplicate key 'nbv_problem'"),
            std::string::npos)
      << dup.err;
  std::ofstream(problem, std::ios::trunc) << "nbv_problem: 1\ntypes: [{name: cup}\n";
  const auto syntax = runCli("nbv " + problem);
  EXPECT_EQ(syntax.exit_code, 2);
  EXPECT_NE(syntax.err.find(problem + ":3:"), std::string::npos) << syntax.err;
  EXPECT_NE(syntax.err.find("YAML syntax error"), std::string::npos) << syntax.err;
  const auto missing = runCli("nbv " + dir + "/none.yaml");
  EXPECT_EQ(missing.exit_code, 2);
  EXPECT_NE(missing.err.find(dir + "/none.yaml: cannot open the file"), std::string::npos)
      << missing.err;
  std::filesystem::remove_all(dir);
}

}  // namespace
}  // namespace asr::testing
