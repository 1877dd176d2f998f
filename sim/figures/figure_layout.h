#pragma once
// A figure as the paper lays them out, in points on a page of a set width (the two-column
// layout's column or text width): panels in a grid, each under its numbered title ("1: first
// NBV ...", wrapped onto a second line when long), an optional legend in an empty cell or beside
// them, every text real text in the vector files.
// The panels are 3-D renders, embedded as pictures; their labels are drawn as text over them.

#include <string>
#include <vector>

#include "sim/render/text_overlay.h"
#include "sim/render/vector_canvas.h"

namespace asr::sim {

// IEEEtran's two-column page (the paper's, IROS 2016): a column is 252 pt wide, the text 516 pt.
inline constexpr double kColumnWidthPt = 252;
inline constexpr double kTextWidthPt = 516;

struct FigurePage {
  double width_pt = kTextWidthPt;
  int font_pt = 8;  // titles and legend, the size of the paper's captions
  double gap_pt = 4;
};

struct FigurePanel {
  LabelledImage picture;
  std::string title;  // drawn after the panel's number; may be empty
};

// The cap height in a picture `picture_width_px` wide that reads as the page's label size
// (1 pt below its font) once the picture is scaled to `panel_width_pt`.
int labelFontPx(const FigurePage& page, int picture_width_px, double panel_width_pt);

// Where the legend goes: in the grid's first empty cell when the last row has one and the legend
// fits it, else at the right of the grid, centred in height (the panels narrower for it).
struct FigureGrid {
  int columns = 1;
  double panel_width_pt = 0;
  bool legend_in_cell = false;
};

// The grid for `count` panels of aspect `panel_aspect` (width / height), `columns` a row, with
// `legend` (may be empty). Throws std::invalid_argument for count or columns < 1, or a page too
// narrow for them.
FigureGrid figureGrid(const FigurePage& page, int count, int columns, double panel_aspect,
                      const std::vector<TextLine>& legend);

// The panels row by row as figureGrid lays them out, each scaled to its panel width (the first
// panel's aspect sets the grid). Throws std::invalid_argument for no panels, an empty picture
// or what figureGrid rejects.
VectorCanvas composeFigure(const std::vector<FigurePanel>& panels, int columns,
                           const FigurePage& page, const std::vector<TextLine>& legend = {});

}  // namespace asr::sim
