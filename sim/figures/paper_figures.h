#pragma once
// Analogues of the paper's Figs. 4-9 from runs of the shipped scenarios C1 and C2 with the
// simulated robot (`asr figures`, docs/rendering.md "Figures"). Each figure is laid out in points
// at the paper's column or text width (figure_layout.h), numbered panels of 3-D renders with
// their titles, labels and legend as text, written as PNG, SVG and/or PDF, plus a plain-text
// caption that says what every panel shows and which run it comes from.

#include <cstdint>
#include <functional>
#include <string>
#include <vector>

#include "sim/render/vector_canvas.h"

namespace asr::sim {

struct FigureOptions {
  std::string scenarios_dir = "scenarios";  // holds C1.yaml and C2.yaml
  std::uint64_t seed = 1;                   // of every run
  int panel_width = 800;                    // px of each 3-D render; panels are 5/8 as high
};

struct Figure {
  std::string name;     // "fig4" .. "fig9"
  VectorCanvas canvas;  // in points
  std::string caption;  // several lines of text
};

// Loads both scenarios (throwing sim::ScenarioError for bad files before any run), runs ASR in
// constellations 1, 2 (C1) and 3, 4, 5 (C2) and the uninformed search in 1 and 3, and renders
// the six figures. `progress` (if set) receives one line per run. Throws std::invalid_argument
// for a panel width below 160 px and std::runtime_error if a run lacks what a figure needs (no
// NBV step at all).
std::vector<Figure> makePaperFigures(const FigureOptions& options,
                                     const std::function<void(const std::string&)>& progress = {});

// Writes DIR/<name>.<ext> for every format (a PNG at `dpi` pixels per inch) and DIR/<name>.txt
// for every figure (creating DIR) and returns the paths in that order.
std::vector<std::string> writeFigures(const std::vector<Figure>& figures, const std::string& dir,
                                      const std::vector<FigureFormat>& formats, double dpi);

}  // namespace asr::sim
