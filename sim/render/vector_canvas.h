#pragma once
// A 2-D drawing recorded once and written as PNG, SVG or PDF (docs/rendering.md, "Vector
// output"), drawn with cairo and real fonts (DejaVu Sans through fontconfig): the plots of
// `asr evaluate`, the figures of `asr figures`, every caption and label over a picture. Units
// are points of the SVG and the PDF, which are pixels of the PNG at scale 1 (a PNG at 300 dpi
// of a figure laid out in points is the raster at scale 300/72). 3-D renders are embedded as
// images. Colours are RGBA, 0-255.

#include <memory>
#include <optional>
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
  // With `background` unset the canvas starts transparent.
  VectorCanvas(int width, int height,
               std::optional<CanvasColour> background = CanvasColour{255, 255, 255, 255});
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
  // `picture` scaled into the rectangle (x, y, w, h), smoothly filtered (a raster image in the
  // SVG and the PDF, at its own resolution).
  void image(const Image& picture, double x, double y, double w, double h);

  // The PNG's pixels: round(scale * width) x round(scale * height). Throws
  // std::invalid_argument for a scale outside (0, 50] or an image past 20000 px.
  Image raster(double scale = 1.0) const;

  // Later calls draw with their coordinates scaled by `scale` and moved by (dx, dy) until the
  // matching popTransform: a picture's labels over the picture scaled into a figure. Throws
  // std::logic_error for a pop without a push.
  void pushTransform(double dx, double dy, double scale);
  void popTransform();
  // The drawing as a file of `format`, written atomically (throws std::runtime_error naming
  // the path when it cannot be written). SVG and PDF are vector files: the SVG draws text as
  // glyph outlines (it reads the same without the font), the PDF embeds the font's subset.
  // `png_scale` is raster's scale for a PNG.
  void write(FigureFormat format, const std::string& path, double png_scale = 1.0) const;
  // One PDF of `pages` in order, each page its canvas's size (a paged contact sheet). Throws
  // std::invalid_argument for no pages, std::runtime_error as write.
  static void writePdf(const std::vector<const VectorCanvas*>& pages, const std::string& path);

 private:
  struct Surface;
  void drawOn(cairo_t* cr) const;  // every call made so far, in order
  int width_, height_;
  int pushed_ = 0;
  std::unique_ptr<Surface> surface_;
};

// Writes `canvas` as `stem`.<ext> for every format (a PNG at `png_scale`); returns the paths
// written.
std::vector<std::string> writeFigure(const VectorCanvas& canvas, const std::string& stem,
                                     const std::vector<FigureFormat>& formats,
                                     double png_scale = 1.0);

// The width of `s` in DejaVu Sans at the em size `size_px`, as VectorCanvas::text draws it.
double textAdvance(const std::string& s, double size_px);

// DejaVu Sans's capitals are this share of its em tall: a cap height in px is a font size.
inline constexpr double kCapHeightEm = 0.73;

}  // namespace asr::sim
