// composeFigure: the grid of panels, their numbers and misuse.
#include "sim/figures/figure_layout.h"

#include <gtest/gtest.h>

namespace asr::sim {
namespace {

constexpr Rgba8 kRed{200, 20, 20, 255};
constexpr Rgba8 kWhite{255, 255, 255, 255};

TEST(FigureLayout, PanelsFillRowsWithGaps) {
  const Image panel(100, 60, kRed);
  const Image fig = composeFigure({{panel, "a"}, {panel, "b"}, {panel, "c"}}, 2, 8);
  EXPECT_EQ(fig.width, 2 * 100 + 3 * 8);
  EXPECT_EQ(fig.height, 2 * 60 + 3 * 8);
  EXPECT_EQ(fig.at(4, 4), kWhite);                               // the gap
  EXPECT_EQ(fig.at(8 + 99, 8 + 59), kRed);                       // panel 1, bottom-right corner
  EXPECT_EQ(fig.at(2 * 8 + 100 + 50, 8 + 50), kRed);             // panel 2
  EXPECT_EQ(fig.at(8 + 50, 2 * 8 + 60 + 50), kRed);              // panel 3, second row
  EXPECT_EQ(fig.at(2 * 8 + 100 + 50, 2 * 8 + 60 + 30), kWhite);  // no fourth panel
}

TEST(FigureLayout, NumberedPanelsGetALabelUnnumberedOnesDoNot) {
  const Image panel(200, 120, kRed);
  const Image fig = composeFigure({{panel, "first"}, {panel, "", false}}, 2, 0);
  int label_pixels = 0, legend_pixels = 0;
  for (int y = 0; y < 30; ++y)
    for (int x = 0; x < 100; ++x) {
      label_pixels += fig.at(x, y) == kRed ? 0 : 1;
      legend_pixels += fig.at(200 + x, y) == kRed ? 0 : 1;
    }
  EXPECT_GT(label_pixels, 200);
  EXPECT_EQ(legend_pixels, 0);
}

TEST(FigureLayout, SmallerPanelsAreCentredInTheirCell) {
  const Image big(100, 100, kRed), small(50, 50, kRed);
  const Image fig = composeFigure({{big, "", false}, {small, "", false}}, 2, 0);
  EXPECT_EQ(fig.at(100 + 10, 10), kWhite);
  EXPECT_EQ(fig.at(100 + 50, 50), kRed);
}

TEST(FigureLayout, RejectsMisuse) {
  EXPECT_THROW(composeFigure({}, 2), std::invalid_argument);
  EXPECT_THROW(composeFigure({{Image(4, 4, kRed), ""}}, 0), std::invalid_argument);
}

}  // namespace
}  // namespace asr::sim
