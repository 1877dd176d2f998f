#include "sim/render/snapshot_layout.h"

#include <algorithm>

namespace asr::sim {
namespace {

constexpr int kMinFontPx = 7;

TextPanelStyle columnStyle(int font_px) {
  TextPanelStyle s;
  s.font_px = font_px;
  s.text = kPanelText;
  s.panel = kPanelPaper;
  s.panel_opacity = 1.0;
  s.padding_px = std::max(3, font_px / 2);
  return s;
}

// The largest font up to `font_px` whose panel for `lines` is at most `width` wide.
TextPanelStyle fitted(const std::vector<TextLine>& lines, int font_px, int width) {
  TextPanelStyle s = columnStyle(font_px);
  while (s.font_px > kMinFontPx && measureTextPanel(lines, s).width > width) {
    s = columnStyle(s.font_px - 1);
  }
  return s;
}

// The font for strip captions under an image this wide: 640 px gives 14 px.
int stripFontPx(int image_width) { return std::max(kMinFontPx, image_width / 45); }

}  // namespace

int captionColumnWidth(int image_width) { return image_width * 3 / 10; }

VectorCanvas captionColumnCanvas(const LabelledImage& picture, int column_width,
                                 const std::vector<TextLine>& caption,
                                 const std::vector<TextLine>& legend) {
  const Image& image = picture.image;
  VectorCanvas out(
      image.width + column_width, image.height,
      CanvasColour{double(kPanelPaper.r), double(kPanelPaper.g), double(kPanelPaper.b), 255});
  out.image(image, 0, 0, image.width, image.height);
  drawLabels(out, picture.labels);
  const int font = captionFontPx(image.height);
  const int x = image.width;
  const TextPanelStyle caption_style = fitted(caption, font, column_width);
  drawTextPanelAt(out, caption, x, 0, caption_style);
  // The legend uses a smaller font than the caption, and never a larger one.
  const TextPanelStyle legend_style =
      fitted(legend, std::min(caption_style.font_px, font * 4 / 5), column_width);
  const int legend_h = measureTextPanel(legend, legend_style).height;
  drawTextPanelAt(out, legend, x, std::max(0, image.height - legend_h), legend_style);
  return out;
}

int captionStripHeight(int image_width, int lines) {
  if (lines <= 0) return 0;
  std::vector<TextLine> probe(static_cast<std::size_t>(lines), TextLine{"x"});
  return measureTextPanel(probe, columnStyle(stripFontPx(image_width))).height;
}

VectorCanvas captionStripCanvas(const Image& picture, const std::vector<TextLine>& caption) {
  const int strip = captionStripHeight(picture.width, static_cast<int>(caption.size()));
  VectorCanvas out(
      picture.width, picture.height + strip,
      CanvasColour{double(kPanelPaper.r), double(kPanelPaper.g), double(kPanelPaper.b), 255});
  out.image(picture, 0, 0, picture.width, picture.height);
  drawTextPanelAt(out, caption, 0, picture.height,
                  fitted(caption, stripFontPx(picture.width), picture.width));
  return out;
}

}  // namespace asr::sim
