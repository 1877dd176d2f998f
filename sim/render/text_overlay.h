#pragma once
// Captions and legends drawn into a rendered Image or onto a VectorCanvas (cairo, DejaVu Sans):
// lines of text, each with an optional colour swatch, on a translucent panel.

#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "sim/render/image.h"

namespace asr::sim {

class VectorCanvas;

struct TextLine {
  // Implicit, so lists of lines read {"text"} or {"text", swatch}.
  TextLine(std::string text_, std::optional<Rgba8> swatch_ = std::nullopt)
      : text(std::move(text_)), swatch(swatch_) {}

  std::string text;
  std::optional<Rgba8> swatch;  // a small filled square before the text (legend entries)
};

struct TextPanelStyle {
  int font_px = 16;  // cap height of the font, pixels (>= 4)
  Rgba8 text{255, 255, 255, 255};
  Rgba8 panel{20, 24, 32, 255};
  double panel_opacity = 0.72;  // in [0, 1]
  int padding_px = 6;
};

enum class PanelCorner { TopLeft, TopRight, BottomLeft, BottomRight };

// Draws `lines` on a panel that fits them, in `corner` of the image, `margin_px` from its edges;
// text past the image's width is cut off. Returns the panel's height in pixels (0 for no lines).
int drawTextPanel(Image& image, const std::vector<TextLine>& lines, PanelCorner corner,
                  const TextPanelStyle& style, int margin_px = 8);

// The size in pixels of the panel drawTextPanel would draw for `lines`.
struct PanelSize {
  int width = 0;
  int height = 0;
};
PanelSize measureTextPanel(const std::vector<TextLine>& lines, const TextPanelStyle& style);

// The same with the panel's top-left corner at pixel (x, y).
int drawTextPanelAt(Image& image, const std::vector<TextLine>& lines, int x, int y,
                    const TextPanelStyle& style);
// On a canvas, in its units (a vector file keeps the text as text).
int drawTextPanelAt(VectorCanvas& canvas, const std::vector<TextLine>& lines, double x, double y,
                    const TextPanelStyle& style);

// Font size for an image `height_px` tall: readable at 720 px and still legible at 240 px.
int captionFontPx(int height_px);
// Cap height of the small marks over a picture `height_px` tall: the top view's grid values,
// overview.png's metre marks and object names.
int markLabelFontPx(int height_px);

// Dark text on the light grey of caption columns and legends.
inline constexpr Rgba8 kPanelText{25, 28, 34, 255};
inline constexpr Rgba8 kPanelPaper{243, 244, 246, 255};
// The ink of lightLabelStyle's text (and of overview.png's leader lines).
inline constexpr Rgba8 kLabelInk{35, 35, 35, 255};

// A label over a picture, in the picture's pixels, kept apart from them: a figure draws it as
// text over the embedded picture (drawLabels), a PNG of its own has it drawn in (withLabels).
struct PictureLabel {
  std::vector<TextLine> lines;
  int x = 0;  // the panel's top-left corner
  int y = 0;
  TextPanelStyle style;
};

struct LabelledImage {
  Image image;
  std::vector<PictureLabel> labels;
};

// The picture with its labels drawn into it.
Image withLabels(LabelledImage picture);

// The labels on a canvas whose units are the picture's pixels (under VectorCanvas::pushTransform
// when the picture is scaled).
void drawLabels(VectorCanvas& canvas, const std::vector<PictureLabel>& labels);

// Dark text on a small, mostly opaque white panel: labels drawn over a picture (axis ticks,
// colour-bar values) that stay readable on any background.
TextPanelStyle lightLabelStyle(int font_px);

}  // namespace asr::sim
