// `asr nbv PROBLEM.yaml [--exhaustive] [--repeat N] [--threads T] [--json]`: one next-best-view
// estimation (paper Sec. VI-C) on a problem file, e.g. from a real robot's planner; and
// `asr nbv --generate c2-like --seed S -o PROBLEM.yaml` for reproducible benchmark problems.
#include <algorithm>
#include <chrono>
#include <iostream>
#include <memory>
#include <optional>
#include <vector>

#include "app/commands.h"
#include "app/median.h"
#include "core/geometry/angles.h"
#include "core/nbv/nbv_estimator.h"
#include "core/nbv/random_problem.h"
#include "sim/io/nbv/nbv_problem_file.h"
#include "sim/io/nbv/nbv_result_json.h"
#include "sim/io/yaml/diagnostic.h"

namespace asr::app {
namespace {

struct NbvOptions {
  std::string problem;
  bool exhaustive = false;
  int repeat = 1;
  int threads = 1;
  bool timed = false;  // --repeat was given: report the median time
  bool json = false;
  std::string generate;
  unsigned long long seed = 1;
  std::string output;
};

void printText(const nbv::NbvProblem& pb, const nbv::NbvResult& r,
               std::optional<sim::NbvTiming> timing) {
  if (!r.found) {
    std::cout << "no view with any utility\n";
    return;
  }
  const auto& v = r.best;
  const Eigen::Vector3d p = v.X_WP.translation();
  std::cout << "view: position (" << p.x() << ", " << p.y() << ", " << p.z() << ") m\n";
  std::cout << "objects:";
  for (int t : v.types) std::cout << " " << pb.poses.types()[t].name;
  const auto& c = v.configuration;
  std::cout << "\nconfiguration: x " << c.x << " m, y " << c.y << " m, heading "
            << radToDeg(c.heading) << " deg, pan " << radToDeg(c.pan) << " deg, tilt "
            << radToDeg(c.tilt) << " deg\n";
  std::cout << "utility: " << v.utility << "\ncosts: base distance " << v.costs.base_distance
            << ", base rotation " << v.costs.base_rotation << ", ptu ("
            << nbv::toString(v.costs.ptu_axis) << ") " << v.costs.ptu << ", recognition "
            << v.recognition << "\nreward: " << v.reward
            << "\ncandidates rated: " << r.candidates_rated << " in " << r.steps.size()
            << " iteration steps\n";
  if (timing)
    std::cout << "median time: " << timing->median_ms
              << " ms (view index, built once: " << timing->index_ms << " ms)\n";
}

int run(const NbvOptions& o) {
  if (!o.generate.empty()) {
    if (o.generate != "c2-like") {
      std::cerr << "unknown problem kind '" << o.generate << "' (expected c2-like)\n";
      return kInvalidInput;
    }
    if (o.output.empty()) {
      std::cerr << "--generate needs -o FILE\n";
      return kInvalidInput;
    }
    sim::saveNbvProblem(nbv::randomProblem(nbv::c2LikeSpec(), o.seed), o.output);
    std::cout << "wrote " << o.output << "\n";
    return kOk;
  }
  if (o.problem.empty()) {
    std::cerr << "missing PROBLEM.yaml (or --generate)\n";
    return kInvalidInput;
  }
  nbv::NbvProblem pb = sim::loadNbvProblem(o.problem);
  pb.params.threads = o.threads;
  // The view index depends on the sensor set-up alone: built once, like the ASR loop does.
  const auto t_index = std::chrono::steady_clock::now();
  const nbv::ViewIndex index(pb.params);
  const double index_ms =
      std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t_index).count();
  // --exhaustive rates the lattice at the hierarchical search's final radius. That search runs
  // once here, untimed, so that median_ms is the time of the estimate reported.
  double exhaustive_radius = 0;
  if (o.exhaustive) {
    const nbv::NbvResult h = nbv::estimateNbv(pb, index);
    exhaustive_radius = h.steps.empty() ? pb.params.hex_radius : h.steps.back().hex_radius;
  }
  nbv::NbvResult result;
  std::vector<double> ms;
  for (int i = 0; i < o.repeat; ++i) {
    const auto t0 = std::chrono::steady_clock::now();
    nbv::NbvResult r = o.exhaustive ? nbv::exhaustiveNbv(pb, exhaustive_radius, index)
                                    : nbv::estimateNbv(pb, index);
    ms.push_back(
        std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0).count());
    result = std::move(r);
  }
  std::optional<sim::NbvTiming> timing;
  if (o.timed) timing = sim::NbvTiming{app::median(ms), index_ms};
  if (o.json)
    std::cout << sim::nbvResultJson(pb, result, timing) << "\n";
  else
    printText(pb, result, timing);
  return result.found ? kOk : kRuntimeFailure;
}

}  // namespace

void addNbvCommand(CLI::App& cli, int& exit_code) {
  auto* cmd = cli.add_subcommand("nbv", "Estimate the next-best view of an NBV problem file");
  auto o = std::make_shared<NbvOptions>();
  cmd->add_option("problem", o->problem, "NBV problem YAML file");
  cmd->add_flag("--exhaustive", o->exhaustive,
                "Rate a uniform grid at the hierarchical search's final resolution instead");
  cmd->add_option("--repeat", o->repeat,
                  "Run N times and report the median time (with --exhaustive: of the exhaustive "
                  "estimate alone), N in [1, 10000]")
      ->check(CLI::Range(1, 10000))
      ->each([o](const std::string&) { o->timed = true; });
  cmd->add_option("--threads", o->threads,
                  "Threads rating candidates (the result is the same for any count)")
      ->check(CLI::Range(1, 256));
  cmd->add_flag("--json", o->json, "Print the result as JSON");
  cmd->add_option("--generate", o->generate, "Write a random problem instead (kind: c2-like)");
  cmd->add_option("--seed", o->seed, "Seed of --generate");
  cmd->add_option("-o,--output", o->output, "Output file of --generate");
  cmd->callback([o, &exit_code] {
    try {
      exit_code = run(*o);
    } catch (const sim::ScenarioError& e) {
      for (const auto& d : e.diagnostics()) std::cerr << d.str() << "\n";
      exit_code = kInvalidInput;
    } catch (const std::invalid_argument& e) {
      std::cerr << o->problem << ": " << e.what() << "\n";
      exit_code = kInvalidInput;
    } catch (const std::exception& e) {
      std::cerr << "asr nbv: " << e.what() << "\n";
      exit_code = kRuntimeFailure;
    }
  });
}

}  // namespace asr::app
