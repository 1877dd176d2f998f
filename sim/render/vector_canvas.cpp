#include "sim/render/vector_canvas.h"

#include <cairo-pdf.h>
#include <cairo-svg.h>
#include <cairo.h>

#include <cmath>
#include <functional>
#include <map>
#include <regex>
#include <stdexcept>

#include "sim/io/atomic_file.h"
#include "sim/render/image_io.h"

namespace asr::sim {
namespace {

constexpr const char* kFontFamily = "DejaVu Sans";

void setColour(cairo_t* cr, CanvasColour c) {
  cairo_set_source_rgba(cr, c.r / 255.0, c.g / 255.0, c.b / 255.0, c.a / 255.0);
}

cairo_status_t appendTo(void* closure, const unsigned char* data, unsigned int length) {
  static_cast<std::string*>(closure)->append(reinterpret_cast<const char*>(data), length);
  return CAIRO_STATUS_SUCCESS;
}

// cairo names an SVG's groups after a process-wide surface counter ("surface41"): numbered in
// order of appearance instead, the same drawing gives the same file in any process.
std::string renumberSurfaces(const std::string& svg) {
  static const std::regex id("surface([0-9]+)");
  std::map<std::string, int> numbers;
  std::string out;
  auto from = svg.cbegin();
  for (std::sregex_iterator it(svg.begin(), svg.end(), id), end; it != end; ++it) {
    out.append(from, svg.cbegin() + it->position());
    const auto [entry, added] = numbers.emplace((*it)[1].str(), static_cast<int>(numbers.size()));
    out += "surface" + std::to_string(entry->second);
    from = svg.cbegin() + it->position() + it->length();
  }
  out.append(from, svg.cend());
  return out;
}

}  // namespace

std::vector<FigureFormat> parseFigureFormats(const std::string& list) {
  std::vector<FigureFormat> out;
  std::size_t from = 0;
  while (from <= list.size()) {
    const std::size_t comma = std::min(list.find(',', from), list.size());
    const std::string item = list.substr(from, comma - from);
    FigureFormat f;
    if (item == "png")
      f = FigureFormat::Png;
    else if (item == "svg")
      f = FigureFormat::Svg;
    else if (item == "pdf")
      f = FigureFormat::Pdf;
    else
      throw std::invalid_argument("unknown figure format '" + item +
                                  "' (expected png, svg or pdf, comma-separated)");
    for (const FigureFormat g : out)
      if (g == f) throw std::invalid_argument("figure format '" + item + "' is given twice");
    out.push_back(f);
    from = comma + 1;
  }
  return out;
}

const char* extensionOf(FigureFormat format) {
  switch (format) {
    case FigureFormat::Png:
      return "png";
    case FigureFormat::Svg:
      return "svg";
    case FigureFormat::Pdf:
      return "pdf";
  }
  return "?";
}

// The drawing is kept as a list of cairo calls and run once on each output's context (a PNG's
// image surface, an SVG's, a PDF's); a context on a one-pixel image measures text.
struct VectorCanvas::Surface {
  std::vector<std::function<void(cairo_t*)>> ops;
  cairo_surface_t* measure_surface = nullptr;
  cairo_t* measure = nullptr;
  ~Surface() {
    if (measure) cairo_destroy(measure);
    if (measure_surface) cairo_surface_destroy(measure_surface);
  }
};

namespace {

void selectFont(cairo_t* cr) {
  cairo_select_font_face(cr, kFontFamily, CAIRO_FONT_SLANT_NORMAL, CAIRO_FONT_WEIGHT_NORMAL);
}

}  // namespace

VectorCanvas::VectorCanvas(int width, int height)
    : width_(width), height_(height), surface_(std::make_unique<Surface>()) {
  if (width < 1 || height < 1 || width > 20000 || height > 20000)
    throw std::invalid_argument("VectorCanvas: size " + std::to_string(width) + " x " +
                                std::to_string(height) + " is outside [1, 20000]");
  surface_->measure_surface = cairo_image_surface_create(CAIRO_FORMAT_ARGB32, 1, 1);
  surface_->measure = cairo_create(surface_->measure_surface);
  selectFont(surface_->measure);
  rectangle(0, 0, width, height, {255, 255, 255, 255}, 0, true);
}

VectorCanvas::~VectorCanvas() = default;
VectorCanvas::VectorCanvas(VectorCanvas&&) noexcept = default;
VectorCanvas& VectorCanvas::operator=(VectorCanvas&&) noexcept = default;

void VectorCanvas::line(CanvasPoint a, CanvasPoint b, CanvasColour colour, double width_px) {
  surface_->ops.push_back([=](cairo_t* cr) {
    setColour(cr, colour);
    cairo_set_line_width(cr, width_px);
    cairo_set_line_cap(cr, CAIRO_LINE_CAP_ROUND);
    cairo_move_to(cr, a.x, a.y);
    cairo_line_to(cr, b.x, b.y);
    cairo_stroke(cr);
  });
}

void VectorCanvas::rectangle(double x, double y, double w, double h, CanvasColour colour,
                             double width_px, bool filled) {
  surface_->ops.push_back([=](cairo_t* cr) {
    setColour(cr, colour);
    cairo_rectangle(cr, x, y, w, h);
    if (filled) {
      cairo_fill(cr);
    } else {
      cairo_set_line_width(cr, width_px);
      cairo_stroke(cr);
    }
  });
}

void VectorCanvas::disc(CanvasPoint centre, double radius_px, CanvasColour colour) {
  surface_->ops.push_back([=](cairo_t* cr) {
    setColour(cr, colour);
    cairo_new_sub_path(cr);
    cairo_arc(cr, centre.x, centre.y, radius_px, 0, 2 * M_PI);
    cairo_fill(cr);
  });
}

void VectorCanvas::text(const std::string& s, CanvasPoint at, double size_px, CanvasColour colour,
                        bool upwards) {
  surface_->ops.push_back([=](cairo_t* cr) {
    cairo_save(cr);
    setColour(cr, colour);
    cairo_set_font_size(cr, size_px);
    cairo_translate(cr, at.x, at.y);
    if (upwards) cairo_rotate(cr, -M_PI / 2);
    cairo_move_to(cr, 0, 0);
    cairo_show_text(cr, s.c_str());
    cairo_restore(cr);
  });
}

double VectorCanvas::textWidth(const std::string& s, double size_px) const {
  cairo_t* cr = surface_->measure;
  cairo_set_font_size(cr, size_px);
  cairo_text_extents_t e;
  cairo_text_extents(cr, s.c_str(), &e);
  return e.x_advance;
}

void VectorCanvas::drawOn(cairo_t* cr) const {
  selectFont(cr);
  for (const auto& op : surface_->ops) op(cr);
}

Image VectorCanvas::raster() const {
  cairo_surface_t* target = cairo_image_surface_create(CAIRO_FORMAT_ARGB32, width_, height_);
  cairo_t* cr = cairo_create(target);
  drawOn(cr);
  cairo_destroy(cr);
  cairo_surface_flush(target);
  Image out(width_, height_);
  const unsigned char* data = cairo_image_surface_get_data(target);
  const int stride = cairo_image_surface_get_stride(target);
  for (int y = 0; y < height_; ++y)
    for (int x = 0; x < width_; ++x) {
      // ARGB32 is a native-endian 32-bit word, premultiplied: undo both.
      const auto word = *reinterpret_cast<const std::uint32_t*>(data + y * stride + 4 * x);
      const std::uint8_t a = word >> 24;
      const auto channel = [&](int shift) {
        const int v = (word >> shift) & 0xff;
        return static_cast<std::uint8_t>(a == 0 ? 0 : std::min(255, (v * 255 + a / 2) / a));
      };
      out.set(x, y, {channel(16), channel(8), channel(0), a});
    }
  cairo_surface_destroy(target);
  return out;
}

void VectorCanvas::write(FigureFormat format, const std::string& path) const {
  if (format == FigureFormat::Png) {
    writePng(raster(), path);
    return;
  }
  std::string bytes;
  cairo_surface_t* target =
      format == FigureFormat::Svg
          ? cairo_svg_surface_create_for_stream(appendTo, &bytes, width_, height_)
          : cairo_pdf_surface_create_for_stream(appendTo, &bytes, width_, height_);
  if (format == FigureFormat::Pdf) {
    // A fixed date: the same drawing gives the same bytes (docs/rendering.md).
    cairo_pdf_surface_set_metadata(target, CAIRO_PDF_METADATA_CREATE_DATE, "2026-01-01T00:00:00");
    cairo_pdf_surface_set_metadata(target, CAIRO_PDF_METADATA_CREATOR, "asr-sim");
  }
  cairo_t* cr = cairo_create(target);
  drawOn(cr);
  cairo_destroy(cr);
  cairo_surface_finish(target);
  const cairo_status_t status = cairo_surface_status(target);
  cairo_surface_destroy(target);
  if (status != CAIRO_STATUS_SUCCESS)
    throw std::runtime_error(path + ": cairo could not draw it (" + cairo_status_to_string(status) +
                             ")");
  writeFileAtomically(path, format == FigureFormat::Svg ? renumberSurfaces(bytes) : bytes);
}

std::vector<std::string> writeFigure(const VectorCanvas& canvas, const std::string& stem,
                                     const std::vector<FigureFormat>& formats) {
  std::vector<std::string> paths;
  for (const FigureFormat f : formats) {
    paths.push_back(stem + "." + extensionOf(f));
    canvas.write(f, paths.back());
  }
  return paths;
}

}  // namespace asr::sim
