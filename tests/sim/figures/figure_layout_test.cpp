// composeFigure: panels on a page of the paper's width, titles above them, labels over them,
// the legend in an empty cell or beside, and misuse.
#include "sim/figures/figure_layout.h"

#include <gtest/gtest.h>

namespace asr::sim {
namespace {

constexpr Rgba8 kRed{200, 20, 20, 255};
constexpr Rgba8 kWhite{255, 255, 255, 255};

FigurePanel panel(const std::string& title = "a") { return {{Image(160, 100, kRed), {}}, title}; }

int inkIn(const Image& image, int x0, int y0, int x1, int y1) {
  int n = 0;
  for (int y = y0; y < y1; ++y)
    for (int x = x0; x < x1; ++x) n += image.at(x, y).r + image.at(x, y).g < 300 ? 1 : 0;
  return n;
}

TEST(FigureLayout, PanelsSpanThePageUnderTheirTitles) {
  const FigurePage page;  // 516 pt, 8 pt text, 4 pt gaps
  const Image fig = composeFigure({panel(), panel(), panel()}, 3, page).raster();
  const double cell = (516 - 2 * 4) / 3.0;
  ASSERT_EQ(fig.width, 516);
  EXPECT_NEAR(fig.height, cell * 100 / 160 + 1.25 * 8 + 2, 1.5);
  const int top = fig.height - static_cast<int>(cell * 100 / 160);  // the panels' top edge
  for (int k = 0; k < 3; ++k) {
    const int x = static_cast<int>(k * (cell + 4) + cell / 2);
    EXPECT_EQ(fig.at(x, fig.height - 5), kRed) << k;  // inside panel k
    EXPECT_GT(inkIn(fig, static_cast<int>(k * (cell + 4)), 0, x, top - 1), 10) << k;  // its title
  }
  EXPECT_EQ(fig.at(static_cast<int>(cell + 2), fig.height - 5), kWhite);  // the gap
}

TEST(FigureLayout, LongTitlesWrapOntoASecondLine) {
  const FigurePage page;
  const std::string long_title = "step 12, searching salt_shaker, pepper_mill, cereal_box";
  const double short_h = composeFigure({panel(), panel(), panel()}, 3, page).height();
  const double long_h = composeFigure({panel(long_title), panel(), panel()}, 3, page).height();
  EXPECT_NEAR(long_h - short_h, 1.25 * 8, 1.0);
}

// A long title of two-byte characters is cut between characters: the figure is drawn whole (a
// cut inside a character would be invalid UTF-8, which cairo answers by drawing nothing more).
TEST(FigureLayout, LongTitlesAreCutBetweenCharacters) {
  std::string umlauts;
  for (int i = 0; i < 40; ++i) umlauts += "\xC3\xBC\xC3\xA4 ";  // "üä "
  const FigurePage page;
  const Image fig = composeFigure({panel(umlauts), panel(), panel()}, 3, page).raster();
  EXPECT_EQ(fig.at(fig.width - 5, fig.height - 5), kRed);  // panel 3, drawn after the title
  EXPECT_GT(inkIn(fig, 0, 0, 160, static_cast<int>(2 * 1.25 * 8)), 20);  // the cut title
}

TEST(FigureLayout, LabelsAreDrawnOverTheirScaledPicture) {
  FigurePanel labelled = panel("");
  labelled.picture.labels.push_back({{TextLine("3 m")}, 80, 40, lightLabelStyle(20)});
  const FigurePage page{kColumnWidthPt};
  const Image plain = composeFigure({panel("")}, 1, page).raster();
  const Image fig = composeFigure({labelled}, 1, page).raster();
  // The picture is scaled by 252 / 160: the label's panel (about 57 x 31 px of the picture) sits at
  // (126, 63) pt below the title, about 90 x 49 pt, and nothing else changes.
  const int title = static_cast<int>(fig.height - 252.0 * 100 / 160);
  int changed_inside = 0, changed_outside = 0;
  for (int y = 0; y < fig.height; ++y)
    for (int x = 0; x < fig.width; ++x) {
      if (fig.at(x, y) == plain.at(x, y)) continue;
      const bool inside = x >= 125 && x < 126 + 100 && y >= title + 62 && y < title + 63 + 50;
      (inside ? changed_inside : changed_outside) += 1;
    }
  EXPECT_GT(changed_inside, 100);
  EXPECT_EQ(changed_outside, 0);
}

TEST(FigureLayout, TheLegendTakesAnEmptyCellOrGoesBeside) {
  const FigurePage page;
  const std::vector<TextLine> legend{{"Legend"}, {"NBV view pair", Rgba8{20, 60, 240, 255}}};
  const FigureGrid in_cell = figureGrid(page, 5, 3, 1.6, legend);
  EXPECT_TRUE(in_cell.legend_in_cell);
  EXPECT_NEAR(in_cell.panel_width_pt, (516 - 8) / 3.0, 1e-9);
  const FigureGrid beside = figureGrid(page, 3, 3, 1.6, legend);
  EXPECT_FALSE(beside.legend_in_cell);
  EXPECT_LT(beside.panel_width_pt, in_cell.panel_width_pt - 20);
  // A legend taller than a cell goes beside even with one empty.
  std::vector<TextLine> tall(30, TextLine("entry"));
  EXPECT_FALSE(figureGrid(page, 5, 3, 1.6, tall).legend_in_cell);

  // Drawn in the sixth cell: its light panel shows there, right of panel 5.
  const Image fig =
      composeFigure({panel(), panel(), panel(), panel(), panel()}, 3, page, legend).raster();
  EXPECT_EQ(fig.width, 516);
  const int x = static_cast<int>(2 * (in_cell.panel_width_pt + 4) + 3);
  const int y = fig.height - static_cast<int>(in_cell.panel_width_pt / 1.6) + 3;
  EXPECT_EQ(fig.at(x, y), (Rgba8{243, 244, 246, 255}));
}

TEST(FigureLayout, LabelFontsReadAtThePanelsPrintedSize) {
  const FigurePage page;  // labels of 7 pt, capitals 0.73 of it
  EXPECT_EQ(labelFontPx(page, 800, 168), static_cast<int>(std::lround(0.73 * 7 * 800 / 168)));
  EXPECT_EQ(labelFontPx(page, 800, 336), static_cast<int>(std::lround(0.73 * 7 * 800 / 336)));
  EXPECT_EQ(labelFontPx(page, 40, 500), 4);  // never below four pixels
}

TEST(FigureLayout, RejectsMisuse) {
  const FigurePage page;
  EXPECT_THROW(composeFigure({}, 2, page), std::invalid_argument);
  EXPECT_THROW(composeFigure({panel()}, 0, page), std::invalid_argument);
  EXPECT_THROW(composeFigure({{{Image(), {}}, "empty"}}, 1, page), std::invalid_argument);
  EXPECT_THROW(composeFigure({panel(), panel(), panel()}, 3, FigurePage{60}),
               std::invalid_argument);
}

}  // namespace
}  // namespace asr::sim
