#include "sim/render/text_overlay.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <utility>

#include "sim/render/vector_canvas.h"

namespace asr::sim {
namespace {

CanvasColour toCanvas(Rgba8 c, double opacity = 1.0) {
  return {double(c.r), double(c.g), double(c.b), c.a * opacity};
}

struct Layout {
  double em;  // the font's size for cairo
  int line_px;
  int width;
  int height;
};

Layout layoutOf(const std::vector<TextLine>& lines, const TextPanelStyle& style) {
  if (style.font_px < 4 || style.panel_opacity < 0 || style.panel_opacity > 1) {
    throw std::invalid_argument("drawTextPanel: font_px must be >= 4, panel_opacity in [0, 1]");
  }
  Layout l;
  l.em = style.font_px / kCapHeightEm;
  l.line_px = static_cast<int>(std::lround(1.6 * style.font_px));
  double text_w = 0;
  for (const TextLine& line : lines) {
    text_w = std::max(text_w, textAdvance(line.text, l.em) +
                                  (line.swatch ? style.font_px + style.padding_px : 0));
  }
  l.width = static_cast<int>(std::ceil(text_w)) + 2 * style.padding_px;
  // The last line needs the capitals plus room for descenders, not a full line pitch.
  l.height = static_cast<int>(lines.size() - 1) * l.line_px +
             static_cast<int>(std::lround(1.35 * style.font_px)) + 2 * style.padding_px;
  return l;
}

void drawLines(VectorCanvas& canvas, const std::vector<TextLine>& lines, double x0, double y0,
               const Layout& l, const TextPanelStyle& style) {
  if (style.panel_opacity > 0)
    canvas.rectangle(x0, y0, l.width, l.height, toCanvas(style.panel, style.panel_opacity), 0,
                     true);
  double y = y0 + style.padding_px + style.font_px;  // baseline of the first line
  for (const TextLine& line : lines) {
    double x = x0 + style.padding_px;
    if (line.swatch) {
      canvas.rectangle(x, y - style.font_px, style.font_px, style.font_px, toCanvas(*line.swatch),
                       0, true);
      canvas.rectangle(x + 0.5, y - style.font_px + 0.5, style.font_px - 1, style.font_px - 1,
                       toCanvas(style.text), 1.0);
      x += style.font_px + style.padding_px;
    }
    canvas.text(line.text, {x, y}, l.em, toCanvas(style.text));
    y += l.line_px;
  }
}

// Draws the panel into the part of `image` it covers: that part is put on a canvas as a
// picture, the panel drawn over it and the result pasted back.
int drawOnImage(Image& image, const std::vector<TextLine>& lines, int x, int y, const Layout& l,
                const TextPanelStyle& style) {
  const int x0 = std::max(0, x), y0 = std::max(0, y);
  const int x1 = std::min(image.width, x + l.width), y1 = std::min(image.height, y + l.height);
  if (x1 <= x0 || y1 <= y0) return l.height;
  Image region(x1 - x0, y1 - y0);
  for (int row = y0; row < y1; ++row)
    std::copy_n(&image.rgba[4 * (static_cast<std::size_t>(row) * image.width + x0)],
                4 * region.width,
                &region.rgba[4 * static_cast<std::size_t>(row - y0) * region.width]);
  VectorCanvas canvas(region.width, region.height, std::nullopt);
  canvas.image(region, 0, 0, region.width, region.height);
  drawLines(canvas, lines, x - x0, y - y0, l, style);
  paste(image, canvas.raster(), x0, y0);
  return l.height;
}

}  // namespace

PanelSize measureTextPanel(const std::vector<TextLine>& lines, const TextPanelStyle& style) {
  if (lines.empty()) return {};
  const Layout l = layoutOf(lines, style);
  return {l.width, l.height};
}

int drawTextPanelAt(Image& image, const std::vector<TextLine>& lines, int x, int y,
                    const TextPanelStyle& style) {
  if (lines.empty() || image.width == 0 || image.height == 0) return 0;
  return drawOnImage(image, lines, x, y, layoutOf(lines, style), style);
}

int drawTextPanelAt(VectorCanvas& canvas, const std::vector<TextLine>& lines, double x, double y,
                    const TextPanelStyle& style) {
  if (lines.empty()) return 0;
  const Layout l = layoutOf(lines, style);
  drawLines(canvas, lines, x, y, l, style);
  return l.height;
}

int drawTextPanel(Image& image, const std::vector<TextLine>& lines, PanelCorner corner,
                  const TextPanelStyle& style, int margin_px) {
  if (lines.empty() || image.width == 0 || image.height == 0) return 0;
  const Layout l = layoutOf(lines, style);
  const bool right = corner == PanelCorner::TopRight || corner == PanelCorner::BottomRight;
  const bool bottom = corner == PanelCorner::BottomLeft || corner == PanelCorner::BottomRight;
  const int x = right ? std::max(0, image.width - margin_px - l.width) : margin_px;
  const int y = bottom ? std::max(0, image.height - margin_px - l.height) : margin_px;
  return drawOnImage(image, lines, x, y, l, style);
}

Image withLabels(LabelledImage picture) {
  for (const PictureLabel& l : picture.labels)
    drawTextPanelAt(picture.image, l.lines, l.x, l.y, l.style);
  return std::move(picture.image);
}

void drawLabels(VectorCanvas& canvas, const std::vector<PictureLabel>& labels) {
  for (const PictureLabel& l : labels) drawTextPanelAt(canvas, l.lines, l.x, l.y, l.style);
}

int captionFontPx(int height_px) { return std::max(7, height_px / 45); }

int markLabelFontPx(int height_px) { return std::max(8, height_px / 60); }

TextPanelStyle lightLabelStyle(int font_px) {
  TextPanelStyle style;
  style.font_px = font_px;
  style.padding_px = 2;
  style.text = kLabelInk;
  style.panel = {255, 255, 255, 255};
  style.panel_opacity = 0.8;
  return style;
}

}  // namespace asr::sim
