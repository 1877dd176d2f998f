#include "sim/render/contact_sheet.h"

#include <algorithm>
#include <cmath>
#include <opencv2/core.hpp>
#include <opencv2/imgproc.hpp>
#include <stdexcept>

#include "sim/render/text_overlay.h"

namespace asr::sim {
namespace {

Image scaledToHeight(const Image& image, int height) {
  const int width = std::max(
      1, static_cast<int>(std::lround(static_cast<double>(image.width) * height / image.height)));
  Image out(width, height);
  const cv::Mat src(image.height, image.width, CV_8UC4,
                    const_cast<std::uint8_t*>(image.rgba.data()));
  cv::Mat dst(height, width, CV_8UC4, out.rgba.data());
  cv::resize(src, dst, dst.size(), 0, 0, cv::INTER_AREA);
  return out;
}

}  // namespace

ContactSheet::ContactSheet(int tile_height_px, int gap_px, int rows_per_page)
    : tile_height_(tile_height_px), gap_(gap_px), rows_per_page_(rows_per_page) {
  if (tile_height_px < 16 || gap_px < 0 || rows_per_page < 1) {
    throw std::invalid_argument(
        "ContactSheet: tile height must be >= 16, gap >= 0 and rows per page >= 1");
  }
}

void ContactSheet::addRow(const std::string& label, const std::vector<const Image*>& images) {
  std::vector<Image> row;
  for (const Image* image : images) {
    if (image != nullptr && image->width > 0 && image->height > 0) {
      row.push_back(scaledToHeight(*image, tile_height_));
    }
  }
  rows_.push_back(std::move(row));
  labels_.push_back(label);
}

namespace {

// Dark text on the white sheet, on a strip of its own above the row's pictures.
TextPanelStyle labelStyle(int tile_height) {
  TextPanelStyle style;
  style.font_px = std::max(10, tile_height / 12);
  style.padding_px = 3;
  style.text = {20, 24, 32, 255};
  style.panel_opacity = 0;
  return style;
}

}  // namespace

int ContactSheet::labelHeight() const {
  return measureTextPanel({{"Step"}}, labelStyle(tile_height_)).height;
}

VectorCanvas ContactSheet::pageCanvas(int page) const {
  if (page < 0 || page >= pages())
    throw std::out_of_range("ContactSheet::pageCanvas: no page " + std::to_string(page));
  int width = 0;
  for (const auto& row : rows_) {
    int w = gap_;
    for (const Image& tile : row) w += tile.width + gap_;
    width = std::max(width, w);
  }
  const int first = page * rows_per_page_;
  const int count = std::min(rows_per_page_, rows() - first);
  const int row_height = labelHeight() + tile_height_ + gap_;
  VectorCanvas sheet(width, gap_ + count * row_height);
  const TextPanelStyle style = labelStyle(tile_height_);
  int y = gap_;
  for (int i = first; i < first + count; ++i) {
    if (!labels_[i].empty()) drawTextPanelAt(sheet, {{labels_[i]}}, gap_, y, style);
    int x = gap_;
    for (const Image& tile : rows_[i]) {
      sheet.image(tile, x, y + labelHeight(), tile.width, tile.height);
      x += tile.width + gap_;
    }
    y += row_height;
  }
  return sheet;
}

}  // namespace asr::sim
