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
  const Image out = sheet.compose();
  // Row 1: 40 x 40 red and 80 x 40 blue; row 2: 80 x 40 blue; gaps of 4.
  EXPECT_EQ(out.width, 4 + 40 + 4 + 80 + 4);
  EXPECT_EQ(out.height, 4 + 40 + 4 + 40 + 4);
  EXPECT_EQ(out.at(24, 24), (Rgba8{250, 0, 0, 255}));
  EXPECT_EQ(out.at(48 + 40, 24), (Rgba8{0, 0, 250, 255}));
  EXPECT_EQ(out.at(44, 68), (Rgba8{0, 0, 250, 255}));
  EXPECT_EQ(out.at(120, 68), (Rgba8{255, 255, 255, 255}));  // row 2 is shorter
  EXPECT_EQ(out.at(2, 2), (Rgba8{255, 255, 255, 255}));
}

TEST(ContactSheet, LabelsGoOnTheirRow) {
  ContactSheet sheet(64, 0);
  const Image white(128, 64, Rgba8{255, 255, 255, 255});
  sheet.addRow("", {&white});
  sheet.addRow("Step 2", {&white});
  const Image out = sheet.compose();
  int dark_row1 = 0, dark_row2 = 0;
  for (int y = 0; y < 64; ++y)
    for (int x = 0; x < 128; ++x) {
      dark_row1 += out.at(x, y).r < 128 ? 1 : 0;
      dark_row2 += out.at(x, 64 + y).r < 128 ? 1 : 0;
    }
  EXPECT_EQ(dark_row1, 0);
  EXPECT_GT(dark_row2, 50);
}

TEST(ContactSheet, RejectsMisuse) {
  EXPECT_THROW(ContactSheet(8), std::invalid_argument);
  EXPECT_THROW(ContactSheet(40, -1), std::invalid_argument);
  EXPECT_THROW(ContactSheet().compose(), std::logic_error);
}

}  // namespace
}  // namespace asr::sim
