// The greedy label placement: labels stay inside the picture, apart from each other and off the
// areas kept clear, as near their anchors as that allows.
#include "sim/render/label_layout.h"

#include <gtest/gtest.h>

namespace asr::sim {
namespace {

TEST(PixelRect, OverlapCountsSharedPixelsAndTheGap) {
  const PixelRect a{0, 0, 10, 10};
  EXPECT_EQ(a.overlapArea({5, 5, 10, 10}), 25);
  EXPECT_EQ(a.overlapArea({10, 0, 5, 5}), 0);     // side by side
  EXPECT_GT(a.overlapArea({12, 0, 5, 5}, 3), 0);  // 2 px apart: within a gap of 3
  EXPECT_EQ(a.overlapArea({13, 0, 5, 5}, 3), 0);
}

TEST(PixelRect, NearestPointAndBounds) {
  const PixelRect a{10, 20, 30, 10};
  EXPECT_TRUE(a.nearestPoint({0, 0}).isApprox(Eigen::Vector2d(10, 20)));
  EXPECT_TRUE(a.nearestPoint({25, 50}).isApprox(Eigen::Vector2d(25, 30)));
  EXPECT_TRUE(a.nearestPoint({15, 25}).isApprox(Eigen::Vector2d(15, 25)));  // inside
  const PixelRect b = PixelRect::around({{3.2, 4.0}, {7.5, 1.1}}, 2);
  EXPECT_EQ(b.x, 1);
  EXPECT_EQ(b.y, -1);
  EXPECT_EQ(b.x + b.width, 10);
  EXPECT_EQ(b.y + b.height, 6);
  EXPECT_TRUE(PixelRect({0, 0, 5, 5}).insideImage(5, 5));
  EXPECT_FALSE(PixelRect({-1, 0, 5, 5}).insideImage(10, 10));
}

TEST(LabelLayout, AFreeLabelIsCentredOnItsAnchor) {
  LabelLayout layout(200, 100);
  const PixelRect r = layout.place({100, 50}, {40, 10}, 0.0);
  EXPECT_EQ(r.x, 80);
  EXPECT_EQ(r.y, 45);
}

TEST(LabelLayout, ALabelKeptAtADistanceGoesAboveFirst) {
  LabelLayout layout(200, 100);
  const PixelRect r = layout.place({100, 50}, {40, 10}, 12.0);
  EXPECT_EQ(r.y + r.height, 38);  // its bottom edge 12 px above the anchor
  EXPECT_EQ(r.x, 80);
}

// Many labels for one crowded spot, near an edge: every one inside, none within the gap of
// another or of the area kept clear, and none nearer its anchor than asked.
TEST(LabelLayout, CrowdedLabelsStayInsideAndApart) {
  const int width = 400, height = 300, gap = 3;
  LabelLayout layout(width, height, gap);
  const PixelRect clear{180, 20, 40, 40};
  layout.keepClear(clear);
  std::vector<PixelRect> placed;
  for (int i = 0; i < 30; ++i) {
    const Eigen::Vector2d anchor(200 + (i % 3), 40);
    const PixelRect r = layout.place(anchor, {50 + 3 * (i % 4), 16}, 10.0);
    EXPECT_TRUE(r.insideImage(width, height)) << "label " << i;
    EXPECT_GE((r.nearestPoint(anchor) - anchor).norm(), 10.0 - 1.0) << "label " << i;
    EXPECT_EQ(r.overlapArea(clear, gap), 0) << "label " << i;
    placed.push_back(r);
  }
  for (std::size_t i = 0; i < placed.size(); ++i) {
    for (std::size_t j = i + 1; j < placed.size(); ++j) {
      EXPECT_EQ(placed[i].overlapArea(placed[j], gap), 0) << i << " and " << j;
    }
  }
}

TEST(LabelLayout, ALabelAtTheEdgeIsMovedInside) {
  LabelLayout layout(100, 50);
  EXPECT_TRUE(layout.place({1, 1}, {30, 10}, 0.0).insideImage(100, 50));
  EXPECT_TRUE(layout.place({99, 49}, {30, 10}, 8.0).insideImage(100, 50));
}

// With no free place left the label still goes inside, where it covers least.
TEST(LabelLayout, AFullPictureGivesTheLeastCoveredPlace) {
  LabelLayout layout(100, 50, 0);
  layout.keepClear({0, 0, 100, 50});
  layout.keepClear({0, 0, 50, 50});  // the left half is covered twice
  const PixelRect r = layout.place({50, 25}, {20, 10}, 0.0);
  EXPECT_TRUE(r.insideImage(100, 50));
  EXPECT_GE(r.x, 50);
}

}  // namespace
}  // namespace asr::sim
