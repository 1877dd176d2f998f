#include "sim/figures/figure_layout.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace asr::sim {
namespace {

constexpr CanvasColour kTitleColour{double(kPanelText.r), double(kPanelText.g),
                                    double(kPanelText.b), 255};

TextPanelStyle legendStyle(const FigurePage& page) {
  TextPanelStyle style;
  style.font_px = std::max(4, static_cast<int>(std::lround(kCapHeightEm * page.font_pt)));
  style.text = kPanelText;
  style.panel = kPanelPaper;
  style.panel_opacity = 1.0;
  style.padding_px = 4;
  return style;
}

double lineHeight(const FigurePage& page) { return 1.25 * page.font_pt; }

// `title` cut to fit `width` at `size`, ending in an ellipsis when cut.
std::string fitted(const std::string& title, double size, double width) {
  if (textAdvance(title, size) <= width) return title;
  std::string cut = title;
  while (!cut.empty() && textAdvance(cut + "\u2026", size) > width) {
    // Drop the last character whole: its UTF-8 continuation bytes, then its lead byte.
    while (!cut.empty() && (static_cast<unsigned char>(cut.back()) & 0xC0) == 0x80) cut.pop_back();
    if (!cut.empty()) cut.pop_back();
  }
  return cut + "\u2026";
}

// `title` in at most two lines of `width` at `size`, broken between words (the second cut with
// an ellipsis if it is still too long).
std::vector<std::string> wrapped(const std::string& title, double size, double width) {
  if (textAdvance(title, size) <= width) return {title};
  std::size_t best = std::string::npos;  // the last space where the first line still fits
  for (std::size_t at = title.find(' '); at != std::string::npos; at = title.find(' ', at + 1)) {
    if (textAdvance(title.substr(0, at), size) > width) break;
    best = at;
  }
  if (best == std::string::npos) return {fitted(title, size, width)};
  return {title.substr(0, best), fitted(title.substr(best + 1), size, width)};
}

}  // namespace

int labelFontPx(const FigurePage& page, int picture_width_px, double panel_width_pt) {
  const double cap_pt = kCapHeightEm * (page.font_pt - 1);
  return std::max(4, static_cast<int>(std::lround(cap_pt * picture_width_px / panel_width_pt)));
}

FigureGrid figureGrid(const FigurePage& page, int count, int columns, double panel_aspect,
                      const std::vector<TextLine>& legend) {
  if (count < 1 || columns < 1)
    throw std::invalid_argument("composeFigure: at least one panel and one column");
  FigureGrid grid;
  grid.columns = std::min(columns, count);
  const PanelSize lsize = measureTextPanel(legend, legendStyle(page));
  const auto widthWith = [&](double legend_w) {
    return (page.width_pt - legend_w - (grid.columns - 1) * page.gap_pt) / grid.columns;
  };
  grid.panel_width_pt = widthWith(0);
  const bool empty_cell = count % grid.columns != 0;
  grid.legend_in_cell = !legend.empty() && empty_cell && lsize.width <= grid.panel_width_pt &&
                        lsize.height <= lineHeight(page) + grid.panel_width_pt / panel_aspect;
  if (!legend.empty() && !grid.legend_in_cell)
    grid.panel_width_pt = widthWith(lsize.width + page.gap_pt);
  if (grid.panel_width_pt < 4 * page.font_pt) {
    throw std::invalid_argument("composeFigure: a page " + std::to_string(page.width_pt) +
                                " pt wide has no room for " + std::to_string(grid.columns) +
                                " panels and the legend");
  }
  return grid;
}

VectorCanvas composeFigure(const std::vector<FigurePanel>& panels, int columns,
                           const FigurePage& page, const std::vector<TextLine>& legend) {
  if (panels.empty()) throw std::invalid_argument("composeFigure: no panels");
  for (const FigurePanel& p : panels)
    if (p.picture.image.width == 0 || p.picture.image.height == 0)
      throw std::invalid_argument("composeFigure: a panel has an empty picture");
  const Image& first = panels.front().picture.image;
  const int count = static_cast<int>(panels.size());
  const FigureGrid grid =
      figureGrid(page, count, columns, static_cast<double>(first.width) / first.height, legend);
  const int cols = grid.columns;
  const double cell_w = grid.panel_width_pt;

  // Each row as tall as its tallest panel plus its longest title.
  const int rows = (count + cols - 1) / cols;
  std::vector<std::vector<std::string>> titles;
  std::vector<double> row_h(rows, 0.0), title_h(rows, 0.0);
  for (int i = 0; i < count; ++i) {
    const std::string n = std::to_string(i + 1);
    titles.push_back(
        wrapped(panels[i].title.empty() ? n : n + ": " + panels[i].title, page.font_pt, cell_w));
    title_h[i / cols] =
        std::max(title_h[i / cols], lineHeight(page) * titles.back().size() + 0.25 * page.font_pt);
  }
  for (int i = 0; i < count; ++i) {
    const Image& image = panels[i].picture.image;
    row_h[i / cols] =
        std::max(row_h[i / cols], title_h[i / cols] + cell_w * image.height / image.width);
  }
  double grid_h = (rows - 1) * page.gap_pt;
  for (const double h : row_h) grid_h += h;

  const TextPanelStyle lstyle = legendStyle(page);
  const PanelSize lsize = measureTextPanel(legend, lstyle);
  const bool beside = !legend.empty() && !grid.legend_in_cell;
  const double height = std::max(grid_h, beside ? static_cast<double>(lsize.height) : 0.0);
  VectorCanvas canvas(static_cast<int>(std::ceil(page.width_pt)),
                      static_cast<int>(std::ceil(height)));
  const double top = (height - grid_h) / 2;
  double y = top;
  for (int row = 0; row < rows; ++row) {
    for (int col = 0; col < cols && row * cols + col < count; ++col) {
      const int i = row * cols + col;
      const FigurePanel& p = panels[i];
      const double x = col * (cell_w + page.gap_pt);
      for (std::size_t k = 0; k < titles[i].size(); ++k)
        canvas.text(titles[i][k], {x, y + page.font_pt + k * lineHeight(page)}, page.font_pt,
                    kTitleColour);
      canvas.pushTransform(x, y + title_h[row], cell_w / p.picture.image.width);
      canvas.image(p.picture.image, 0, 0, p.picture.image.width, p.picture.image.height);
      drawLabels(canvas, p.picture.labels);
      canvas.popTransform();
    }
    if (row + 1 < rows) y += row_h[row] + page.gap_pt;
  }
  if (grid.legend_in_cell) {  // the first empty cell of the last row, its top at the titles'
    const double x = (count % cols) * (cell_w + page.gap_pt);
    drawTextPanelAt(canvas, legend, x, y, lstyle);
  } else if (beside) {
    drawTextPanelAt(canvas, legend, page.width_pt - lsize.width, (height - lsize.height) / 2,
                    lstyle);
  }
  return canvas;
}

}  // namespace asr::sim
