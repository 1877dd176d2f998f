#pragma once
// Where labels go on a picture: each label in turn takes the first free place near the point it
// names (greedy), inside the picture and clear of every label and marked area placed before it.

#include <vector>

#include <Eigen/Core>

#include "sim/render/text_overlay.h"

namespace asr::sim {

// The pixels [x, x + width) x [y, y + height) of an Image (row 0 at the top).
struct PixelRect {
  int x = 0;
  int y = 0;
  int width = 0;
  int height = 0;

  // Shared pixels, counting those within `gap` pixels of each other as shared.
  long overlapArea(const PixelRect& other, int gap = 0) const;
  bool insideImage(int image_width, int image_height) const;
  // The point of the rectangle (edges included) nearest p, in pixels.
  Eigen::Vector2d nearestPoint(const Eigen::Vector2d& p) const;
  // The smallest rectangle holding these pixel positions, grown by `pad` on each side.
  static PixelRect around(const std::vector<Eigen::Vector2d>& points, int pad);
};

class LabelLayout {
 public:
  // For a picture of width x height pixels; labels keep `gap_px` from each other.
  LabelLayout(int width, int height, int gap_px = 3);

  // Marks an area no label placed later may cover (a title panel, a small object).
  void keepClear(const PixelRect& rect);

  // Places a label of `size` near `anchor_px`: the candidates lie on rings around the anchor,
  // the label's nearest edge `min_distance_px` (0: the label centred on the anchor first) and then
  // farther away, the upward directions first on each ring, each moved inside the picture. Takes
  // the first candidate that overlaps nothing taken, else the one that overlaps least, and
  // returns it. A label larger than the picture sticks out at its right and bottom.
  PixelRect place(const Eigen::Vector2d& anchor_px, const PanelSize& size, double min_distance_px);

  // True when `rect` comes within the gap of anything taken.
  bool overlapsTaken(const PixelRect& rect) const { return overlapWithTaken(rect) > 0; }
  const std::vector<PixelRect>& taken() const { return taken_; }

 private:
  long overlapWithTaken(const PixelRect& rect) const;

  int width_;
  int height_;
  int gap_;
  std::vector<PixelRect> taken_;
};

}  // namespace asr::sim
