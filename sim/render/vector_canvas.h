#pragma once
// A 2-D drawing recorded once and written as PNG, SVG or PDF (docs/rendering.md, "Vector
// output"), drawn with cairo and real fonts (DejaVu Sans through fontconfig): the plots of
// `asr evaluate`. Units are pixels of the PNG, which are points of the SVG and the PDF, so one
// drawing gives a raster and a vector file of the same layout. Colours are RGBA, 0-255.

#include <memory>
#include <string>
#include <vector>

#include "sim/render/image.h"

typedef struct _cairo cairo_t;

namespace asr::sim {

struct CanvasColour {
  double r = 0, g = 0, b = 0, a = 255;
};
struct CanvasPoint {
  double x = 0, y = 0;
};

// A file format of a drawing; parseFigureFormats("png,svg,pdf") gives the list, and throws
// std::invalid_argument naming the accepted ones for anything else.
enum class FigureFormat { Png, Svg, Pdf };
std::vector<FigureFormat> parseFigureFormats(const std::string& list);
const char* extensionOf(FigureFormat format);  // "png", "svg", "pdf"

class VectorCanvas {
 public:
  // A white canvas of width x height px. Throws std::invalid_argument for a size outside
  // [1, 20000].
  VectorCanvas(int width, int height);
  ~VectorCanvas();
  VectorCanvas(VectorCanvas&&) noexcept;
  VectorCanvas& operator=(VectorCanvas&&) noexcept;

  int width() const { return width_; }
  int height() const { return height_; }

  void line(CanvasPoint a, CanvasPoint b, CanvasColour colour, double width_px);
  // The outline of the rectangle (x, y, w, h), or its area when `filled`.
  void rectangle(double x, double y, double w, double h, CanvasColour colour, double width_px,
                 bool filled = false);
  void disc(CanvasPoint centre, double radius_px, CanvasColour colour);
  // Text with its baseline starting at `at`, `size_px` the font's em size; `upwards` turns it a
  // quarter turn counter-clockwise (a y-axis title, reading bottom to top).
  void text(const std::string& s, CanvasPoint at, double size_px, CanvasColour colour,
            bool upwards = false);
  double textWidth(const std::string& s, double size_px) const;

  Image raster() const;  // the PNG's pixels
  // The drawing as a file of `format`, written atomically (throws std::runtime_error naming
  // the path when it cannot be written). SVG and PDF are vector files: the SVG draws text as
  // glyph outlines (it reads the same without the font), the PDF embeds the font's subset.
  void write(FigureFormat format, const std::string& path) const;

 private:
  struct Surface;
  void drawOn(cairo_t* cr) const;  // every call made so far, in order
  int width_, height_;
  std::unique_ptr<Surface> surface_;
};

// Writes `canvas` as `stem`.<ext> for every format; returns the paths written.
std::vector<std::string> writeFigure(const VectorCanvas& canvas, const std::string& stem,
                                     const std::vector<FigureFormat>& formats);

}  // namespace asr::sim
