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

ContactSheet::ContactSheet(int tile_height_px, int gap_px)
    : tile_height_(tile_height_px), gap_(gap_px) {
  if (tile_height_px < 16 || gap_px < 0) {
    throw std::invalid_argument("ContactSheet: tile height must be >= 16 and gap >= 0");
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

Image ContactSheet::compose() const {
  if (rows_.empty()) throw std::logic_error("ContactSheet::compose: no rows");
  int width = 0;
  for (const auto& row : rows_) {
    int w = gap_;
    for (const Image& tile : row) w += tile.width + gap_;
    width = std::max(width, w);
  }
  const int height = gap_ + static_cast<int>(rows_.size()) * (tile_height_ + gap_);
  Image sheet(width, height, Rgba8{255, 255, 255, 255});
  TextPanelStyle label_style;
  label_style.font_px = std::max(8, tile_height_ / 14);
  label_style.padding_px = 3;
  int y = gap_;
  for (std::size_t i = 0; i < rows_.size(); ++i) {
    int x = gap_;
    for (const Image& tile : rows_[i]) {
      paste(sheet, tile, x, y);
      x += tile.width + gap_;
    }
    if (!labels_[i].empty()) drawTextPanelAt(sheet, {{labels_[i]}}, gap_, y, label_style);
    y += tile_height_ + gap_;
  }
  return sheet;
}

}  // namespace asr::sim
