#pragma once
// A figure as the paper lays them out: panels in a grid, each numbered in its top-left corner
// with a one-line title ("1: first NBV ..."), on a white page.

#include <string>
#include <vector>

#include "sim/render/image.h"

namespace asr::sim {

struct FigurePanel {
  Image image;
  std::string title;     // drawn after the panel's number; may be empty
  bool numbered = true;  // false: no label at all (a legend), and no number used up
};

// The panels row by row, `columns` per row, `gap_px` apart; each cell is as large as the largest
// panel, smaller panels are centred in it. Throws std::invalid_argument for no panels or
// columns < 1.
Image composeFigure(const std::vector<FigurePanel>& panels, int columns, int gap_px = 8);

// `figure` with `legend` at its right, `gap_px` apart and centred in height: a legend of its own
// size rather than a grid cell as large as a panel.
Image withLegendBeside(const Image& figure, const Image& legend, int gap_px = 8);

}  // namespace asr::sim
