#include "sim/render/contact_sheet.h"

#include <gtest/gtest.h>

namespace asr::sim {
namespace {

TEST(ContactSheet, RowsStackInOrderScaledToTheTileHeight) {
  ContactSheet sheet(40, 4);
  const Image red(80, 80, Rgba8{250, 0, 0, 255}), blue(160, 80, Rgba8{0, 0, 250, 255});
  sheet.addRow("", {&red, &blue});
  sheet.addRow("", {&blue});
  EXPECT_EQ(sheet.rows(), 2);
  EXPECT_EQ(sheet.pages(), 1);
  const Image out = sheet.pageCanvas(0).raster();
  // Row 1: a label strip L, 40 x 40 red and 80 x 40 blue; row 2: L, 80 x 40 blue; gaps of 4.
  const int l = sheet.labelHeight();
  EXPECT_GT(l, 0);
  EXPECT_EQ(out.width, 4 + 40 + 4 + 80 + 4);
  EXPECT_EQ(out.height, 4 + 2 * (l + 40 + 4));
  EXPECT_EQ(out.at(24, 4 + l + 20), (Rgba8{250, 0, 0, 255}));
  EXPECT_EQ(out.at(48 + 40, 4 + l + 20), (Rgba8{0, 0, 250, 255}));
  const int row2 = 4 + (l + 40 + 4) + l;
  EXPECT_EQ(out.at(44, row2 + 20), (Rgba8{0, 0, 250, 255}));
  EXPECT_EQ(out.at(120, row2 + 20), (Rgba8{255, 255, 255, 255}));  // row 2 is shorter
  EXPECT_EQ(out.at(2, 2), (Rgba8{255, 255, 255, 255}));
}

// A label goes on the strip above its row and covers none of the row's pictures.
TEST(ContactSheet, LabelsGoOnAStripAboveTheirRow) {
  ContactSheet sheet(64, 0);
  const Image white(128, 64, Rgba8{255, 255, 255, 255});
  sheet.addRow("", {&white});
  sheet.addRow("Step 2", {&white});
  const Image out = sheet.pageCanvas(0).raster();
  const int l = sheet.labelHeight();
  auto dark = [&](int y0, int y1) {
    int n = 0;
    for (int y = y0; y < y1; ++y)
      for (int x = 0; x < 128; ++x) n += out.at(x, y).r < 128 ? 1 : 0;
    return n;
  };
  EXPECT_EQ(dark(0, l + 64), 0);                // row 1: no label, white picture
  EXPECT_GT(dark(l + 64, l + 64 + l), 20);      // row 2's label strip
  EXPECT_EQ(dark(2 * l + 64, 2 * l + 128), 0);  // row 2's picture, untouched
}

// Rows go on pages of at most rows_per_page, every page as wide as the widest row.
TEST(ContactSheet, RowsArePaged) {
  ContactSheet sheet(20, 2, 3);
  const Image narrow(20, 20, Rgba8{0, 0, 0, 255}), wide(60, 20, Rgba8{0, 0, 0, 255});
  for (int i = 0; i < 7; ++i) sheet.addRow("", {i == 5 ? &wide : &narrow});
  EXPECT_EQ(sheet.pages(), 3);
  const int row = sheet.labelHeight() + 20 + 2;
  EXPECT_EQ(sheet.pageCanvas(0).raster().height, 2 + 3 * row);
  EXPECT_EQ(sheet.pageCanvas(2).raster().height, 2 + 1 * row);
  EXPECT_EQ(sheet.pageCanvas(0).raster().width, 2 + 60 + 2);
  EXPECT_EQ(sheet.pageCanvas(2).raster().width, sheet.pageCanvas(0).raster().width);
  EXPECT_THROW(sheet.pageCanvas(3).raster(), std::out_of_range);
}

TEST(ContactSheet, RejectsMisuse) {
  EXPECT_THROW(ContactSheet(8), std::invalid_argument);
  EXPECT_THROW(ContactSheet(40, -1), std::invalid_argument);
  EXPECT_THROW(ContactSheet(40, 2, 0), std::invalid_argument);
  EXPECT_THROW(ContactSheet().pageCanvas(0).raster(), std::out_of_range);
}

}  // namespace
}  // namespace asr::sim
