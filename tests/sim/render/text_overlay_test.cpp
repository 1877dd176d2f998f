// Captions: panels where they are asked for, text that fits its measured size, and layouts that
// keep the picture untouched (sim/render/text_overlay.h, snapshot_layout.h).
#include "sim/render/text_overlay.h"

#include <gtest/gtest.h>

#include "sim/render/snapshot_layout.h"
#include "sim/render/vector_canvas.h"

namespace asr::sim {
namespace {

const Rgba8 kWhite{255, 255, 255, 255};

// Bounding box of pixels that differ from white: {x0, y0, x1, y1}, or all -1.
std::array<int, 4> changedBounds(const Image& image) {
  std::array<int, 4> b{-1, -1, -1, -1};
  for (int y = 0; y < image.height; ++y)
    for (int x = 0; x < image.width; ++x)
      if (!(image.at(x, y) == kWhite)) {
        if (b[0] < 0) b = {x, y, x, y};
        b = {std::min(b[0], x), std::min(b[1], y), std::max(b[2], x), std::max(b[3], y)};
      }
  return b;
}

TEST(TextOverlay, PanelSitsInItsCornerWithTheMeasuredSize) {
  const std::vector<TextLine> lines{{"Step 1"}, {"NBV", Rgba8{20, 60, 240, 255}}};
  TextPanelStyle style;
  const PanelSize size = measureTextPanel(lines, style);
  EXPECT_GT(size.width, 0);
  EXPECT_GT(size.height, style.font_px * 2);
  for (PanelCorner corner : {PanelCorner::TopLeft, PanelCorner::BottomRight}) {
    Image image(400, 200, kWhite);
    EXPECT_EQ(drawTextPanel(image, lines, corner, style, 5), size.height);
    const auto b = changedBounds(image);
    if (corner == PanelCorner::TopLeft) {
      EXPECT_EQ(b[0], 5);
      EXPECT_EQ(b[1], 5);
    } else {
      EXPECT_EQ(b[2], 400 - 5 - 1);
      EXPECT_EQ(b[3], 200 - 5 - 1);
    }
    EXPECT_EQ(b[2] - b[0] + 1, size.width);
    EXPECT_EQ(b[3] - b[1] + 1, size.height);
    EXPECT_EQ(image.at(0, 0).a, 255);
  }
}

TEST(TextOverlay, APanelOnACanvasIsThePanelOnAnImage) {
  const std::vector<TextLine> lines{{"Step 1"}, {"NBV", Rgba8{20, 60, 240, 255}}};
  const TextPanelStyle style;
  Image image(300, 120, kWhite);
  const int drawn = drawTextPanelAt(image, lines, 20, 10, style);
  VectorCanvas canvas(300, 120);
  EXPECT_EQ(drawTextPanelAt(canvas, lines, 20, 10, style), drawn);
  EXPECT_EQ(canvas.raster(), image);
  // The swatch is drawn in its colour.
  int swatch = 0;
  for (int y = 0; y < image.height; ++y)
    for (int x = 0; x < image.width; ++x) swatch += image.at(x, y) == Rgba8{20, 60, 240, 255};
  EXPECT_GT(swatch, 4 * 4);
}

TEST(TextOverlay, APanelPartlyOutsideTheImageIsCutOff) {
  const std::vector<TextLine> lines{{"a label past the right edge"}};
  Image image(60, 40, kWhite);
  EXPECT_GT(drawTextPanelAt(image, lines, 30, -5, lightLabelStyle(10)), 0);
  // The white label panel leaves white white: the text starts a padding in.
  EXPECT_EQ(changedBounds(image)[0], 30 + lightLabelStyle(10).padding_px);
  EXPECT_EQ(changedBounds(image)[1], 0);
  Image untouched(60, 40, kWhite);
  drawTextPanelAt(untouched, lines, 100, 100, lightLabelStyle(10));
  EXPECT_EQ(untouched, Image(60, 40, kWhite));
}

TEST(TextOverlay, LongerTextNeedsMoreRoom) {
  TextPanelStyle style;
  const PanelSize one = measureTextPanel({{"abc"}}, style);
  EXPECT_GT(measureTextPanel({{"abcdef"}}, style).width, one.width);
  EXPECT_GT(measureTextPanel({{"abc"}, {"abc"}}, style).height, one.height);
  EXPECT_GT(measureTextPanel({{"abc", kWhite}}, style).width, one.width);  // the swatch
  style.font_px = 32;
  EXPECT_GT(measureTextPanel({{"abc"}}, style).width, one.width);
  EXPECT_EQ(measureTextPanel({}, style).width, 0);
}

TEST(TextOverlay, RejectsBadStyles) {
  Image image(50, 50, kWhite);
  TextPanelStyle style;
  style.font_px = 3;
  EXPECT_THROW(drawTextPanel(image, {{"x"}}, PanelCorner::TopLeft, style), std::invalid_argument);
  style.font_px = 12;
  style.panel_opacity = 1.5;
  EXPECT_THROW(drawTextPanel(image, {{"x"}}, PanelCorner::TopLeft, style), std::invalid_argument);
}

TEST(SnapshotLayout, ColumnAndStripKeepThePicture) {
  Image picture(224, 180, Rgba8{10, 200, 30, 255});
  const Image column = captionColumnCanvas({picture, {}}, captionColumnWidth(320), {{"caption"}},
                                           {{"legend", kWhite}})
                           .raster();
  EXPECT_EQ(column.width, 320);
  EXPECT_EQ(column.height, 180);
  for (int y = 0; y < 180; y += 7)
    for (int x = 0; x < 224; x += 7) ASSERT_EQ(column.at(x, y), picture.at(x, y));
  // Caption text at the column's top, legend at its bottom, nothing in between.
  const auto inkIn = [&](int y0, int y1) {
    int n = 0;
    for (int y = y0; y < y1; ++y)
      for (int x = 224; x < 320; ++x) n += column.at(x, y) == column.at(319, 90) ? 0 : 1;
    return n;
  };
  EXPECT_GT(inkIn(0, 20), 5);
  EXPECT_EQ(inkIn(60, 120), 0);
  EXPECT_GT(inkIn(160, 180), 5);

  const Image strip = captionStripCanvas(picture, {{"a"}, {"b"}}).raster();
  EXPECT_EQ(strip.width, 224);
  EXPECT_EQ(strip.height, 180 + captionStripHeight(224, 2));
  EXPECT_GT(captionStripHeight(224, 2), captionStripHeight(224, 1));
  for (int x = 0; x < 224; x += 5) ASSERT_EQ(strip.at(x, 179), picture.at(x, 179));
}

// A caption line wider than 200 px at the 16 px font of a 720 px picture shrinks to fit.
TEST(SnapshotLayout, LongLinesShrinkToFitTheColumn) {
  const std::vector<TextLine> long_line{{"searched: box_yellow, box_red."}};
  TextPanelStyle at16;
  at16.font_px = captionFontPx(720);
  ASSERT_GT(measureTextPanel(long_line, at16).width, 200);
  const Image out = captionColumnCanvas({Image(100, 720, kWhite), {}}, 200, long_line, {}).raster();
  int ink = 0, ink_at_edge = 0;
  for (int y = 0; y < 40; ++y)
    for (int x = 100; x < 300; ++x) {
      const bool dark = out.at(x, y).r < 128;
      ink += dark ? 1 : 0;
      ink_at_edge += dark && x >= 297 ? 1 : 0;
    }
  EXPECT_GT(ink, 100);
  EXPECT_EQ(ink_at_edge, 0);
}

}  // namespace
}  // namespace asr::sim
