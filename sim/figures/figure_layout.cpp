#include "sim/figures/figure_layout.h"

#include <algorithm>
#include <stdexcept>

#include "sim/render/text_overlay.h"

namespace asr::sim {
namespace {

constexpr Rgba8 kPage{255, 255, 255, 255};

TextPanelStyle labelStyle(int panel_height) {
  TextPanelStyle s;
  s.font_px = std::max(9, captionFontPx(panel_height));
  s.text = {255, 255, 255, 255};
  s.panel = {20, 24, 32, 255};
  s.panel_opacity = 0.8;
  s.padding_px = std::max(3, s.font_px / 2);
  return s;
}

}  // namespace

Image composeFigure(const std::vector<FigurePanel>& panels, int columns, int gap_px) {
  if (panels.empty()) throw std::invalid_argument("composeFigure: no panels");
  if (columns < 1) throw std::invalid_argument("composeFigure: columns must be >= 1");
  int cell_w = 0, cell_h = 0;
  for (const FigurePanel& p : panels) {
    cell_w = std::max(cell_w, p.image.width);
    cell_h = std::max(cell_h, p.image.height);
  }
  const int count = static_cast<int>(panels.size());
  const int cols = std::min(columns, count);
  const int rows = (count + cols - 1) / cols;
  Image page(cols * cell_w + (cols + 1) * gap_px, rows * cell_h + (rows + 1) * gap_px, kPage);
  int number = 0;
  for (int i = 0; i < count; ++i) {
    const Image& img = panels[i].image;
    const int x0 = gap_px + (i % cols) * (cell_w + gap_px);
    const int y0 = gap_px + (i / cols) * (cell_h + gap_px);
    Image tile = img;
    if (panels[i].numbered) {
      const std::string n = std::to_string(++number);
      const std::string title = panels[i].title.empty() ? n : n + ": " + panels[i].title;
      drawTextPanel(tile, {TextLine(title)}, PanelCorner::TopLeft, labelStyle(cell_h), 6);
    }
    paste(page, tile, x0 + (cell_w - img.width) / 2, y0 + (cell_h - img.height) / 2);
  }
  return page;
}

Image withLegendBeside(const Image& figure, const Image& legend, int gap_px) {
  const int height = std::max(figure.height, legend.height + 2 * gap_px);
  Image page(figure.width + legend.width + gap_px, height, kPage);
  paste(page, figure, 0, (height - figure.height) / 2);
  paste(page, legend, figure.width, (height - legend.height) / 2);
  return page;
}

}  // namespace asr::sim
