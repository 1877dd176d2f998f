// `asr evaluate SCENARIO [--constellation K] --family
// start|shift|group|rotate|drop|blind|presence [--magnitude M...] --runs N [--seed S] [--strategy
// NAME[,NAME...]] [--detection ideal|original]
// [--jobs J] [--shard I/N] [--out DIR] [--write-scenarios DIR] [--write-replays
// none|failed|all|V[,V...]]` runs N seeded variants of one constellation per magnitude with
// every strategy and writes runs.jsonl, summary.json, report.md and the plots into DIR, and the
// chosen runs' replay pages into DIR/replays/; `asr evaluate merge DIR... --out DIR` merges the
// folders of shards (docs/evaluation.md). Progress on stderr, the paths written on stdout.
#include <unistd.h>
#include <algorithm>

#include <chrono>
#include <cstdio>
#include <filesystem>
#include <iostream>
#include <memory>
#include <optional>
#include <sstream>

#include "app/commands.h"
#include "app/detection_option.h"
#include "app/interrupt.h"
#include "app/scenario_input.h"
#include "app/strategy_options.h"
#include "sim/evaluation/batch_output.h"
#include "sim/evaluation/batch_run.h"

namespace asr::app {
namespace {

struct EvaluateOptions {
  std::string scenario;
  std::optional<int> constellation;
  std::string family;
  std::vector<double> magnitudes;
  int runs = 0;
  std::optional<unsigned long long> seed;
  std::string strategy = "asr,coverage";
  std::string detection;  // empty: the scenario's profile
  int jobs = 1;
  std::string shard = "0/1";
  std::string out_dir;
  std::string write_scenarios;
  std::string format = "png";
  std::string write_replays = "none";
};

struct MergeOptions {
  std::vector<std::string> dirs;
  std::string out_dir;
  std::string format = "png";
};

class InvalidInput : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

std::vector<sim::FigureFormat> parseFormats(const std::string& list) {
  try {
    return sim::parseFigureFormats(list);
  } catch (const std::invalid_argument& e) {
    throw InvalidInput(std::string("--format: ") + e.what());
  }
}

std::vector<std::string> parseStrategies(const std::string& list) {
  try {
    return parseStrategyList(list);
  } catch (const std::invalid_argument& e) {
    throw InvalidInput(std::string("--strategy: ") + e.what());
  }
}

std::string clock(double seconds) {
  const long s = std::lround(std::max(0.0, seconds));
  char text[32];
  std::snprintf(text, sizeof text, "%ld:%02ld:%02ld", s / 3600, s / 60 % 60, s % 60);
  return text;
}

// Runs done / total, successes and the time left: one updating line on a terminal, otherwise a
// line every few seconds.
class Progress {
 public:
  Progress(int total, int done, int successes)
      : total_(total),
        done_(done),
        successes_(successes),
        start_done_(done),
        tty_(isatty(STDERR_FILENO) == 1),
        t0_(std::chrono::steady_clock::now()),
        last_(t0_) {}

  void add(int runs, int successes) {
    done_ += runs;
    successes_ += successes;
    const auto now = std::chrono::steady_clock::now();
    if (!tty_ && now - last_ < std::chrono::seconds(5) && done_ < total_) return;
    last_ = now;
    const double elapsed = std::chrono::duration<double>(now - t0_).count();
    const int new_runs = done_ - start_done_;
    const double left = new_runs > 0 ? elapsed / new_runs * (total_ - done_) : 0.0;
    char line[160];
    std::snprintf(line, sizeof line,
                  "asr evaluate: %d/%d runs, %d found every object, %s elapsed, %s left", done_,
                  total_, successes_, clock(elapsed).c_str(), clock(left).c_str());
    std::cerr << (tty_ ? "\r" : "") << line << (tty_ ? "\033[K" : "\n") << std::flush;
  }
  void end() const {
    if (tty_) std::cerr << "\n";
  }
  // A line of its own, above the updating one on a terminal.
  void note(const std::string& line) const {
    std::cerr << (tty_ ? "\r\033[K" : "") << line << "\n";
  }

 private:
  int total_, done_, successes_, start_done_;
  bool tty_;
  std::chrono::steady_clock::time_point t0_, last_;
};

int evaluate(const EvaluateOptions& opt) {
  sim::MeshLibrary meshes;
  std::optional<Scenario> loaded = loadScenarioOrReport(opt.scenario, meshes);
  if (!loaded) return kInvalidInput;
  applyDetectionOption(opt.detection, *loaded);
  const Scenario& s = *loaded;
  const sim::BatchOptions options{
      opt.family, opt.magnitudes, opt.runs, opt.seed, parseStrategies(opt.strategy),
      opt.shard,  opt.jobs};
  sim::BatchRequest request{opt.scenario,
                            s,
                            opt.constellation,
                            sim::checkedBatchSpec(options, s.parameters.seed),
                            opt.jobs,
                            opt.out_dir,
                            opt.write_scenarios,
                            {},
                            parseFormats(opt.format),
                            sim::parseReplayChoice(opt.write_replays)};  // checked by the option
  // Written variants replay with the profile the batch ran with.
  if (!opt.detection.empty()) request.detection_override = s.simulation.detection.profile;

  std::optional<Progress> progress;
  sim::BatchHooks hooks;
  hooks.on_start = [&](const sim::BatchStart& start) {
    if (start.resumed_variants > 0)
      std::cerr << "asr evaluate: resuming " << start.dir.string() << ": " << start.resumed_variants
                << " of " << start.variants << " variants already done\n";
    installInterruptHandlers();  // from here on, Ctrl-C stops after whole variants
    progress.emplace(start.runs, start.done_runs, start.successes);
  };
  hooks.on_variant = [&](const sim::VariantRuns& v) {
    if (!v.placed) {
      std::ostringstream line;
      line << "asr evaluate: variant " << v.spec.variant << " at magnitude " << v.spec.magnitude
           << " is unplaceable: " << v.records.front().note;
      progress->note(line.str());
    }
    int found = 0;
    for (const auto& r : v.records) found += r.allObjectsFound();
    progress->add(static_cast<int>(v.records.size()), found);
  };
  hooks.stop = interrupted;
  const sim::BatchResult result = sim::runBatch(request, meshes, hooks);
  if (progress) progress->end();
  if (result.stopped) {
    std::cerr << "asr evaluate: interrupted with " << result.variants_done << " of "
              << result.variants_total << " variants in " << (result.dir / "runs.jsonl").string()
              << "; the same command resumes the batch\n";
    return kInterrupted;
  }
  for (const auto& path : result.paths) std::cout << path << "\n";
  return kOk;
}

int merge(const MergeOptions& opt) {
  std::vector<std::filesystem::path> dirs(opt.dirs.begin(), opt.dirs.end());
  for (const auto& path : sim::mergeShards(dirs, opt.out_dir, parseFormats(opt.format)))
    std::cout << path << "\n";
  return kOk;
}

// Runs `body`, mapping bad input to exit 2 and everything else to exit 1.
template <typename Body>
int guarded(const char* name, Body&& body) {
  try {
    return body();
  } catch (const InvalidInput& e) {
    std::cerr << name << ": " << e.what() << "\n";
    return kInvalidInput;
  } catch (const sim::BatchOutputError& e) {
    std::cerr << name << ": " << e.what() << "\n";
    return kInvalidInput;
  } catch (const sim::BatchInputError& e) {
    std::cerr << name << ": " << e.what() << "\n";
    return kInvalidInput;
  } catch (const std::exception& e) {
    std::cerr << name << ": " << e.what() << "\n";
    return kRuntimeFailure;
  }
}

}  // namespace

void addEvaluateCommand(CLI::App& cli, int& exit_code) {
  auto* cmd = cli.add_subcommand(
      "evaluate",
      "Run seeded variants of a constellation with ASR and/or the uninformed search and report "
      "success rates (docs/evaluation.md)");
  auto opt = std::make_shared<EvaluateOptions>();
  cmd->add_option("scenario", opt->scenario, "Scenario YAML file");
  cmd->add_option("--constellation,-c", opt->constellation,
                  "Constellation to vary (default: the first in the file)");
  cmd->add_option("--family", opt->family,
                  "Emplacement family: start, shift, group, rotate, drop (objects dropped with "
                  "physics onto any furniture), blind (a random free start, nothing need be in "
                  "view) or presence (each scene present or absent at random, absent scenes' "
                  "objects removed) (docs/evaluation.md)");
  cmd->add_option("--magnitude", opt->magnitudes,
                  "Magnitudes, one or more: for shift, group and rotate scale factors on the "
                  "family's default amplitudes in [0, 4]; for drop the share of the objects "
                  "dropped, in [0, 1]; default 1; start, blind and presence take only 0, their "
                  "default");
  cmd->add_option("--runs", opt->runs, "Variants per magnitude, in [1, 100000]");
  cmd->add_option("--seed", opt->seed, "Seed of the batch (default: the scenario's)");
  cmd->add_option("--strategy", opt->strategy,
                  "Strategies, comma-separated (default asr,coverage; the oracle is always added, "
                  "as the bound of the efficiency score):" +
                      strategyHelp());
  addDetectionOption(cmd, opt->detection);
  cmd->add_option("--jobs,-j", opt->jobs, "Variants run at once (default 1; same results)");
  cmd->add_option("--shard", opt->shard, "Run only shard I of N: every N-th variant from I");
  cmd->add_option("--out,-o", opt->out_dir, "Output folder (default out/eval/<scenario>-<family>)");
  cmd->add_option("--format", opt->format,
                  "Formats of the plots, comma-separated: png (default), svg, pdf (vector files "
                  "with real fonts; docs/evaluation.md)");
  cmd->add_option("--write-scenarios", opt->write_scenarios,
                  "Also write every variant as a scenario file into this folder");
  cmd->add_option("--write-replays", opt->write_replays,
                  "Replay pages (asr run's replay.html) of none (default), the failed runs (not "
                  "every object found), all, or every strategy's run of the variants listed "
                  "(numbers as runs.jsonl's variant, e.g. 0,7), as DIR/replays/"
                  "m<M>-v<VVVV>-<strategy>.html")
      ->check(CLI::Validator(
          [](std::string& text) {
            try {
              sim::parseReplayChoice(text);
              return std::string();
            } catch (const std::invalid_argument& e) {
              return std::string(e.what());
            }
          },
          "none|failed|all|V[,V...]"));

  auto* merge_cmd = cmd->add_subcommand("merge", "Merge the output folders of a batch's shards");
  auto merge_opt = std::make_shared<MergeOptions>();
  merge_cmd->add_option("dirs", merge_opt->dirs, "Shard output folders")->required();
  merge_cmd->add_option("--out,-o", merge_opt->out_dir, "Output folder")->required();
  merge_cmd->add_option("--format", merge_opt->format,
                        "Formats of the plots, comma-separated: png (default), svg, pdf");
  merge_cmd->callback([merge_opt, &exit_code] {
    exit_code = guarded("asr evaluate merge", [&] { return merge(*merge_opt); });
  });

  cmd->callback([cmd, merge_cmd, opt, &exit_code] {
    if (merge_cmd->parsed()) return;
    exit_code = guarded("asr evaluate", [&] {
      if (opt->scenario.empty()) throw InvalidInput("give a scenario file (or merge DIR...)");
      if (opt->family.empty()) throw InvalidInput("--family is required");
      if (opt->runs == 0 && cmd->count("--runs") == 0) throw InvalidInput("--runs is required");
      return evaluate(*opt);
    });
  });
}

}  // namespace asr::app
