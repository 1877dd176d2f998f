#include "sim/render/text_overlay.h"

#include <algorithm>
#include <opencv2/core.hpp>
#include <opencv2/imgproc.hpp>
#include <stdexcept>

namespace asr::sim {
namespace {

constexpr int kFont = cv::FONT_HERSHEY_SIMPLEX;

cv::Scalar toScalar(Rgba8 c) { return cv::Scalar(c.r, c.g, c.b, c.a); }  // Image is RGBA

// Blends opaque `color` over the rectangle with `opacity`; rendered images are opaque, so
// their alpha stays 255.
void blendRect(cv::Mat& rgba, cv::Rect rect, Rgba8 color, double opacity) {
  rect &= cv::Rect(0, 0, rgba.cols, rgba.rows);
  if (rect.empty()) return;
  cv::Mat roi = rgba(rect);
  const cv::Mat fill(roi.size(), roi.type(), cv::Scalar(color.r, color.g, color.b, 255));
  cv::addWeighted(fill, opacity, roi, 1.0 - opacity, 0.0, roi);
}

struct Layout {
  double scale;
  int thickness;
  int line_px;
  int width;
  int height;
};

Layout layoutOf(const std::vector<TextLine>& lines, const TextPanelStyle& style) {
  if (style.font_px < 4 || style.panel_opacity < 0 || style.panel_opacity > 1) {
    throw std::invalid_argument("drawTextPanel: font_px must be >= 4, panel_opacity in [0, 1]");
  }
  Layout l;
  // Hershey Simplex is about 22 px tall at scale 1; thicker strokes for large text.
  l.scale = style.font_px / 22.0;
  l.thickness = style.font_px >= 18 ? 2 : 1;
  l.line_px = style.font_px * 3 / 2;
  int text_w = 0;
  for (const TextLine& line : lines) {
    int baseline = 0;
    const cv::Size size = cv::getTextSize(line.text, kFont, l.scale, l.thickness, &baseline);
    // Anti-aliased strokes reach about a stroke width past what getTextSize reports.
    text_w = std::max(text_w, size.width + l.thickness + 1 +
                                  (line.swatch ? style.font_px + style.padding_px : 0));
  }
  l.width = text_w + 2 * style.padding_px;
  // The last line needs the font height plus room for descenders, not a full line pitch.
  l.height =
      static_cast<int>(lines.size() - 1) * l.line_px + style.font_px * 4 / 3 + 2 * style.padding_px;
  return l;
}

void drawLines(cv::Mat& rgba, const std::vector<TextLine>& lines, int x0, int y0, const Layout& l,
               const TextPanelStyle& style) {
  blendRect(rgba, cv::Rect(x0, y0, l.width, l.height), style.panel, style.panel_opacity);
  int y = y0 + style.padding_px + style.font_px;  // baseline of the first line
  for (const TextLine& line : lines) {
    int x = x0 + style.padding_px;
    if (line.swatch) {
      const cv::Rect box(x, y - style.font_px, style.font_px, style.font_px);
      cv::rectangle(rgba, box, toScalar(*line.swatch), cv::FILLED);
      cv::rectangle(rgba, box, toScalar(style.text), 1);
      x += style.font_px + style.padding_px;
    }
    cv::putText(rgba, line.text, cv::Point(x, y), kFont, l.scale, toScalar(style.text), l.thickness,
                cv::LINE_AA);
    y += l.line_px;
  }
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
  const Layout l = layoutOf(lines, style);
  cv::Mat rgba(image.height, image.width, CV_8UC4, image.rgba.data());
  drawLines(rgba, lines, x, y, l, style);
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
  cv::Mat rgba(image.height, image.width, CV_8UC4, image.rgba.data());
  drawLines(rgba, lines, x, y, l, style);
  return l.height;
}

int captionFontPx(int height_px) { return std::max(7, height_px / 45); }

TextPanelStyle lightLabelStyle(int font_px) {
  TextPanelStyle style;
  style.font_px = font_px;
  style.padding_px = 2;
  style.text = {35, 35, 35, 255};
  style.panel = {255, 255, 255, 255};
  style.panel_opacity = 0.8;
  return style;
}

}  // namespace asr::sim
