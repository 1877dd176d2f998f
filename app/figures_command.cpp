// `asr figures [--scenarios DIR] [--seed S] [--panel-width PX] [--format png,svg,pdf] [--dpi N]
// [--out DIR]`: runs the shipped scenarios C1 and C2 with the simulated robot and writes
// analogues of the paper's Figs. 4-9 as DIR/fig4.<ext> .. fig9.<ext>, laid out at the paper's
// column or text width, each with a caption DIR/figN.txt (docs/rendering.md, "Figures").
// Every figure is rendered before any file is written. Progress on stderr, the paths written on
// stdout.
#include <chrono>
#include <iostream>
#include <memory>

#include "app/commands.h"
#include "sim/figures/paper_figures.h"
#include "sim/io/yaml/diagnostic.h"

namespace asr::app {
namespace {

struct FiguresOptions {
  sim::FigureOptions figures;
  std::string out_dir = "out/figures";
  std::string formats = "png";
  double dpi = 300;
};

int run(const FiguresOptions& opt) {
  const auto t0 = std::chrono::steady_clock::now();
  std::vector<sim::Figure> figures;
  std::vector<sim::FigureFormat> formats;
  try {
    formats = sim::parseFigureFormats(opt.formats);
    figures = sim::makePaperFigures(
        opt.figures, [](const std::string& line) { std::cerr << "asr figures: " << line << "\n"; });
  } catch (const sim::ScenarioError& e) {
    for (const auto& d : e.diagnostics()) std::cerr << d.str() << "\n";
    return kInvalidInput;
  } catch (const std::invalid_argument& e) {
    std::cerr << "asr figures: " << e.what() << "\n";
    return kInvalidInput;
  }
  for (const std::string& path : sim::writeFigures(figures, opt.out_dir, formats, opt.dpi))
    std::cout << path << "\n";
  std::cerr << "asr figures: " << figures.size() << " figures in "
            << std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count()
            << " s wall\n";
  return kOk;
}

}  // namespace

void addFiguresCommand(CLI::App& cli, int& exit_code) {
  auto* cmd =
      cli.add_subcommand("figures", "Regenerate analogues of the paper's Figs. 4-9 from C1 and C2");
  auto opt = std::make_shared<FiguresOptions>();
  cmd->add_option("--scenarios", opt->figures.scenarios_dir,
                  "Folder with C1.yaml and C2.yaml (default: scenarios)");
  cmd->add_option("--seed", opt->figures.seed, "Seed of every run (default: 1)");
  cmd->add_option("--panel-width", opt->figures.panel_width,
                  "Width of one panel in pixels, height 5/8 of it (default: 800)")
      ->check(CLI::Range(160, 4096));
  cmd->add_option("--format", opt->formats,
                  "Files of every figure, comma-separated from png, svg, pdf (default: png)");
  cmd->add_option("--dpi", opt->dpi,
                  "Pixels per inch of the PNGs; figures are laid out in points (default: 300)")
      ->check(CLI::Range(36.0, 1200.0));
  cmd->add_option("--out,-o", opt->out_dir, "Output folder (default: out/figures)");
  cmd->callback([opt, &exit_code] {
    try {
      exit_code = run(*opt);
    } catch (const std::exception& e) {
      std::cerr << "asr figures: " << e.what() << "\n";
      exit_code = kRuntimeFailure;
    }
  });
}

}  // namespace asr::app
