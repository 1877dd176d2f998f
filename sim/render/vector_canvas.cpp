#include "sim/render/vector_canvas.h"

#include <cairo-pdf.h>
#include <cairo-svg.h>
#include <cairo.h>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <functional>
#include <map>
#include <memory>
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

// cairo names an SVG's groups, images and patterns after process-wide counters ("surface41",
// "image7"): numbered per kind in order of appearance instead, the same drawing gives the same
// file in any process.
std::string renumberIds(const std::string& svg) {
  // Only where an id is named: id="...", url(#...) and href="#..."; an embedded picture's
  // base64 may hold "clip7" by chance and must stay as it is.
  static const std::regex id(
      R"((id="|url\(#|href="#)(surface|image|source|pattern|mask|clip)([0-9]+))");
  std::map<std::pair<std::string, std::string>, int> numbers;
  std::map<std::string, int> counts;
  std::string out;
  auto from = svg.cbegin();
  for (std::sregex_iterator it(svg.begin(), svg.end(), id), end; it != end; ++it) {
    out.append(from, svg.cbegin() + it->position());
    const std::string kind = (*it)[2].str();
    const auto [entry, added] = numbers.emplace(std::pair{kind, (*it)[3].str()}, counts[kind]);
    if (added) ++counts[kind];
    out += (*it)[1].str() + kind + std::to_string(entry->second);
    from = svg.cbegin() + it->position() + it->length();
  }
  out.append(from, svg.cend());
  return out;
}

// Finishes and frees `target`; throws std::runtime_error naming `path` if drawing on it
// (`drawn`, the context's status) or the surface failed.
void finishInto(cairo_surface_t* target, const std::string& path, cairo_status_t drawn) {
  cairo_surface_finish(target);
  const cairo_status_t status =
      drawn != CAIRO_STATUS_SUCCESS ? drawn : cairo_surface_status(target);
  cairo_surface_destroy(target);
  if (status != CAIRO_STATUS_SUCCESS)
    throw std::runtime_error(path + ": cairo could not draw it (" + cairo_status_to_string(status) +
                             ")");
}

// `picture` as cairo's premultiplied, native-endian ARGB32 words.
std::vector<std::uint32_t> premultipliedArgb(const Image& picture) {
  std::vector<std::uint32_t> words(static_cast<std::size_t>(picture.width) * picture.height);
  for (std::size_t i = 0; i < words.size(); ++i) {
    const std::uint8_t* p = &picture.rgba[4 * i];
    const auto pre = [&](int v) { return static_cast<std::uint32_t>((v * p[3] + 127) / 255); };
    words[i] = (std::uint32_t{p[3]} << 24) | (pre(p[0]) << 16) | (pre(p[1]) << 8) | pre(p[2]);
  }
  return words;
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
// image surface, an SVG's, a PDF's).
struct VectorCanvas::Surface {
  std::vector<std::function<void(cairo_t*)>> ops;
};

namespace {

void selectFont(cairo_t* cr) {
  cairo_select_font_face(cr, kFontFamily, CAIRO_FONT_SLANT_NORMAL, CAIRO_FONT_WEIGHT_NORMAL);
}

// `s` with every byte that does not belong to a well-formed UTF-8 sequence replaced by '?': cairo
// puts a context that is handed invalid UTF-8 into an error state for good, after which it
// draws and measures nothing.
std::string validUtf8(const std::string& s) {
  std::string out;
  out.reserve(s.size());
  for (std::size_t i = 0; i < s.size();) {
    const auto byte = [&](std::size_t k) { return static_cast<unsigned char>(s[k]); };
    const unsigned char b = byte(i);
    const std::size_t n = b < 0x80           ? 1
                          : (b >> 5) == 0x6  ? 2
                          : (b >> 4) == 0xE  ? 3
                          : (b >> 3) == 0x1E ? 4
                                             : 0;
    bool ok = n > 0 && i + n <= s.size() && !(n == 2 && b < 0xC2);
    for (std::size_t k = 1; ok && k < n; ++k) ok = (byte(i + k) & 0xC0) == 0x80;
    if (ok) {
      out.append(s, i, n);
      i += n;
    } else {
      out += '?';
      ++i;
    }
  }
  return out;
}

// Throws std::runtime_error naming `path` if drawing on `cr` failed.
void checkDrawn(cairo_t* cr, const std::string& path) {
  const cairo_status_t status = cairo_status(cr);
  if (status != CAIRO_STATUS_SUCCESS)
    throw std::runtime_error(path + ": cairo could not draw it (" + cairo_status_to_string(status) +
                             ")");
}

// A context on a one-pixel image that measures text, one per thread (a cairo context is used
// by one thread at a time).
struct Measurer {
  cairo_surface_t* surface = cairo_image_surface_create(CAIRO_FORMAT_ARGB32, 1, 1);
  cairo_t* cr = cairo_create(surface);
  Measurer() { selectFont(cr); }
  ~Measurer() {
    cairo_destroy(cr);
    cairo_surface_destroy(surface);
  }
  Measurer(const Measurer&) = delete;
  Measurer& operator=(const Measurer&) = delete;
};

}  // namespace

VectorCanvas::VectorCanvas(int width, int height, std::optional<CanvasColour> background)
    : width_(width), height_(height), surface_(std::make_unique<Surface>()) {
  if (width < 1 || height < 1 || width > 20000 || height > 20000)
    throw std::invalid_argument("VectorCanvas: size " + std::to_string(width) + " x " +
                                std::to_string(height) + " is outside [1, 20000]");
  if (background) rectangle(0, 0, width, height, *background, 0, true);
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

void VectorCanvas::text(const std::string& raw, CanvasPoint at, double size_px, CanvasColour colour,
                        bool upwards) {
  surface_->ops.push_back([=, s = validUtf8(raw)](cairo_t* cr) {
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

double textAdvance(const std::string& s, double size_px) {
  thread_local const Measurer measure;
  cairo_set_font_size(measure.cr, size_px);
  cairo_text_extents_t e;
  cairo_text_extents(measure.cr, validUtf8(s).c_str(), &e);
  return e.x_advance;
}

void VectorCanvas::image(const Image& picture, double x, double y, double w, double h) {
  if (picture.width == 0 || picture.height == 0 || w <= 0 || h <= 0) return;
  const auto words = std::make_shared<const std::vector<std::uint32_t>>(premultipliedArgb(picture));
  const int pw = picture.width, ph = picture.height;
  surface_->ops.push_back([=](cairo_t* cr) {
    // The words outlive every output: the canvas holds them, a PDF or SVG copies them.
    cairo_surface_t* source = cairo_image_surface_create_for_data(
        reinterpret_cast<unsigned char*>(const_cast<std::uint32_t*>(words->data())),
        CAIRO_FORMAT_ARGB32, pw, ph, 4 * pw);
    cairo_save(cr);
    cairo_translate(cr, x, y);
    cairo_scale(cr, w / pw, h / ph);
    cairo_set_source_surface(cr, source, 0, 0);
    cairo_pattern_set_filter(cairo_get_source(cr), CAIRO_FILTER_GOOD);
    // Padded edges, not faded ones, when cairo itself scales the picture; a PDF or SVG leaves
    // that to the viewer (and would draw a padded picture past its rectangle).
    if (cairo_surface_get_type(cairo_get_target(cr)) == CAIRO_SURFACE_TYPE_IMAGE)
      cairo_pattern_set_extend(cairo_get_source(cr), CAIRO_EXTEND_PAD);
    cairo_rectangle(cr, 0, 0, pw, ph);
    cairo_fill(cr);
    cairo_restore(cr);
    cairo_surface_destroy(source);
  });
}

void VectorCanvas::pushTransform(double dx, double dy, double scale) {
  ++pushed_;
  surface_->ops.push_back([=](cairo_t* cr) {
    cairo_save(cr);
    cairo_translate(cr, dx, dy);
    cairo_scale(cr, scale, scale);
  });
}

void VectorCanvas::popTransform() {
  if (pushed_ == 0) throw std::logic_error("VectorCanvas::popTransform without pushTransform");
  --pushed_;
  surface_->ops.push_back([](cairo_t* cr) { cairo_restore(cr); });
}

void VectorCanvas::drawOn(cairo_t* cr) const {
  selectFont(cr);
  for (const auto& op : surface_->ops) op(cr);
}

Image VectorCanvas::raster(double scale) const {
  const double w = std::round(scale * width_), h = std::round(scale * height_);
  if (!(scale > 0 && scale <= 50) || w > 20000 || h > 20000)
    throw std::invalid_argument("VectorCanvas: raster scale " + std::to_string(scale) +
                                " is outside (0, 50] or gives more than 20000 px");
  const int width = std::max(1, static_cast<int>(w)), height = std::max(1, static_cast<int>(h));
  Image out(width, height);  // first: no cairo object to free if this cannot be allocated
  const std::unique_ptr<cairo_surface_t, decltype(&cairo_surface_destroy)> surface(
      cairo_image_surface_create(CAIRO_FORMAT_ARGB32, width, height), cairo_surface_destroy);
  cairo_surface_t* target = surface.get();
  {
    const std::unique_ptr<cairo_t, decltype(&cairo_destroy)> cr(cairo_create(target),
                                                                cairo_destroy);
    cairo_scale(cr.get(), width / static_cast<double>(width_),
                height / static_cast<double>(height_));
    drawOn(cr.get());
    checkDrawn(cr.get(), "VectorCanvas::raster");  // also a surface that could not be made
  }
  cairo_surface_flush(target);
  const unsigned char* data = cairo_image_surface_get_data(target);
  const int stride = cairo_image_surface_get_stride(target);
  for (int y = 0; y < height; ++y)
    for (int x = 0; x < width; ++x) {
      // ARGB32 is a native-endian 32-bit word, premultiplied: undo both.
      const auto word = *reinterpret_cast<const std::uint32_t*>(data + y * stride + 4 * x);
      const std::uint8_t a = word >> 24;
      const auto channel = [&](int shift) {
        const int v = (word >> shift) & 0xff;
        return static_cast<std::uint8_t>(a == 0 ? 0 : std::min(255, (v * 255 + a / 2) / a));
      };
      out.set(x, y, {channel(16), channel(8), channel(0), a});
    }
  return out;
}

void VectorCanvas::write(FigureFormat format, const std::string& path, double png_scale) const {
  if (format == FigureFormat::Png) {
    writePng(raster(png_scale), path);
    return;
  }
  if (format == FigureFormat::Pdf) {
    writePdf({this}, path);
    return;
  }
  std::string bytes;
  cairo_surface_t* target = cairo_svg_surface_create_for_stream(appendTo, &bytes, width_, height_);
  cairo_t* cr = cairo_create(target);
  drawOn(cr);
  const cairo_status_t drawn = cairo_status(cr);
  cairo_destroy(cr);
  finishInto(target, path, drawn);
  writeFileAtomically(path, renumberIds(bytes));
}

void VectorCanvas::writePdf(const std::vector<const VectorCanvas*>& pages,
                            const std::string& path) {
  if (pages.empty()) throw std::invalid_argument(path + ": a PDF needs at least one page");
  std::string bytes;
  cairo_surface_t* target = cairo_pdf_surface_create_for_stream(
      appendTo, &bytes, pages.front()->width_, pages.front()->height_);
  // A fixed date: the same drawing gives the same bytes (docs/rendering.md).
  cairo_pdf_surface_set_metadata(target, CAIRO_PDF_METADATA_CREATE_DATE, "2026-01-01T00:00:00");
  cairo_pdf_surface_set_metadata(target, CAIRO_PDF_METADATA_CREATOR, "asr-sim");
  for (const VectorCanvas* page : pages) {
    cairo_pdf_surface_set_size(target, page->width_, page->height_);
    cairo_t* cr = cairo_create(target);
    page->drawOn(cr);
    cairo_show_page(cr);
    const cairo_status_t drawn = cairo_status(cr);
    cairo_destroy(cr);
    if (drawn != CAIRO_STATUS_SUCCESS) {
      finishInto(target, path, drawn);  // frees the surface, throws
    }
  }
  finishInto(target, path, CAIRO_STATUS_SUCCESS);
  writeFileAtomically(path, bytes);
}

std::vector<std::string> writeFigure(const VectorCanvas& canvas, const std::string& stem,
                                     const std::vector<FigureFormat>& formats, double png_scale) {
  std::vector<std::string> paths;
  for (const FigureFormat f : formats) {
    paths.push_back(stem + "." + extensionOf(f));
    canvas.write(f, paths.back(), png_scale);
  }
  return paths;
}

}  // namespace asr::sim
