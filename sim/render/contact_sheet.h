#pragma once
// One picture of a whole run (docs/rendering.md, Step pictures): a row per NBV step, in order, each
// row the step's pictures scaled to one height, side by side, with the step's label on its first
// picture.

#include <string>
#include <vector>

#include "sim/render/image.h"

namespace asr::sim {

class ContactSheet {
 public:
  // Throws std::invalid_argument unless tile_height_px >= 16 and gap_px >= 0.
  explicit ContactSheet(int tile_height_px = 200, int gap_px = 6);

  // Scales each image to the tile height (keeping its aspect, area-averaged) and keeps the row;
  // images with no pixels are skipped. The label is drawn over the row's top-left corner.
  void addRow(const std::string& label, const std::vector<const Image*>& images);

  int rows() const { return static_cast<int>(rows_.size()); }
  // All rows, top to bottom, on a white sheet as wide as the widest row. Throws
  // std::logic_error when there are no rows.
  Image compose() const;

 private:
  int tile_height_;
  int gap_;
  std::vector<std::vector<Image>> rows_;
  std::vector<std::string> labels_;
};

}  // namespace asr::sim
