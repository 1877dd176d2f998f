#pragma once
// The pictures of a whole run (docs/rendering.md, Step pictures), paged: a row per NBV step, in
// order, each row a label strip (what the step was, what it searched and found) above the step's
// pictures scaled to one height, side by side; a few rows per page, so that a page reads on paper.

#include <string>
#include <vector>

#include "sim/render/image.h"
#include "sim/render/vector_canvas.h"

namespace asr::sim {

class ContactSheet {
 public:
  // Throws std::invalid_argument unless tile_height_px >= 16, gap_px >= 0 and rows_per_page >= 1.
  explicit ContactSheet(int tile_height_px = 200, int gap_px = 6, int rows_per_page = 6);

  // Scales each image to the tile height (keeping its aspect, area-averaged) and keeps the row;
  // images with no pixels are skipped. The label is drawn on a strip above the row.
  void addRow(const std::string& label, const std::vector<const Image*>& images);

  int rows() const { return static_cast<int>(rows_.size()); }
  int pages() const { return (rows() + rows_per_page_ - 1) / rows_per_page_; }
  // Page `page` (0-based): its rows, top to bottom, on a white sheet as wide as the widest row of
  // the run (every page the same width). Throws std::out_of_range for a page it does not have.
  // On a canvas: the label as text in SVG and PDF.
  VectorCanvas pageCanvas(int page) const;

  // The height of a row's label strip, px.
  int labelHeight() const;

 private:
  int tile_height_;
  int gap_;
  int rows_per_page_;
  std::vector<std::vector<Image>> rows_;
  std::vector<std::string> labels_;
};

}  // namespace asr::sim
