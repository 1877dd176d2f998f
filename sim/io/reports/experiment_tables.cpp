#include "sim/io/reports/experiment_tables.h"

#include <algorithm>
#include <array>
#include <cstdio>
#include <optional>
#include <sstream>
#include <stdexcept>

#include "core/evaluation/run_scores.h"
#include "core/strategies/registry.h"

namespace asr::sim {
namespace {

// The paper's Table I (Sec. VII-D): US and ASR in C1 (constellation 1) and C2 (constellation 3).
struct PaperColumn {
  const char* label;
  const char* scenario;
  int constellation;
  const char* strategy;
  int views;
  double duration_min;
};
constexpr std::array<PaperColumn, 4> kTable1{{{"US - C1", "C1", 1, "us", 69, 17.00},
                                              {"ASR - C1", "C1", 1, "asr", 7, 4.55},
                                              {"US - C2", "C2", 3, "us", 117, 42.15},
                                              {"ASR - C2", "C2", 3, "asr", 6, 3.52}}};

// The steps of Tables II and III and the states of our machines they count.
struct Step {
  const char* label;
  const char* state;
};
constexpr std::array<Step, 5> kSteps{{{"SCE REC", "SCENE_RECOGNITION"},
                                      {"POS PRE", "POSE_PREDICTION"},
                                      {"NBV CAL", "NBV_CALCULATION"},
                                      {"MOVE TO VIEW", "MOVE_TO_VIEW"},
                                      {"OBJ DET", "OBJECT_DETECTION"}}};

struct PaperSteps {
  const char* title;
  const char* scenario;
  int constellation;
  std::array<int, 5> number;
  std::array<double, 5> avg_s;
};
constexpr PaperSteps kTable2{"Table II: executions and average runtime of ASR's steps in C1",
                             "C1",
                             1,
                             {4, 3, 6, 6, 7},
                             {0.05, 0.03, 1.15, 37.38, 3.40}};
constexpr PaperSteps kTable3{"Table III: executions and average runtime of ASR's steps in C2",
                             "C2",
                             3,
                             {4, 3, 5, 5, 6},
                             {0.27, 0.09, 1.45, 33.89, 2.77}};

std::string fixed(double v, int decimals) {
  char buf[64];
  std::snprintf(buf, sizeof buf, "%.*f", decimals, v);
  return buf;
}

double durationMin(const RunReport& r) { return (r.sim_time_s + r.wall_time_s) / 60.0; }

int completeScenes(const RunReport& r) {
  return static_cast<int>(std::count_if(r.scenes.begin(), r.scenes.end(),
                                        [](const SceneResult& s) { return s.complete; }));
}

const ExperimentRun* findOptional(const std::vector<ExperimentRun>& runs,
                                  const std::string& scenario, int constellation,
                                  const std::string& strategy) {
  for (const auto& r : runs)
    if (r.scenario == scenario && r.constellation == constellation && r.strategy == strategy)
      return &r;
  return nullptr;
}

const ExperimentRun& find(const std::vector<ExperimentRun>& runs, const std::string& scenario,
                          int constellation, const std::string& strategy) {
  if (const ExperimentRun* r = findOptional(runs, scenario, constellation, strategy)) return *r;
  throw std::invalid_argument("experiment tables: no " + strategy + " run of " + scenario +
                              " constellation " + std::to_string(constellation));
}

StateStats statsOf(const RunReport& r, const char* state) {
  const auto it = r.states.find(state);
  return it == r.states.end() ? StateStats{} : it->second;
}
double avgSim(const StateStats& s) { return s.count ? s.total_sim_s / s.count : 0.0; }
double avgWall(const StateStats& s) { return s.count ? s.total_wall_s / s.count : 0.0; }

std::string row(const std::string& head, const std::vector<std::string>& cells) {
  std::string out = "| " + head;
  for (const auto& c : cells) out += " | " + c;
  return out + " |\n";
}

std::string header(const std::string& head, const std::vector<std::string>& columns) {
  std::string rule = "|---";
  for (std::size_t i = 0; i < columns.size(); ++i) rule += "|---:";
  return row(head, columns) + rule + "|\n";
}

void table1(const std::vector<ExperimentRun>& runs, std::ostringstream& md,
            std::ostringstream& csv) {
  std::vector<std::string> labels, views, views_paper, dur, dur_paper, outcome;
  csv << "column,scenario,constellation,strategy,views,views_paper,duration_min,"
         "duration_min_paper,outcome,found,objects\n";
  for (const auto& c : kTable1) {
    const ExperimentRun& run = find(runs, c.scenario, c.constellation, c.strategy);
    const RunReport& r = run.report;
    labels.push_back(c.label);
    views.push_back(std::to_string(r.views.size()));
    views_paper.push_back(std::to_string(c.views));
    dur.push_back(fixed(durationMin(r), 2));
    dur_paper.push_back(fixed(c.duration_min, 2));
    outcome.push_back(outcomeName(r.outcome));
    csv << c.label << "," << c.scenario << "," << c.constellation << "," << c.strategy << ","
        << r.views.size() << "," << c.views << "," << fixed(durationMin(r), 4) << ","
        << fixed(c.duration_min, 2) << "," << outcomeName(r.outcome) << "," << r.found.size() << ","
        << run.objects << "\n";
  }
  md << "## Table I: views and object search duration, US and ASR\n\n"
     << "C1 is constellation 1, C2 constellation 3. Duration: simulated time plus wall time.\n\n"
     << header("", labels) << row("Views (ours)", views) << row("Views (paper)", views_paper)
     << row("Duration [min] (ours)", dur) << row("Duration [min] (paper)", dur_paper)
     << row("Outcome (ours)", outcome);
  const auto speedup = [&](const char* scenario, int constellation) {
    const double asr = durationMin(find(runs, scenario, constellation, "asr").report);
    const double us = durationMin(find(runs, scenario, constellation, "us").report);
    return asr > 0 ? fixed(us / asr, 2) : std::string("-");
  };
  md << "\nSpeed-up of ASR over US (duration): C1 " << speedup("C1", 1) << " (paper 3.73), C2 "
     << speedup("C2", 3) << " (paper 11.97).\n\n";
}

// A step table of asr's run, with the paper's loop's counts and averages beside it when that
// run exists (CSV: empty cells otherwise).
void stepTable(const std::vector<ExperimentRun>& runs, const PaperSteps& paper,
               std::ostringstream& md, std::ostringstream& csv) {
  const RunReport& r = find(runs, paper.scenario, paper.constellation, "asr").report;
  const ExperimentRun* loop = findOptional(runs, paper.scenario, paper.constellation, "asr-paper");
  std::vector<std::string> labels, number, number_paper, avg, wall, avg_paper, number_loop,
      avg_loop;
  csv << "step,state,number,number_paper,avg_s,avg_sim_s,avg_wall_s,avg_s_paper,"
         "number_asr_paper,avg_s_asr_paper\n";
  for (std::size_t i = 0; i < kSteps.size(); ++i) {
    const StateStats s = statsOf(r, kSteps[i].state);
    labels.push_back(kSteps[i].label);
    number.push_back(std::to_string(s.count));
    number_paper.push_back(std::to_string(paper.number[i]));
    avg.push_back(fixed(avgSim(s) + avgWall(s), 2));
    wall.push_back(fixed(avgWall(s), 3));
    avg_paper.push_back(fixed(paper.avg_s[i], 2));
    csv << kSteps[i].label << "," << kSteps[i].state << "," << s.count << "," << paper.number[i]
        << "," << fixed(avgSim(s) + avgWall(s), 4) << "," << fixed(avgSim(s), 4) << ","
        << fixed(avgWall(s), 4) << "," << fixed(paper.avg_s[i], 2) << ",";
    if (loop) {
      const StateStats l = statsOf(loop->report, kSteps[i].state);
      number_loop.push_back(std::to_string(l.count));
      avg_loop.push_back(fixed(avgSim(l) + avgWall(l), 2));
      csv << l.count << "," << fixed(avgSim(l) + avgWall(l), 4);
    } else {
      csv << ",";
    }
    csv << "\n";
  }
  md << "## " << paper.title << "\n\n"
     << "Constellation " << paper.constellation
     << ". Avg: simulated plus wall time per execution.\n\n"
     << header("", labels) << row("Number (asr)", number);
  if (loop) md << row("Number (asr-paper)", number_loop);
  md << row("Number (paper)", number_paper) << row("Avg [s] (asr)", avg)
     << row("of which wall [s] (asr)", wall);
  if (loop) md << row("Avg [s] (asr-paper)", avg_loop);
  md << row("Avg [s] (paper)", avg_paper) << "\n";
}

// What the paper reports of each constellation (Sec. VII): views and duration in C1 1 and C2 3
// (Table I), objects found in every one (VII-B/C: all in 1-3, 6 of 7 in 4, 3 of 7 in 5).
struct PaperResult {
  const char* scenario;
  int constellation;
  const char* views;  // "" where the paper gives none
  int found;
  const char* duration_min;
};
constexpr std::array<PaperResult, 5> kPaperResults{{{"C1", 1, "7", 4, "4.55"},
                                                    {"C1", 2, "", 4, ""},
                                                    {"C2", 3, "6", 7, "3.52"},
                                                    {"C2", 4, "", 6, ""},
                                                    {"C2", 5, "", 3, ""}}};

// asr, asr-paper and the paper side by side, per constellation with both runs: views, objects
// found and duration. Nothing without an asr-paper run.
void loopComparison(const std::vector<ExperimentRun>& runs, std::ostringstream& md,
                    std::ostringstream& csv) {
  csv << "scenario,constellation,objects,views_asr,views_asr_paper,views_paper,found_asr,"
         "found_asr_paper,found_paper,duration_min_asr,duration_min_asr_paper,"
         "duration_min_paper\n";
  const auto both = [&](const PaperResult& p) {
    return findOptional(runs, p.scenario, p.constellation, "asr") &&
           findOptional(runs, p.scenario, p.constellation, "asr-paper");
  };
  if (std::none_of(kPaperResults.begin(), kPaperResults.end(), both)) return;
  md << "## ASR, the paper's loop and the paper\n\n"
     << "`asr` searches on past the paper (direct search, widened predictions, predictions on "
        "support surfaces, occlusion by found objects) with our NBV choices; `asr-paper` is the "
        "paper's loop with every choice of Sec. VI and Algorithms 1-3 (docs/asr-loop.md, \"The "
        "paper's loop\"); `paper` is Sec. VII (views and duration only for C1 1 and C2 3). "
        "Duration: simulated time plus wall time.\n\n"
     << header("Scenario",
               {"Constellation", "Views (asr)", "Views (asr-paper)", "Views (paper)", "Found (asr)",
                "Found (asr-paper)", "Found (paper)", "Duration [min] (asr)",
                "Duration [min] (asr-paper)", "Duration [min] (paper)"});
  const auto or_dash = [](const std::string& v) { return v.empty() ? std::string("-") : v; };
  for (const PaperResult& p : kPaperResults) {
    if (!both(p)) continue;
    const ExperimentRun& ours = find(runs, p.scenario, p.constellation, "asr");
    const ExperimentRun& loop = find(runs, p.scenario, p.constellation, "asr-paper");
    const std::string objects = std::to_string(ours.objects);
    const auto found = [&](std::size_t n) { return std::to_string(n) + " / " + objects; };
    md << row(p.scenario,
              {std::to_string(p.constellation), std::to_string(ours.report.views.size()),
               std::to_string(loop.report.views.size()), or_dash(p.views),
               found(ours.report.found.size()), found(loop.report.found.size()),
               found(static_cast<std::size_t>(p.found)), fixed(durationMin(ours.report), 2),
               fixed(durationMin(loop.report), 2), or_dash(p.duration_min)});
    csv << p.scenario << "," << p.constellation << "," << objects << "," << ours.report.views.size()
        << "," << loop.report.views.size() << "," << p.views << "," << ours.report.found.size()
        << "," << loop.report.found.size() << "," << p.found << ","
        << fixed(durationMin(ours.report), 4) << "," << fixed(durationMin(loop.report), 4) << ","
        << p.duration_min << "\n";
  }
  md << "\n";
}

// A constellation's runs as batch records, scored against its oracle and coverage runs.
std::vector<evaluation::RunRecord> scoredRecords(const std::vector<ExperimentRun>& runs,
                                                 const std::string& scenario, int constellation) {
  std::vector<evaluation::RunRecord> out;
  for (const ExperimentRun& run : runs) {
    if (run.scenario != scenario || run.constellation != constellation) continue;
    evaluation::RunRecord r;
    r.strategy = run.strategy;
    r.outcome = outcomeName(run.report.outcome);
    r.views = static_cast<int>(run.report.views.size());
    r.objects_total = run.objects;
    r.objects_found = run.report.score ? run.report.score->objects_found
                                       : static_cast<int>(run.report.found.size());
    r.sim_time_s = run.report.sim_time_s;
    out.push_back(std::move(r));
  }
  evaluation::scoreVariant(out);
  return out;
}

// Per constellation whose oracle ran, every run against it and against coverage (docs/
// evaluation.md, "Scores"); simulated time only, as the batch scores have it.
void scoreTable(const std::vector<ExperimentRun>& runs, std::ostringstream& md,
                std::ostringstream& csv) {
  csv << "scenario,constellation,strategy,oracle,views,found,objects,sim_time_s,oracle_views,"
         "oracle_time_s,efficiency,views_vs_coverage,time_vs_coverage\n";
  std::vector<std::pair<std::string, int>> constellations;
  for (const ExperimentRun& r : runs)
    if (r.strategy == evaluation::kOracleStrategy)
      constellations.emplace_back(r.scenario, r.constellation);
  if (constellations.empty()) return;
  md << "## Against the oracle and coverage\n\n"
     << "Efficiency = success x oracle time / max(oracle time, time), success = every object "
        "found; views and time over `coverage`'s (the strongest search without relations); "
        "simulated time (docs/evaluation.md, \"Scores\"). The oracle saw the ground truth: a "
        "lower bound, not a competitor.\n\n"
     << header("Scenario", {"Constellation", "Strategy", "Views", "Found", "Time [s]", "Efficiency",
                            "Views / coverage", "Time / coverage"});
  const auto text = [](const std::optional<double>& v) {
    return v ? fixed(*v, 2) : std::string("-");
  };
  const auto value = [](const std::optional<double>& v) { return v ? fixed(*v, 4) : ""; };
  for (const auto& [scenario, constellation] : constellations)
    for (const evaluation::RunRecord& r : scoredRecords(runs, scenario, constellation)) {
      const bool oracle = isOracle(r.strategy);
      md << row(scenario,
                {std::to_string(constellation), r.strategy + (oracle ? " (oracle)" : ""),
                 std::to_string(r.views),
                 std::to_string(r.objects_found) + " / " + std::to_string(r.objects_total),
                 fixed(r.sim_time_s, 0), text(r.efficiency), text(r.views_vs_coverage),
                 text(r.time_vs_coverage)});
      csv << scenario << "," << constellation << "," << r.strategy << "," << (oracle ? 1 : 0) << ","
          << r.views << "," << r.objects_found << "," << r.objects_total << ","
          << fixed(r.sim_time_s, 4) << ","
          << (r.oracle_views ? std::to_string(*r.oracle_views) : "") << ","
          << value(r.oracle_time_s) << "," << value(r.efficiency) << ","
          << value(r.views_vs_coverage) << "," << value(r.time_vs_coverage) << "\n";
    }
  md << "\n";
}

void allRuns(const std::vector<ExperimentRun>& runs, std::ostringstream& md,
             std::ostringstream& csv, std::ostringstream& steps) {
  md << "## Every run\n\n"
     << header("Scenario", {"Constellation", "Strategy", "Seed", "Detection", "Outcome", "Views",
                            "Found", "Scenes complete", "Duration [min]", "Wall [s]",
                            "Distance [m]", "Presence right", "Brier"});
  csv << "scenario,constellation,strategy,seed,detection,outcome,views,found,objects,"
         "scenes_complete,scenes,sim_time_s,wall_time_s,duration_min,distance_m,"
         "presence_right,brier\n";
  steps << "scenario,constellation,strategy,seed,state,count,avg_sim_s,avg_wall_s\n";
  for (const auto& run : runs) {
    const RunReport& r = run.report;
    int right = 0;
    for (const auto& p : run.scene_presence) right += p.right();
    const auto brier = evaluation::brierScore(run.scene_presence);
    md << row(run.scenario,
              {std::to_string(run.constellation), run.strategy, std::to_string(run.seed),
               run.detection, outcomeName(r.outcome), std::to_string(r.views.size()),
               std::to_string(r.found.size()) + " / " + std::to_string(run.objects),
               std::to_string(completeScenes(r)) + " / " + std::to_string(r.scenes.size()),
               fixed(durationMin(r), 2), fixed(r.wall_time_s, 2), fixed(r.distance_m, 1),
               std::to_string(right) + " / " + std::to_string(run.scene_presence.size()),
               brier ? fixed(*brier, 3) : "-"});
    csv << run.scenario << "," << run.constellation << "," << run.strategy << "," << run.seed << ","
        << run.detection << "," << outcomeName(r.outcome) << "," << r.views.size() << ","
        << r.found.size() << "," << run.objects << "," << completeScenes(r) << ","
        << r.scenes.size() << "," << fixed(r.sim_time_s, 4) << "," << fixed(r.wall_time_s, 4) << ","
        << fixed(durationMin(r), 4) << "," << fixed(r.distance_m, 4) << "," << right << ","
        << (brier ? fixed(*brier, 4) : "") << "\n";
    for (const auto& [state, s] : r.states)
      steps << run.scenario << "," << run.constellation << "," << run.strategy << "," << run.seed
            << "," << state << "," << s.count << "," << fixed(avgSim(s), 4) << ","
            << fixed(avgWall(s), 4) << "\n";
  }
  md << "\n";
}

}  // namespace

ExperimentTables experimentTables(const std::vector<ExperimentRun>& runs) {
  std::ostringstream md, t1, t2, t3, loops, scores, all, steps;
  md << "# Experiments: the paper's Tables I-III\n\n"
     << "Written by `asr experiments` (docs/asr-loop.md, \"Experiments\"). Paper: Meissner et al. "
        "2016, Sec. VII-D.\n\n";
  table1(runs, md, t1);
  stepTable(runs, kTable2, md, t2);
  stepTable(runs, kTable3, md, t3);
  loopComparison(runs, md, loops);
  scoreTable(runs, md, scores);
  allRuns(runs, md, all, steps);
  return {md.str(),    t1.str(),     t2.str(),  t3.str(),
          loops.str(), scores.str(), all.str(), steps.str()};
}

}  // namespace asr::sim
