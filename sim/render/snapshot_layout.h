#pragma once
// The layout of the step pictures, so that text never hides what is drawn: overview and top
// view have the picture on the left and a caption column on the right (caption at the top,
// legend at the bottom); camera images get a caption strip below.

#include <vector>

#include "sim/render/image.h"
#include "sim/render/text_overlay.h"
#include "sim/render/vector_canvas.h"

namespace asr::sim {

// Width of the caption column of a picture `image_width` pixels wide (30 %).
int captionColumnWidth(int image_width);

// `picture` with a column of `column_width` pixels on its right holding `caption` at the top
// and `legend` at the bottom, drawn on a canvas (text as text in SVG and PDF; the picture's own
// labels drawn over it). Text is drawn at the font size for the picture's height, smaller
// if a line would not fit the column (never below 7 px; longer lines are cut off).
VectorCanvas captionColumnCanvas(const LabelledImage& picture, int column_width,
                                 const std::vector<TextLine>& caption,
                                 const std::vector<TextLine>& legend);

// Height of the strip captionStripCanvas adds for `lines` lines under a picture this wide.
int captionStripHeight(int image_width, int lines);

// `picture` with captionStripHeight(width, caption.size()) pixels of caption below it, on a
// canvas.
VectorCanvas captionStripCanvas(const Image& picture, const std::vector<TextLine>& caption);

}  // namespace asr::sim
